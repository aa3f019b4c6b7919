// SPDX-License-Identifier: GPL-3.0-or-later
#include "phone_http.hpp"

#include <QEventLoop>
#include <QNetworkAccessManager>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QThread>
#include <QTimer>
#include <QUrl>

namespace headway::phone {

HttpResult http_get(const QString& url, int timeout_ms) {
  // One manager a thread (a manager serves the thread it was made in): the CLI's main thread, the
  // window's link thread. Kept to the thread's end, as its connections are, and deleted there (a
  // link thread ends with each live walk; without this each walk's manager leaked).
  thread_local QNetworkAccessManager* manager = [] {
    auto* m = new QNetworkAccessManager();
    QObject::connect(QThread::currentThread(), &QThread::finished, m, &QObject::deleteLater, Qt::DirectConnection);
    return m;
  }();
  QNetworkRequest request{QUrl(url)};
  request.setRawHeader("Connection", "close");
  request.setTransferTimeout(timeout_ms);
  QNetworkReply* reply = manager->get(request);
  QEventLoop loop;
  QObject::connect(reply, &QNetworkReply::finished, &loop, &QEventLoop::quit);
  QTimer::singleShot(timeout_ms + 100, &loop, [reply] { reply->abort(); });
  if (!reply->isFinished()) loop.exec();
  HttpResult r;
  const int status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
  if (reply->error() != QNetworkReply::NoError) {
    r.error = reply->errorString();
  } else if (status != 200) {
    r.error = QString("HTTP status %1").arg(status);
  } else {
    r.ok = true;
    r.body = reply->readAll();
  }
  reply->deleteLater();
  return r;
}

}  // namespace headway::phone
