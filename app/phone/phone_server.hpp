// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `serve-phone`'s server: a recording replayed over phyphox's remote-access interface on the
// loopback address only. /get answers with what the replay's experiment clock has reached,
// /control?cmd=start|stop|clear runs that clock, /config names the buffers. Each connection carries
// one request and is closed, as phyphox's own server does.
#include <QElapsedTimer>
#include <QHash>
#include <QTcpServer>
#include <cstddef>

#include "headway/live/phyphox_replay.hpp"

class QTcpSocket;

namespace headway::phone {

struct PhoneServerOptions {
  double speed = 1.0;              ///< experiment seconds per wall second
  bool measuring = false;          ///< measuring from the start, without a /control?cmd=start
  std::size_t max_requests = 0;    ///< stop after this many requests (0: no limit)
};

class PhoneServer {
 public:
  PhoneServer(PhyphoxReplay& replay, PhoneServerOptions options);
  /// Listens on 127.0.0.1:`port` (0: a free port). False with the reason in error() when it cannot.
  bool listen(quint16 port);
  quint16 port() const { return server_.serverPort(); }
  QString error() const { return server_.errorString(); }
  std::size_t requests() const { return requests_; }
  /// The replay's experiment time now.
  double experiment_s() const;
  /// True while measuring and the walk has not reached its end.
  bool measuring() const;

 private:
  void on_ready_read(QTcpSocket* socket);
  void answer(QTcpSocket* socket, const QByteArray& target);
  QByteArray control(const QString& cmd);

  PhyphoxReplay& replay_;
  PhoneServerOptions options_;
  QTcpServer server_;
  QHash<QTcpSocket*, QByteArray> pending_;
  QElapsedTimer wall_;
  bool running_ = false;        ///< the clock runs (between start and stop)
  double banked_s_ = 0.0;       ///< experiment time before the last start
  qint64 started_ms_ = 0;
  std::size_t requests_ = 0;
};

}  // namespace headway::phone
