// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli export (--project FILE | LOG [run options]) --out DIR [--formats png,pdf,svg]
//   [--size WxH] [--dpi N]: the figures (the GUI's own plot widgets, rendered offscreen), an HTML
//   report, and everything `run` writes.
#include <QFile>
#include <QImage>
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "floor_image.hpp"
#include "headway/io/file_output.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/widgets/figure_export.hpp"
#include "headway/widgets/html_report.hpp"
#include "method_options.hpp"
#include "run_outputs.hpp"
#include "run_request.hpp"

namespace headway::cli {
namespace {

widgets::ExportOptions export_options(const Arguments& a) {
  widgets::ExportOptions o;
  if (auto f = a.get("formats")) {
    o.formats.clear();
    for (const QString& part : QString::fromStdString(*f).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      const QString p = part.trimmed().toLower();
      if (p != QLatin1String("png") && p != QLatin1String("pdf") && p != QLatin1String("svg")) {
        throw UsageError("--formats takes png, pdf and svg, not '" + p.toStdString() + "'");
      }
      if (!o.formats.contains(p)) o.formats << p;
    }
    if (o.formats.isEmpty()) throw UsageError("--formats is empty");
  }
  if (auto s = a.get("size")) {
    const auto x = s->find('x');
    if (x == std::string::npos) throw UsageError("--size must be WxH, e.g. 1600x1000");
    const double w = parse_finite(s->substr(0, x), "--size width"), h = parse_finite(s->substr(x + 1), "--size height");
    if (w < 200 || h < 150 || w > 10000 || h > 10000 || w != std::floor(w) || h != std::floor(h)) {
      throw UsageError("--size must be whole pixels between 200x150 and 10000x10000");
    }
    o.width_px = static_cast<int>(w);
    o.height_px = static_cast<int>(h);
  }
  if (auto d = a.number("dpi")) {
    if (*d < 48 || *d > 600 || *d != std::floor(*d)) throw UsageError("--dpi must be a whole number in [48, 600]");
    o.dpi = static_cast<int>(*d);
  }
  return o;
}

}  // namespace

int command_export(const std::vector<std::string>& args) {
  std::set<std::string> value_options = run_value_options();
  value_options.insert({"out", "project", "formats", "size", "dpi"});
  const Arguments a(args, value_options, run_flags());
  const std::string usage =
      "usage: headway-cli export (--project FILE | LOG [run options]) --out DIR\n"
      "         [--formats png,pdf,svg] [--size WxH] [--dpi N]\n";
  if (a.has("help") || a.has("help-all")) {
    std::cout << usage << run_options_help(a);
    return 0;
  }
  const auto out = a.get("out");
  if (!out) throw UsageError("export needs --out DIR\n" + usage);
  const widgets::ExportOptions eo = export_options(a);

  AnalysisOptions options;
  std::string log, plan_file, plan_source;
  std::optional<RecordingFormat> format;
  std::optional<RunRequest> req;  // when a LOG is given
  bool tum = false;
  if (auto project = a.get("project")) {
    if (!a.positional().empty()) throw UsageError("export takes --project FILE or a LOG, not both");
    const Project p = read_project(*project);
    log = resolve_project_path(*project, p.recording_path);
    format = p.format;
    options = analysis_options(p);
    plan_file = *project;  // an embedded plan's image is relative to the project
    options.plan_file = plan_file;
  } else {
    if (a.positional().size() != 1) throw UsageError("export needs --project FILE or one LOG\n" + usage);
    req = run_request(a);
    log = a.positional()[0];
    format = req->format;
    options = req->options;
    plan_file = req->plan_path.value_or("");
    tum = req->tum;
  }
  Recording rec = read_recording(log, format);
  if (req) {
    for (const auto& line : take_plan_beside(*req, log, rec, options, plan_file, plan_source)) std::cerr << line << '\n';
  }
  const Analysis an = analyse(std::move(rec), options);
  const auto summary = write_run_outputs(an, options, *out, {tum, plan_file, plan_source});

  widgets::PlotContext ctx;
  ctx.title = QString::fromStdString(std::filesystem::path(log).filename().string());
  ctx.plan = options.plan;
  ctx.floor_image = load_floor_image(options.plan, plan_file);
  const auto figures = widgets::export_figures(an, ctx, QString::fromStdString(*out), eo);
  write_file_atomically(*out + "/report.html", widgets::html_report(an, options, ctx.title, figures).toStdString());
  for (const auto& w : summary["warnings"]) std::cerr << w.get<std::string>() << '\n';
  std::cerr << run_outcome_line(an, summary) << "; " << figures.size() << " figures and report.html -> " << *out << '\n';
  return 0;
}

}  // namespace headway::cli
