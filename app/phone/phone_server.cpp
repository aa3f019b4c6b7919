// SPDX-License-Identifier: GPL-3.0-or-later
#include "phone_server.hpp"

#include <QCoreApplication>
#include <QTcpSocket>
#include <QTimer>
#include <QUrl>
#include <QUrlQuery>
#include <algorithm>

namespace headway::phone {
namespace {

constexpr qsizetype kLargestRequest = 64 * 1024;

void reply(QTcpSocket* socket, int status, const char* reason, const QByteArray& body) {
  QByteArray head = "HTTP/1.1 " + QByteArray::number(status) + ' ' + reason + "\r\n";
  head += "Content-Type: application/json\r\nContent-Length: " + QByteArray::number(body.size()) +
          "\r\nConnection: close\r\n\r\n";
  socket->write(head + body);
  socket->disconnectFromHost();
}

}  // namespace

PhoneServer::PhoneServer(PhyphoxReplay& replay, PhoneServerOptions options) : replay_(replay), options_(options) {
  wall_.start();
  if (options_.measuring) running_ = true;
  QObject::connect(&server_, &QTcpServer::newConnection, [this] {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
      QObject::connect(socket, &QTcpSocket::readyRead, socket, [this, socket] { on_ready_read(socket); });
      QObject::connect(socket, &QTcpSocket::disconnected, socket, [this, socket] {
        pending_.remove(socket);
        socket->deleteLater();
      });
    }
  });
}

bool PhoneServer::listen(quint16 port) { return server_.listen(QHostAddress::LocalHost, port); }

double PhoneServer::experiment_s() const {
  const double running_s = running_ ? static_cast<double>(wall_.elapsed() - started_ms_) / 1000.0 : 0.0;
  return banked_s_ + options_.speed * running_s;
}

bool PhoneServer::measuring() const { return running_ && experiment_s() < replay_.span_s(); }

void PhoneServer::on_ready_read(QTcpSocket* socket) {
  QByteArray& buffer = pending_[socket];
  buffer += socket->readAll();
  const qsizetype end = buffer.indexOf("\r\n\r\n");
  if (end < 0) {
    if (buffer.size() > kLargestRequest) reply(socket, 413, "Content Too Large", "{}");
    return;
  }
  const QList<QByteArray> request_line = buffer.left(buffer.indexOf("\r\n")).split(' ');
  buffer.clear();
  if (request_line.size() < 2 || request_line[0] != "GET") {
    reply(socket, 405, "Method Not Allowed", "{}");
  } else {
    answer(socket, request_line[1]);
  }
  ++requests_;
  // The last answer is flushed while the event loop runs on for a moment.
  if (options_.max_requests > 0 && requests_ == options_.max_requests) QTimer::singleShot(200, qApp, &QCoreApplication::quit);
}

QByteArray PhoneServer::control(const QString& cmd) {
  if (cmd == "start" && !running_) {
    running_ = true;
    started_ms_ = wall_.elapsed();
  } else if (cmd == "stop" && running_) {
    banked_s_ = experiment_s();
    running_ = false;
  } else if (cmd == "clear") {
    banked_s_ = 0.0;
    started_ms_ = wall_.elapsed();
    replay_.clear();
  } else if (cmd != "start" && cmd != "stop") {
    return QByteArray::fromStdString(PhyphoxReplay::control_result(false));
  }
  return QByteArray::fromStdString(PhyphoxReplay::control_result(true));
}

void PhoneServer::answer(QTcpSocket* socket, const QByteArray& target) {
  const qsizetype q = target.indexOf('?');
  const QByteArray path = q < 0 ? target : target.left(q);
  const QByteArray query = q < 0 ? QByteArray() : target.mid(q + 1);
  if (path == "/get") {
    const double now_s = std::min(experiment_s(), replay_.span_s());
    const ReplayAnswer a = replay_.get(query.toStdString(), now_s, measuring());
    if (a.dropped) {
      // No answer, as from a phone whose Wi-Fi dropped out: the client's wait runs out. (A connection
      // closed at once would be retried by Qt's HTTP stack without the client knowing.)
      QTimer::singleShot(10000, socket, [socket] { socket->abort(); });
      return;
    }
    reply(socket, 200, "OK", QByteArray::fromStdString(a.body));
  } else if (path == "/control") {
    reply(socket, 200, "OK", control(QUrlQuery(QString::fromUtf8(query)).queryItemValue("cmd")));
  } else if (path == "/config") {
    reply(socket, 200, "OK", QByteArray::fromStdString(replay_.config()));
  } else {
    reply(socket, 404, "Not Found", "{}");
  }
}

}  // namespace headway::phone
