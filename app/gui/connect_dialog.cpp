// SPDX-License-Identifier: GPL-3.0-or-later
#include "connect_dialog.hpp"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>

#include "experiment_server.hpp"
#include "headway/widgets/qr_code.hpp"

namespace headway::gui {

ConnectDialog::ConnectDialog(const QString& address, const phone::ExperimentServer* server, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Connect to a phone"));
  auto* form = new QFormLayout(this);
  // The experiment for the phone to load: served from this computer, its address as a QR code.
  if (server) {
    auto* qr = new QLabel;
    qr->setObjectName(QStringLiteral("experimentQr"));
    qr->setPixmap(QPixmap::fromImage(widgets::qr_code_image(server->url(), 5)));
    qr->setToolTip(server->url());
    form->addRow(tr("1. In phyphox, + › Scan QR code:"), qr);
    auto* url = new QLabel(server->url());
    url->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(QString(), url);
  } else {
    form->addRow(tr("1. Load the experiment:"),
                 new QLabel(tr("no network to serve it on: open resources/phyphox/headway.phyphox on the phone")));
  }
  form->addRow(new QLabel(tr("2. In phyphox, ⋮ › Allow remote access, and type the address it shows:")));
  address_ = new QLineEdit(address);
  address_->setObjectName(QStringLiteral("phoneAddress"));
  form->addRow(tr("phyphox address"), address_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString ConnectDialog::address() const { return address_->text().trimmed(); }

}  // namespace headway::gui
