// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// File › Connect to a phone: the experiment's QR code for the phone to scan (when this computer
// serves it) and phyphox's address to connect to.
#include <QDialog>
#include <QString>

class QLineEdit;

namespace headway::phone {
class ExperimentServer;
}

namespace headway::gui {

class ConnectDialog : public QDialog {
 public:
  /// `address`: the one shown first (the last used); `server`: the experiment served for the phone,
  /// or null when there is no network to serve it on.
  ConnectDialog(const QString& address, const phone::ExperimentServer* server, QWidget* parent = nullptr);
  QString address() const;  ///< trimmed

 private:
  QLineEdit* address_ = nullptr;
};

}  // namespace headway::gui
