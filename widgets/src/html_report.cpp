// SPDX-License-Identifier: GPL-3.0-or-later
// The HTML report of an analysis: its tables, parameters, warnings and figures in one file.
#include "headway/widgets/html_report.hpp"

#include <map>

#include "headway/base/angles.hpp"
#include "headway/version.hpp"
#include "headway/widgets/method_style.hpp"

namespace headway::widgets {
namespace {
QString num(double v, int decimals = 2) { return QString::number(v, 'f', decimals); }
QString esc(const QString& s) { return s.toHtmlEscaped(); }

QString report_head(const QString& title) {
  return QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Headway report: ") +
         esc(title) + QStringLiteral("</title>\n<style>body{font-family:sans-serif;max-width:1250px;margin:2em auto;"
                                     "color:#222}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;"
                                     "padding:4px 10px;text-align:right}th{background:#eee}td:first-child,th:first-child"
                                     "{text-align:left}img{max-width:100%;border:1px solid #ddd;margin:.5em 0}"
                                     ".warn{color:#8a5a00}</style></head><body>\n");
}

// The position error's statistics at the reference points, and the mean heading error against the truth.
void append_position_table(QString& h, const Analysis& a, const std::vector<Method>& shown) {
  h += QStringLiteral("<h2>Position error at the reference points (m)</h2>\n<table><tr><th></th>");
  for (Method m : shown) h += QStringLiteral("<th style=\"color:") + method_color(m).name() + "\">" + esc(method_label(m)) + "</th>";
  h += QStringLiteral("</tr>\n");
  const char* rows[] = {"min", "mean", "max", "std", "rmse", "p75"};
  for (const char* row : rows) {
    h += QStringLiteral("<tr><td>") + QString::fromLatin1(row) + "</td>";
    for (Method m : shown) {
      const auto& e = a.result(m).position_error_m;
      double v = 0.0;
      if (e) {
        const std::string r(row);
        v = r == "min" ? e->min : r == "mean" ? e->mean : r == "max" ? e->max : r == "std" ? e->std : r == "rmse" ? e->rmse : e->p75;
      }
      h += QStringLiteral("<td>") + (e ? num(v) : QStringLiteral("–")) + "</td>";
    }
    h += QStringLiteral("</tr>\n");
  }
  h += QStringLiteral("<tr><td>heading vs truth (°)</td>");
  for (Method m : shown) {
    const auto& e = a.result(m).heading_error_vs_truth_deg;
    h += QStringLiteral("<td>") + (e ? num(e->mean) : QStringLiteral("–")) + "</td>";
  }
  h += QStringLiteral("</tr>\n");
  h += QStringLiteral("</table>\n");
}

void append_corridor_table(QString& h, const Analysis& a, const std::vector<Method>& shown) {
  h += QStringLiteral("<h2>Heading error per corridor direction (°, |error| over the fitted segments)</h2>\n");
  h += QStringLiteral("<table><tr><th>direction</th><th>steps</th>");
  for (Method m : shown) h += QStringLiteral("<th>mean ") + QString::fromLatin1(to_string(m)).toUpper() + "</th><th>max</th>";
  h += QStringLiteral("</tr>\n");
  std::map<double, std::vector<std::vector<double>>> per_dir;  // per direction, per method shown
  for (std::size_t k = 0; k < shown.size(); ++k) {
    for (auto& [d, errors] : heading_errors_by_direction(a, shown[k])) {
      per_dir[d].resize(shown.size());
      per_dir[d][k] = std::move(errors);
    }
  }
  for (const auto& [d, errs] : per_dir) {
    h += QStringLiteral("<tr><td>") + num(d, 1) + "°</td><td>" + QString::number(errs[0].size()) + "</td>";
    for (const auto& e : errs) {
      const ErrorStats s = error_stats(e);
      h += QStringLiteral("<td>") + num(s.mean) + "</td><td>" + num(s.max) + "</td>";
    }
    h += QStringLiteral("</tr>\n");
  }
  h += QStringLiteral("</table>\n");
}

void append_parameters(QString& h, const Analysis& a, const AnalysisOptions& o) {
  h += QStringLiteral("<h2>Parameters</h2>\n<table>");
  auto param = [&](const QString& name, const QString& value) {
    h += QStringLiteral("<tr><td>") + esc(name) + "</td><td>" + esc(value) + "</td></tr>\n";
  };
  QStringList dirs;
  for (double d : a.directions_deg) dirs << num(d, 3);
  param(QStringLiteral("corridor directions (°)"), dirs.isEmpty() ? QStringLiteral("none") : dirs.join(", "));
  param(QStringLiteral("turn threshold T (°)"), num(o.methods.turn_threshold_deg, 1));
  param(QStringLiteral("training steps N"), QString::number(o.methods.train_steps));
  param(QStringLiteral("gate G (°)"), num(o.methods.gate_deg, 1));
  param(QStringLiteral("Kalman p0, q, r (deg²)"),
        QString::number(o.methods.kf_p0) + ", " + QString::number(o.methods.kf_q) + ", " + QString::number(o.methods.kf_r));
  param(QStringLiteral("step length model, K"), QString::fromLatin1(to_string(o.pdr.step_length_model)) + ", " + num(o.pdr.step_k, 3));
  param(QStringLiteral("declination (°)"), num(o.pdr.declination_deg, 2));
  param(QStringLiteral("start (m, s)"), num(a.pdr().start_x_m) + ", " + num(a.pdr().start_y_m) + " at " + num(a.pdr().start_time_s, 3));
  h += QStringLiteral("</table>\n");
}

// The recording's and the PDR's warnings.
void append_warnings(QString& h, const Analysis& a) {
  h += QStringLiteral("<h2>Warnings</h2>\n");
  std::vector<Diagnostic> warnings = a.recording().warnings;
  warnings.insert(warnings.end(), a.pdr().warnings.begin(), a.pdr().warnings.end());
  if (warnings.empty()) h += QStringLiteral("<p>None.</p>\n");
  else {
    h += QStringLiteral("<ul>");
    for (const Diagnostic& d : warnings) h += QStringLiteral("<li class=\"warn\">") + esc(QString::fromStdString(d.to_string())) + "</li>";
    h += QStringLiteral("</ul>\n");
  }
}

// Every figure inline, as a PNG in a data URL, and the closing credits.
void append_figures_and_end(QString& h, const std::vector<ExportedFigure>& figures) {
  h += QStringLiteral("<h2>Figures</h2>\n");
  for (const ExportedFigure& f : figures) {
    h += QStringLiteral("<h3>") + esc(f.name) + QStringLiteral("</h3>\n<img alt=\"") + esc(f.name) +
         QStringLiteral("\" src=\"data:image/png;base64,") + QString::fromLatin1(f.png_bytes.toBase64()) + "\">\n";
  }
  h += QStringLiteral("<p><small>Made by Headway %1, commit %2. Methods: OHD, GHD, LHD and KHD of Kalman-filter "
                      "heading compensation (ISPRS Int. J. Geo-Inf. 2016, 5, 98).</small></p>\n</body></html>\n")
           .arg(esc(QString::fromLatin1(kVersionLine)), esc(QString::fromLatin1(kGitCommit)));
}

}  // namespace

QString html_report(const Analysis& a, const AnalysisOptions& o, const QString& title,
                    const std::vector<ExportedFigure>& figures) {
  QString h = report_head(title);
  h += QStringLiteral("<h1>Headway report: ") + esc(title) + QStringLiteral("</h1>\n");
  h += QStringLiteral("<p>Recording <code>") + esc(QString::fromStdString(a.recording().source_path)) +
       QStringLiteral("</code> (") + QString::fromLatin1(to_string(a.recording().format)) + QStringLiteral("), ") +
       QString::number(a.pdr().steps.size()) + QStringLiteral(" steps, heading source ") +
       QString::fromLatin1(to_string(a.pdr().heading_source)) + QStringLiteral(".</p>\n");
  if (a.methods) {
    const std::vector<Method> shown = a.methods_run();
    append_position_table(h, a, shown);
    append_corridor_table(h, a, shown);
  } else {
    h += QStringLiteral("<p class=\"warn\">No corridor directions were given: the heading methods did not run.</p>\n");
  }
  append_parameters(h, a, o);
  append_warnings(h, a);
  append_figures_and_end(h, figures);
  return h;
}
}  // namespace headway::widgets
