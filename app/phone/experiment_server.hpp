// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Headway's phyphox experiment served over HTTP from this computer, for the phone to load by its
// address (phyphox opens an experiment from a URL, typed or scanned from a QR code). It answers
// GET /headway.phyphox with the file and anything else with 404, one request a connection.
#include <QByteArray>
#include <QHostAddress>
#include <QString>
#include <QTcpServer>

namespace headway::phone {

class ExperimentServer {
 public:
  /// `experiment`: the .phyphox file's content.
  explicit ExperimentServer(QByteArray experiment);
  /// Listens on `address` (the local network's, for a phone; 127.0.0.1 in tests) and `port` (0: a
  /// free one). False with the reason in error() when it cannot.
  bool listen(const QHostAddress& address, quint16 port = 0);
  QString error() const { return server_.errorString(); }
  /// http://ADDRESS:PORT/headway.phyphox
  QString url() const;
  std::size_t served() const { return served_; }

 private:
  QByteArray experiment_;
  QTcpServer server_;
  std::size_t served_ = 0;
};

/// resources/phyphox/headway.phyphox, compiled in.
QByteArray headway_phyphox_experiment();

/// This computer's first IPv4 address on a network that is up and not the loopback (the one a
/// phone on the same Wi-Fi reaches); null when there is none.
QHostAddress local_network_address();

}  // namespace headway::phone
