// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_page_view.hpp"

#include <QTextDocument>
#include <QUrl>

namespace headway::widgets {
namespace {
const QString kScheme = QStringLiteral("figure");
}

void SetPageView::clear_figures() {
  images_.clear();
  names_.clear();
}

void SetPageView::add_figure(const QString& name, QImage image) {
  if (image.isNull()) return;
  if (images_.insert_or_assign(name, std::move(image)).second) names_.push_back(name);
}

QImage SetPageView::figure(const QString& name) const {
  const auto it = images_.find(name);
  return it == images_.end() ? QImage() : it->second;
}

void SetPageView::show_page(const QString& tables_html) {
  QString html;
  if (!names_.empty()) html += QStringLiteral("<table cellspacing=\"6\">");
  for (std::size_t k = 0; k < names_.size(); k += 2) {
    html += QStringLiteral("<tr>");
    for (std::size_t j = k; j < std::min(k + 2, names_.size()); ++j) {
      const QImage& image = images_.at(names_[j]);
      html += QStringLiteral("<td><img src=\"%1:%2\" width=\"%3\" height=\"%4\" alt=\"%2\"></td>")
                  .arg(kScheme, names_[j].toHtmlEscaped())
                  .arg(image.width())
                  .arg(image.height());
    }
    html += QStringLiteral("</tr>");
  }
  if (!names_.empty()) html += QStringLiteral("</table>\n");
  setHtml(html + tables_html);
}

QVariant SetPageView::loadResource(int type, const QUrl& name) {
  if (type == QTextDocument::ImageResource && name.scheme() == kScheme) {
    const auto it = images_.find(name.path());
    if (it != images_.end()) return it->second;
  }
  return QTextBrowser::loadResource(type, name);
}

}  // namespace headway::widgets
