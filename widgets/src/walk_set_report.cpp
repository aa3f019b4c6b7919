// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/walk_set_report.hpp"

#include <QStringList>
#include <cmath>

#include "headway/io/file_output.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/walk_set_plots.hpp"

namespace headway::widgets {
namespace {

QString img(const QByteArray& png, const QString& alt, int width = 0) {
  const QString w = width > 0 ? QStringLiteral(" width=\"%1\"").arg(width) : QString();
  return QStringLiteral("<img%1 alt=\"%2\" src=\"data:image/png;base64,%3\">")
      .arg(w, alt.toHtmlEscaped(), QString::fromLatin1(png.toBase64()));
}

QStringList cells(const QString& row) {
  QString r = row.trimmed();
  if (r.startsWith(QLatin1Char('|'))) r.remove(0, 1);
  if (r.endsWith(QLatin1Char('|'))) r.chop(1);
  QStringList out;
  for (const QString& c : r.split(QLatin1Char('|'))) out << c.trimmed();
  return out;
}

}  // namespace

QString markdown_tables_to_html(const QString& md) {
  QString html;
  const QStringList lines = md.split(QLatin1Char('\n'));
  bool in_table = false, header_done = false;
  for (const QString& line : lines) {
    const QString t = line.trimmed();
    if (t.startsWith(QLatin1Char('|'))) {
      const QStringList c = cells(t);
      if (!in_table) {
        html += QStringLiteral("<table>");
        in_table = true;
        header_done = false;
      }
      if (!c.isEmpty() && c.front().startsWith(QLatin1String("---"))) {
        header_done = true;
        continue;
      }
      const QString tag = header_done ? QStringLiteral("td") : QStringLiteral("th");
      html += QStringLiteral("<tr>");
      for (const QString& x : c) html += QStringLiteral("<%1>%2</%1>").arg(tag, x.toHtmlEscaped());
      html += QStringLiteral("</tr>");
      continue;
    }
    if (in_table) {
      html += QStringLiteral("</table>\n");
      in_table = false;
    }
    if (t.isEmpty()) continue;
    if (t.startsWith(QLatin1String("### "))) html += QStringLiteral("<h3>%1</h3>\n").arg(t.mid(4).toHtmlEscaped());
    else if (t.startsWith(QLatin1String("## "))) html += QStringLiteral("<h2>%1</h2>\n").arg(t.mid(3).toHtmlEscaped());
    else html += QStringLiteral("<p>%1</p>\n").arg(t.toHtmlEscaped());
  }
  if (in_table) html += QStringLiteral("</table>\n");
  return html;
}

std::vector<SetFigure> walk_set_figures(const WalkSetReport& r) {
  std::vector<SetFigure> out;
  for (const DatasetFigures& d : r.figures) {
    if (d.dataset == "all") continue;
    std::vector<std::size_t> members;
    for (std::size_t w = 0; w < r.walks.size(); ++w) {
      if (r.walks[w].dataset == d.dataset) members.push_back(w);
    }
    const QString name = QString::fromStdString(d.dataset);
    ErrorCdfPlot cdf;
    cdf.show_figures(d);
    out.push_back({QStringLiteral("cdf_") + name, plot_png(cdf, 640, 440)});
    WalkErrorsPlot per_walk;
    per_walk.show_walks(QObject::tr("Mean position error per walk, %1").arg(name), r.walks, r.scores, members, r.methods);
    out.push_back({QStringLiteral("walk_errors_") + name, plot_png(per_walk, 640, 440)});
  }
  return out;
}

QString walk_set_report_html(const WalkSetReport& r, const std::vector<SetFigure>& figures) {
  QString body;
  body += QStringLiteral("<h1>%1</h1>\n<p class=\"prov\">%2</p>\n").arg(r.title.toHtmlEscaped(), r.provenance.toHtmlEscaped());
  for (std::size_t k = 0; k + 1 < figures.size(); k += 2) {
    body += QStringLiteral("<div class=\"row\">%1%2</div>\n")
                .arg(img(figures[k].png, figures[k].name), img(figures[k + 1].png, figures[k + 1].name));
  }
  for (const QByteArray& png : r.sweep_pngs) body += img(png, QStringLiteral("sweep")) + QStringLiteral("\n");
  body += markdown_tables_to_html(r.tables_md);
  body += QStringLiteral("<h2>Walks</h2>\n<div class=\"walks\">");
  for (std::size_t w = 0; w < r.walks.size(); ++w) {
    const WalkEntry& e = r.walks[w];
    const WalkScore& s = r.scores[w];
    QString caption = QString::fromStdString(e.name).toHtmlEscaped();
    if (!s.ok) caption += QStringLiteral("<br><span class=\"fail\">%1</span>").arg(QString::fromStdString(s.error).toHtmlEscaped());
    for (Method m : r.methods) {
      if (s.ok && !std::isnan(s.mean_m(m))) {
        caption += QStringLiteral("<br><span style=\"color:%1\">%2 %3 m</span>")
                       .arg(method_color(m).name(), QString::fromLatin1(to_string(m)).toUpper())
                       .arg(s.mean_m(m), 0, 'f', 2);
      }
    }
    const QString picture = w < r.walk_pngs.size() && !r.walk_pngs[w].isEmpty() ? img(r.walk_pngs[w], QString::fromStdString(e.name), 300)
                                                                               : QString();
    const QString link = w < r.walk_links.size() ? r.walk_links[w] : QString();
    body += QStringLiteral("<figure>%1<figcaption>%2</figcaption></figure>")
                .arg(link.isEmpty() ? picture : QStringLiteral("<a href=\"%1\">%2</a>").arg(link.toHtmlEscaped(), picture), caption);
  }
  body += QStringLiteral("</div>\n");
  return QStringLiteral(
             "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>%1</title><style>"
             "body{font-family:'DejaVu Sans',sans-serif;margin:24px;color:#222}"
             "table{border-collapse:collapse;margin:8px 0 18px}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px}"
             "th{background:#f2f2f2}.row img{margin-right:8px}.prov{color:#666;font-size:12px}"
             ".walks{display:flex;flex-wrap:wrap}figure{margin:6px;font-size:11px;width:300px}.fail{color:#b00}"
             "</style></head><body>\n%2</body></html>\n")
      .arg(r.title.toHtmlEscaped(), body);
}

void write_walk_set_report(const std::string& dir, const WalkSetReport& r) {
  const std::vector<SetFigure> figures = walk_set_figures(r);
  for (const SetFigure& f : figures) write_file_atomically(dir + "/" + f.name.toStdString() + ".png", f.png.toStdString());
  write_file_atomically(dir + "/report.html", walk_set_report_html(r, figures).toStdString());
}

}  // namespace headway::widgets
