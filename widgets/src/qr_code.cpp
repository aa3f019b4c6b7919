// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/qr_code.hpp"

#include <qrencode.h>

#include <QPainter>

namespace headway::widgets {

std::vector<std::vector<bool>> qr_modules(const QString& text) {
  const QByteArray utf8 = text.toUtf8();
  QRcode* code = QRcode_encodeString8bit(utf8.constData(), 0, QR_ECLEVEL_M);
  std::vector<std::vector<bool>> out;
  if (!code) return out;
  const int n = code->width;
  out.assign(static_cast<std::size_t>(n), std::vector<bool>(static_cast<std::size_t>(n), false));
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) out[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = code->data[y * n + x] & 1;
  }
  QRcode_free(code);
  return out;
}

QImage qr_code_image(const QString& text, int module_px) {
  const auto m = qr_modules(text);
  if (m.empty()) return {};
  constexpr int kQuiet = 4;
  const int n = static_cast<int>(m.size()), side = (n + 2 * kQuiet) * module_px;
  QImage img(side, side, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      if (m[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]) {
        p.fillRect((x + kQuiet) * module_px, (y + kQuiet) * module_px, module_px, module_px, Qt::black);
      }
    }
  }
  return img;
}

}  // namespace headway::widgets
