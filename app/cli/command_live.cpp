// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli live ADDRESS --out DIR: a walk streamed from phyphox on a phone, written to
// DIR/recording.csv as it arrives, and analysed as `run` analyses it when the walk ends.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/file_output.hpp"
#include "live_session.hpp"
#include "run_request.hpp"

namespace headway::cli {
using namespace headway::phone;
namespace {

constexpr const char* kUsage = "usage: headway-cli live ADDRESS --out DIR [options] [run options]\n";
constexpr const char* kHelp =
    "  ADDRESS               the phone's address as phyphox shows it with remote access on: 192.168.1.20:8080\n"
    "  --out DIR             recording.csv (written as samples arrive), link.json and what run writes\n"
    "  --no-start            do not start the measurement (/control?cmd=start): press play on the phone\n"
    "  --poll-ms N           time from one request for new samples to the next (default 100)\n"
    "  --idle-s S            the walk has ended when no sample came for S seconds (default 5)\n"
    "  --timeout-ms N        longest wait for one answer (default 2000); a lost link is retried\n"
    "  --max-seconds S       stop after S seconds (default: when the walk ends)\n"
    "The walk ends when the phone stops measuring, when no sample came for --idle-s, at Ctrl+C or\n"
    "--max-seconds; the saved recording is then analysed with the run options below.\n";

nlohmann::json figures_json(const LiveRecording& rec) {
  nlohmann::json sensors = nlohmann::json::object();
  for (LiveSensor s : kLiveSensors) {
    const auto& f = rec.figures()[s];
    if (f.written + f.duplicates + f.stale + f.invalid == 0) continue;
    sensors[to_string(s)] = {{"written", f.written},  {"duplicates", f.duplicates}, {"stale", f.stale},
                             {"invalid", f.invalid},  {"gaps", f.gaps},             {"gap_s", f.gap_s},
                             {"rate_hz", f.rate_hz},  {"first_t_s", f.first_t_s},   {"last_t_s", f.last_t_s}};
  }
  nlohmann::json gaps = nlohmann::json::array();
  for (const auto& g : rec.gaps()) gaps.push_back({{"sensor", to_string(g.sensor)}, {"from_t_s", g.from_t_s}, {"to_t_s", g.to_t_s}});
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : rec.warnings()) warnings.push_back(w.to_string());
  return {{"sensors", sensors}, {"gaps", gaps}, {"chunks", rec.figures().chunks},
          {"delay_max_s", rec.figures().delay_max_s}, {"warnings", warnings}};
}

double positive(const Arguments& a, const std::string& name, double fallback) {
  const double v = a.number(name).value_or(fallback);
  if (!(v > 0.0)) throw UsageError("--" + name + " must be positive");
  return v;
}

}  // namespace

int command_live(const std::vector<std::string>& args) {
  std::set<std::string> value_options = run_value_options();
  value_options.insert({"out", "poll-ms", "idle-s", "timeout-ms", "max-seconds"});
  std::set<std::string> flags = run_flags();
  flags.insert("no-start");
  const Arguments a(args, value_options, flags);
  if (a.has("help") || a.has("help-all")) {
    std::cout << kUsage << kHelp << "Run options:\n" << run_options_help(a);
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError(std::string("live needs one ADDRESS\n") + kUsage);
  const auto out_dir = a.get("out");
  if (!out_dir) throw UsageError(std::string("live needs --out DIR\n") + kUsage);
  if (a.has("format")) throw UsageError("live writes a Headway CSV: --format is not for live");
  RunRequest req = run_request(a);  // read first: a bad option is said before the walk, not after
  req.format = RecordingFormat::plain_csv;
  LiveSessionOptions o;
  o.address = a.positional()[0];
  o.start = !a.has("no-start");
  o.poll_ms = static_cast<int>(positive(a, "poll-ms", 100.0));
  o.idle_s = positive(a, "idle-s", 5.0);
  o.timeout_ms = static_cast<int>(positive(a, "timeout-ms", 2000.0));
  o.max_seconds = a.has("max-seconds") ? positive(a, "max-seconds", 0.0) : 0.0;
  std::filesystem::create_directories(*out_dir);
  const std::string csv = (std::filesystem::path(*out_dir) / "recording.csv").string();
  LiveRecording rec(csv, o.address);
  std::cerr << "live: " << o.address << " -> " << csv << '\n';
  nlohmann::json link = run_live_session(o, rec);
  rec.close();
  link.update(figures_json(rec));
  write_file_atomically((std::filesystem::path(*out_dir) / "link.json").string(), link.dump(2) + '\n');
  for (const auto& w : link["warnings"]) std::cerr << w.get<std::string>() << '\n';
  run_on_recording(req, csv, *out_dir);
  return 0;
}

}  // namespace headway::cli
