// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/walk_set_report.hpp"

#include <QStringList>
#include <filesystem>
#include <set>

#include "headway/io/file_output.hpp"
#include "headway/widgets/walk_set_plots.hpp"
#include "set_figures.hpp"
#include "walk_set_table.hpp"

namespace headway::widgets {
namespace {

QStringList cells(const QString& row) {
  QString r = row.trimmed();
  if (r.startsWith(QLatin1Char('|'))) r.remove(0, 1);
  if (r.endsWith(QLatin1Char('|'))) r.chop(1);
  QStringList out;
  for (const QString& c : r.split(QLatin1Char('|'))) out << c.trimmed();
  return out;
}

QString lazy_img(const QString& file, const QString& alt, int width_px, int height_px) {
  const QString size = width_px > 0 ? QStringLiteral(" width=\"%1\" height=\"%2\"").arg(width_px).arg(height_px) : QString();
  return QStringLiteral("<img loading=\"lazy\"%1 alt=\"%2\" src=\"%3\">").arg(size, alt.toHtmlEscaped(), relative_url(file));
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
        html += QStringLiteral("<table>\n");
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
      html += QStringLiteral("</tr>\n");
      continue;
    }
    if (in_table) {
      html += QStringLiteral("</table>\n");
      in_table = false;
    }
    if (t.isEmpty()) continue;
    if (t.startsWith(QLatin1String("### "))) html += QStringLiteral("<h3>%1</h3>\n").arg(t.mid(4).toHtmlEscaped());
    else if (t.startsWith(QLatin1String("## "))) html += QStringLiteral("<h2>%1</h2>\n").arg(t.mid(3).toHtmlEscaped());
    else html += QStringLiteral("<p>%1</p>\n").arg(escaped_wrapped(t));
  }
  if (in_table) html += QStringLiteral("</table>\n");
  return html;
}

std::vector<SetFigure> walk_set_figures(const WalkSetReport& r) {
  std::vector<SetFigure> out;
  for (const SetFigureSpec& spec : set_figure_specs(r.figures, r.walks)) {
    const std::unique_ptr<QCustomPlot> plot = make_set_figure(spec, r.figures, r.walks, r.scores, r.methods);
    out.push_back({QString::fromStdString(r.figures[spec.dataset].dataset), QStringLiteral("figures/%1.png").arg(spec.name),
                   spec.caption, plot_png(*plot, spec.width_px, spec.height_px), spec.width_px, spec.height_px});
  }
  return out;
}

QString walk_set_report_html(const WalkSetReport& r, const std::vector<SetFigure>& figures) {
  QString body = QStringLiteral("<h1>%1</h1>\n<p class=\"prov\">%2</p>\n").arg(r.title.toHtmlEscaped(), escaped_wrapped(r.provenance));
  body += QStringLiteral("<p>Contents: <a href=\"#figures\">figures</a> · <a href=\"#tables\">tables</a> · "
                         "<a href=\"#worst\">the worst walks</a> · <a href=\"#walks-table\">every walk</a>. The figures are "
                         "the PNG files in figures/ beside this page; each walk's outputs are in walks/.</p>\n");
  body += QStringLiteral("<h2 id=\"figures\">Figures</h2>\n");
  for (std::size_t k = 0; k < figures.size(); ++k) {
    const SetFigure& f = figures[k];
    if (k == 0 || f.dataset != figures[k - 1].dataset) {
      if (k > 0) body += QStringLiteral("</div>\n");
      body += QStringLiteral("<h3>%1</h3>\n<div class=\"figures\">\n").arg(f.dataset.toHtmlEscaped());
    }
    body += lazy_img(f.file, f.caption, f.width_px, f.height_px) + QStringLiteral("\n");
  }
  if (!figures.empty()) body += QStringLiteral("</div>\n");
  if (!r.sweep_figures.empty()) body += QStringLiteral("<h3>Sweep</h3>\n<div class=\"figures\">\n");
  for (const QString& file : r.sweep_figures) body += lazy_img(file, QObject::tr("Sensitivity: %1").arg(file), 0, 0) + QStringLiteral("\n");
  if (!r.sweep_figures.empty()) body += QStringLiteral("</div>\n");
  body += QStringLiteral("<div id=\"tables\">\n") + markdown_tables_to_html(r.tables_md) + QStringLiteral("</div>\n");
  body += worst_walks_html(r);
  body += walks_table_html(r);
  return QStringLiteral(
             "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>%1</title>\n<style>\n"
             "body{font-family:'DejaVu Sans',sans-serif;margin:24px;color:#222}\n"
             "table{border-collapse:collapse;margin:8px 0 18px}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px}\n"
             "th{background:#f2f2f2}.prov{color:#666;font-size:12px}img{max-width:100%;height:auto}\n"
             ".figures{display:flex;flex-wrap:wrap;gap:8px}.gallery{display:flex;flex-wrap:wrap}\n"
             "figure{margin:6px;font-size:11px;width:240px}.fail{color:#b00}.best{font-weight:bold}\n"
             "#walks th{cursor:pointer;position:sticky;top:0}#walks td:nth-child(n+4){text-align:right}\n"
             "#walks th[data-sorted=up]::after{content:' \\25B2'}#walks th[data-sorted=down]::after{content:' \\25BC'}\n"
             "</style></head><body>\n%2</body></html>\n")
      .arg(r.title.toHtmlEscaped(), body);
}

void write_walk_set_report(const std::string& dir, const WalkSetReport& r) {
  const std::vector<SetFigure> figures = walk_set_figures(r);
  std::error_code ec;
  std::filesystem::create_directories(dir + "/figures", ec);
  if (ec) throw std::runtime_error(dir + "/figures: cannot create: " + ec.message());
  for (const SetFigure& f : figures) write_file_atomically(dir + "/" + f.file.toStdString(), f.png.toStdString());
  write_file_atomically(dir + "/report.html", walk_set_report_html(r, figures).toStdString());
}

}  // namespace headway::widgets
