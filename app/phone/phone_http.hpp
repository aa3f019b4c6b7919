// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One HTTP GET to a phone, waited for: phyphox's remote access answers one request a connection
// (a kept-alive connection upsets it), so every request asks for the connection to close.
#include <QByteArray>
#include <QString>

namespace headway::phone {

struct HttpResult {
  bool ok = false;
  QByteArray body;
  QString error;  ///< why not, when !ok: refused, timed out, closed, an HTTP status
};

/// GET `url`; gives up after `timeout_ms`. Needs a QCoreApplication.
HttpResult http_get(const QString& url, int timeout_ms);

}  // namespace headway::phone
