// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Walks panel's Set tab: a page of HTML whose images are figures the page holds, named
// `figure:NAME` (the report's figures), followed by the summary's tables.
#include <QImage>
#include <QString>
#include <QTextBrowser>
#include <map>
#include <vector>

namespace headway::widgets {

class SetPageView : public QTextBrowser {
 public:
  using QTextBrowser::QTextBrowser;
  void clear_figures();
  /// Keeps a figure under its name, for the next show_page.
  void add_figure(const QString& name, QImage image);
  /// The figure kept under the name (a null image when there is none).
  QImage figure(const QString& name) const;
  /// The figures kept, two to a row, then `tables_html`.
  void show_page(const QString& tables_html);
  std::size_t figure_count() const { return names_.size(); }

 protected:
  QVariant loadResource(int type, const QUrl& name) override;

 private:
  std::map<QString, QImage> images_;
  std::vector<QString> names_;  ///< in the order added
};

}  // namespace headway::widgets
