// SPDX-License-Identifier: GPL-3.0-or-later
#include "walk_set_table.hpp"

#include <QUrl>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "headway/evaluation/set_tables.hpp"
#include "headway/widgets/method_style.hpp"

namespace headway::widgets {
namespace {

constexpr int kThumbnailWidthPx = 240, kThumbnailHeightPx = 190;  // half the trajectories figure
constexpr qsizetype kLongestStatusShown = 240;                      // a failure's message, in characters

QString method_name(Method m) { return QString::fromLatin1(to_string(m)).toUpper(); }

QString text_of(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString figure_of(const WalkSetReport& r, std::size_t w) { return w < r.walk_figures.size() ? r.walk_figures[w] : QString(); }

QString link_of(const WalkSetReport& r, std::size_t w) { return w < r.walk_links.size() ? r.walk_links[w] : QString(); }

double mean_of(const WalkScore& s, Method m) { return s.ok ? s.mean_m(m) : std::nan(""); }

// Sorts the rows by the column whose header is clicked (again: the other way), numbers as numbers
// and empty cells last; shows only the rows of the group and the column and rows of the method
// chosen, and how many rows are shown.
const char* const kTableScript = R"(<script>
(function () {
  var table = document.getElementById('walks'), body = table.tBodies[0];
  var heads = Array.prototype.slice.call(table.tHead.rows[0].cells);
  var group = document.getElementById('walks-group'), method = document.getElementById('walks-method');
  var count = document.getElementById('walks-count');
  var methodOf = heads.map(function (h) { return h.getAttribute('data-method') || ''; });
  function number(cell) {
    var t = cell.textContent.trim();
    if (t === '') return null;
    var v = Number(t);
    return isNaN(v) ? null : v;
  }
  var sorted = -1, direction = 1;
  heads.forEach(function (h, i) {
    h.addEventListener('click', function () {
      direction = sorted === i ? -direction : 1;
      sorted = i;
      var rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        var x = number(a.cells[i]), y = number(b.cells[i]);
        if (x !== null && y !== null) return direction * (x - y);
        if (x !== null) return -1;
        if (y !== null) return 1;
        return direction * a.cells[i].textContent.localeCompare(b.cells[i].textContent);
      });
      rows.forEach(function (r) { body.appendChild(r); });
      heads.forEach(function (x, k) { x.setAttribute('data-sorted', k === i ? (direction > 0 ? 'up' : 'down') : ''); });
    });
  });
  function filter() {
    var g = group.value, m = method.value, column = methodOf.indexOf(m), shown = 0;
    heads.forEach(function (h, k) { if (methodOf[k]) h.hidden = m !== '' && methodOf[k] !== m; });
    Array.prototype.forEach.call(body.rows, function (r) {
      var dataset = r.cells[0].textContent, key = 'group:' + dataset + ' / ' + r.cells[1].textContent;
      var show = (g === '' || g === 'dataset:' + dataset || g === key) && (m === '' || number(r.cells[column]) !== null);
      r.hidden = !show;
      methodOf.forEach(function (x, k) { if (x) r.cells[k].hidden = m !== '' && x !== m; });
      if (show) ++shown;
    });
    count.textContent = shown + ' of ' + body.rows.length + ' walks';
  }
  group.addEventListener('change', filter);
  method.addEventListener('change', filter);
  filter();
})();
</script>
)";

// The filters: every dataset and its groups, every method.
QString filter_controls(const WalkSetReport& r) {
  std::map<std::string, std::set<std::string>> groups;
  std::vector<std::string> datasets;  // in order of first appearance
  for (const WalkEntry& w : r.walks) {
    if (!groups.count(w.dataset)) datasets.push_back(w.dataset);
    groups[w.dataset].insert(w.group);
  }
  QString html = QStringLiteral("<p class=\"filters\"><label>Group <select id=\"walks-group\"><option value=\"\">every group</option>\n");
  for (const std::string& d : datasets) {
    html += QStringLiteral("<option value=\"dataset:%1\">%1: every group</option>\n").arg(text_of(d));
    for (const std::string& g : groups[d]) {
      html += QStringLiteral("<option value=\"group:%1 / %2\">%1 / %2</option>\n").arg(text_of(d), text_of(g));
    }
  }
  html += QStringLiteral("</select></label> <label>Method <select id=\"walks-method\"><option value=\"\">every method</option>");
  for (Method m : r.methods) html += QStringLiteral("<option value=\"%1\">%2</option>").arg(QString::fromLatin1(to_string(m)), method_name(m));
  return html + QStringLiteral("</select></label> <span id=\"walks-count\"></span> Click a column's header to sort by it.</p>\n");
}

QString walk_row(const WalkSetReport& r, std::size_t w, bool with_figures) {
  const WalkEntry& e = r.walks[w];
  const WalkScore& s = r.scores[w];
  const QString link = link_of(r, w);
  const QString name = text_of(e.name);
  QString row = QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td>")
                    .arg(text_of(e.dataset), text_of(e.group),
                         link.isEmpty() ? name : QStringLiteral("<a href=\"%1\">%2</a>").arg(relative_url(link), name));
  if (s.ok) row += QStringLiteral("<td>%1</td><td>%2</td><td>%3</td>").arg(s.steps).arg(s.distance_m, 0, 'f', 1).arg(s.truth_points);
  else row += QStringLiteral("<td></td><td></td><td></td>");
  double best = INFINITY;
  for (Method m : r.methods) best = std::min(best, std::isnan(mean_of(s, m)) ? INFINITY : mean_of(s, m));
  for (Method m : r.methods) {
    const double v = mean_of(s, m);
    if (std::isnan(v)) row += QStringLiteral("<td>–</td>");
    else row += QString::fromLatin1(v == best ? "<td class=\"best\">%1</td>" : "<td>%1</td>").arg(v, 0, 'f', 2);
  }
  QString status = s.ok ? (s.has_methods ? QStringLiteral("ok") : QStringLiteral("no corridor directions")) : QString::fromStdString(s.error);
  if (status.size() > kLongestStatusShown) status = status.left(kLongestStatusShown) + QStringLiteral("…");
  row += QString::fromLatin1(s.ok ? "<td>%1</td>" : "<td class=\"fail\">%1</td>").arg(status.toHtmlEscaped());
  if (with_figures) {
    const QString figure = figure_of(r, w);
    row += figure.isEmpty() ? QStringLiteral("<td></td>") : QStringLiteral("<td><a href=\"%1\">trajectories</a></td>").arg(relative_url(figure));
  }
  return row + QStringLiteral("</tr>\n");
}

}  // namespace

