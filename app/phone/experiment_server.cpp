// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment_server.hpp"

#include <QNetworkInterface>
#include <QTcpSocket>

namespace headway::phone {

ExperimentServer::ExperimentServer(QByteArray experiment) : experiment_(std::move(experiment)) {
  QObject::connect(&server_, &QTcpServer::newConnection, &server_, [this] {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
      QObject::connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
      QObject::connect(socket, &QTcpSocket::readyRead, socket, [this, socket] {
        const QByteArray head = socket->peek(4096);
        if (!head.contains("\r\n\r\n") && head.size() < 4096) return;  // the request line and headers not all here
        const QByteArray line = head.left(head.indexOf("\r\n"));
        const bool ours = line.startsWith("GET /headway.phyphox ") || line.startsWith("GET /headway.phyphox?");
        const QByteArray body = ours ? experiment_ : QByteArray("not found\n");
        QByteArray reply = ours ? "HTTP/1.1 200 OK\r\nContent-Type: application/octet-stream\r\n"
                                : "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain\r\n";
        reply += "Content-Length: " + QByteArray::number(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
        socket->readAll();
        socket->write(reply);
        socket->disconnectFromHost();
        if (ours) ++served_;
      });
    }
  });
}

bool ExperimentServer::listen(const QHostAddress& address, quint16 port) { return server_.listen(address, port); }

QString ExperimentServer::url() const {
  return QStringLiteral("http://%1:%2/headway.phyphox").arg(server_.serverAddress().toString()).arg(server_.serverPort());
}

QHostAddress local_network_address() {
  for (const QNetworkInterface& i : QNetworkInterface::allInterfaces()) {
    const auto flags = i.flags();
    if (!flags.testFlag(QNetworkInterface::IsUp) || flags.testFlag(QNetworkInterface::IsLoopBack)) continue;
    for (const QNetworkAddressEntry& e : i.addressEntries()) {
      if (e.ip().protocol() == QAbstractSocket::IPv4Protocol) return e.ip();
    }
  }
  return {};
}

}  // namespace headway::phone
