// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A QR code of a text (a URL for the phone to scan), by Debian's libqrencode.
#include <QImage>
#include <QString>
#include <vector>

namespace headway::widgets {

/// The code's modules, row by row (true: dark), at error correction level M, the smallest version
/// that holds the text; empty when the text is too long for any version.
std::vector<std::vector<bool>> qr_modules(const QString& text);

/// The code drawn black on white, `module_px` pixels a module, with the standard quiet zone of four
/// modules; a null image when qr_modules() is empty.
QImage qr_code_image(const QString& text, int module_px = 6);

}  // namespace headway::widgets