QString relative_url(const QString& path) { return QString::fromLatin1(QUrl::toPercentEncoding(path, "/")); }

QString escaped_wrapped(const QString& text) {
  constexpr qsizetype kLine = 800;
  QString out = text.toHtmlEscaped();
  qsizetype line_start = 0;
  for (qsizetype i = 0; i < out.size(); ++i) {
    if (out[i] == QLatin1Char('\n')) line_start = i + 1;
    else if (out[i] == QLatin1Char(' ') && i - line_start >= kLine) {
      out[i] = QLatin1Char('\n');
      line_start = i + 1;
    }
  }
  return out;
}

QString worst_walks_html(const WalkSetReport& r) {
  std::map<std::size_t, std::set<Method>> worst_of;  // walk: the methods it is among the worst of
  for (Method m : r.methods) {
    std::vector<std::pair<double, std::size_t>> by_error;
    for (std::size_t w = 0; w < r.walks.size(); ++w) {
      if (!std::isnan(mean_of(r.scores[w], m))) by_error.emplace_back(-mean_of(r.scores[w], m), w);
    }
    const std::size_t n = std::min(by_error.size(), kWorstWalksListed);
    std::partial_sort(by_error.begin(), by_error.begin() + static_cast<std::ptrdiff_t>(n), by_error.end());
    for (std::size_t k = 0; k < n; ++k) worst_of[by_error[k].second].insert(m);
  }
  if (worst_of.empty()) return {};
  std::vector<std::pair<double, std::size_t>> order;  // by the highest of its errors among those methods
  for (const auto& [w, methods] : worst_of) {
    double highest = 0.0;
    for (Method m : methods) highest = std::max(highest, mean_of(r.scores[w], m));
    order.emplace_back(-highest, w);
  }
  std::sort(order.begin(), order.end());
  QString html = QStringLiteral("<h2 id=\"worst\">The worst walks</h2>\n<p>The %1 walks with the highest mean error of each method, "
                                "%2 walks in all (bold: the methods it is among the worst of); the other %3 are in the table "
                                "below and in walks.csv.</p>\n<div class=\"gallery\">\n")
                     .arg(kWorstWalksListed).arg(order.size()).arg(r.walks.size() - order.size());
  for (const auto& [key, w] : order) {
    const QString figure = figure_of(r, w), link = link_of(r, w), name = text_of(r.walks[w].name);
    QString picture = figure.isEmpty() ? QString()
                                       : QStringLiteral("<img loading=\"lazy\" width=\"%1\" height=\"%2\" alt=\"%3\" src=\"%4\">")
                                             .arg(kThumbnailWidthPx).arg(kThumbnailHeightPx).arg(name, relative_url(figure));
    if (!link.isEmpty() && !picture.isEmpty()) picture = QStringLiteral("<a href=\"%1\">%2</a>").arg(relative_url(link), picture);
    QString caption = name;
    for (Method m : r.methods) {
      const double v = mean_of(r.scores[w], m);
      if (std::isnan(v)) continue;
      const QString text = QStringLiteral("%1 %2 m").arg(method_name(m)).arg(v, 0, 'f', 2);
      caption += QStringLiteral("<br><span style=\"color:%1\">%2</span>")
                     .arg(method_color(m).name(), worst_of[w].count(m) ? QStringLiteral("<b>%1</b>").arg(text) : text);
    }
    html += QStringLiteral("<figure>%1<figcaption>%2</figcaption></figure>\n").arg(picture, caption);
  }
  return html + QStringLiteral("</div>\n");
}

QString walks_table_html(const WalkSetReport& r) {
  bool with_figures = false;
  for (std::size_t w = 0; w < r.walks.size(); ++w) with_figures = with_figures || !figure_of(r, w).isEmpty();
  QString html = QStringLiteral("<h2 id=\"walks-table\">Every walk</h2>\n<p>Each walk's mean position error at the truth points "
                                "after the start (m) per method, the lowest of the walk in bold; the walk's name links to its "
                                "own outputs.</p>\n");
  html += filter_controls(r);
  html += QStringLiteral("<table id=\"walks\"><thead><tr><th>dataset</th><th>group</th><th>walk</th><th>steps</th>"
                         "<th>length (m)</th><th>truth points</th>");
  for (Method m : r.methods) html += QStringLiteral("<th data-method=\"%1\">%2 (m)</th>").arg(QString::fromLatin1(to_string(m)), method_name(m));
  html += QStringLiteral("<th>status</th>%1</tr></thead>\n<tbody>\n").arg(with_figures ? QStringLiteral("<th>figure</th>") : QString());
  for (std::size_t w = 0; w < r.walks.size(); ++w) html += walk_row(r, w, with_figures);
  return html + QStringLiteral("</tbody></table>\n") + QString::fromLatin1(kTableScript);
}

}  // namespace headway::widgets
