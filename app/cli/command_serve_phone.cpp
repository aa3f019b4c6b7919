// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli serve-phone RECORDING: a recording replayed as phyphox serves a measurement, on
// 127.0.0.1 only, for testing `live` (and the window's live mode) without a phone.
#include <QCoreApplication>
#include <QTimer>
#include <iostream>
#include <random>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/read_recording.hpp"
#include "phone_server.hpp"

namespace headway::cli {
using namespace headway::phone;
namespace {

constexpr const char* kUsage = "usage: headway-cli serve-phone RECORDING [options]\n";
constexpr const char* kHelp =
    "  --port P              the port on 127.0.0.1 (default 8080; 0: a free one). The address served is\n"
    "                        printed first on stdout, as 127.0.0.1:PORT\n"
    "  --speed X             experiment seconds per wall second (default 1: real time)\n"
    "  --measuring           measure from the start (as if play was pressed), without /control?cmd=start\n"
    "  --drop-every N        every N-th /get gets no answer (the client waits it out) and its samples are lost\n"
    "  --duplicate-every N   every N-th /get repeats the half second of samples before what it was asked for\n"
    "  --late-every N        every N-th /get holds one sensor's new samples (in turn) back to the next one\n"
    "  --max-requests N      stop after N requests (default: no limit)\n"
    "  --max-seconds S       stop after S seconds (default: the walk's length at the speed, plus 60 s)\n"
    "  --format F            the recording's format, as for run (default: detected)\n"
    "Serves /get (full, value|time-buffer thresholds, single), /control?cmd=start|stop|clear and /config with\n"
    "the buffers of resources/phyphox/headway.phyphox; the walk ends (measuring false) at its last sample.\n";

std::size_t count_option(const Arguments& a, const std::string& name) {
  const auto v = a.number(name);
  if (!v) return 0;
  if (*v < 0 || *v != std::floor(*v)) throw UsageError("--" + name + " must be a whole number, not " + *a.get(name));
  return static_cast<std::size_t>(*v);
}

}  // namespace

int command_serve_phone(const std::vector<std::string>& args) {
  const Arguments a(args,
                    {"port", "speed", "drop-every", "duplicate-every", "late-every", "max-requests", "max-seconds", "format"},
                    {"help", "measuring"});
  if (a.has("help")) {
    std::cout << kUsage << kHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError(std::string("serve-phone needs one RECORDING\n") + kUsage);
  std::optional<RecordingFormat> format;
  if (auto f = a.get("format")) {
    format = parse_recording_format(*f);
    if (!format) throw UsageError("--format must be ipin, msilc, phyphox, sensor-logger or csv, not '" + *f + "'");
  }
  const double speed = a.number("speed").value_or(1.0);
  if (!(speed > 0.0 && speed <= 1000.0)) throw UsageError("--speed must be in (0, 1000]");
  const double port = a.number("port").value_or(8080.0);
  if (port < 0 || port > 65535 || port != std::floor(port)) throw UsageError("--port must be 0 to 65535");
  const Recording rec = read_recording(a.positional()[0], format);
  const ReplayFaults faults{count_option(a, "drop-every"), count_option(a, "duplicate-every"), count_option(a, "late-every")};
  PhyphoxReplay replay(rec, faults, std::to_string(std::random_device{}()));
  PhoneServer server(replay, {speed, a.has("measuring"), count_option(a, "max-requests")});
  if (!server.listen(static_cast<quint16>(port))) {
    std::cerr << "headway-cli serve-phone: cannot listen on 127.0.0.1:" << port << ": " << server.error().toStdString() << '\n';
    return 1;
  }
  std::cout << "127.0.0.1:" << server.port() << std::endl;
  const double max_s = a.number("max-seconds").value_or(replay.span_s() / speed + 60.0);
  if (!(max_s > 0.0)) throw UsageError("--max-seconds must be positive");
  QTimer::singleShot(static_cast<int>(std::min(max_s, 2.0e6) * 1000.0), qApp, &QCoreApplication::quit);
  std::cerr << "headway-cli serve-phone: " << a.positional()[0] << " (" << replay.span_s() << " s) on 127.0.0.1:"
            << server.port() << " at " << speed << "x\n";
  QCoreApplication::exec();
  std::cerr << "headway-cli serve-phone: " << server.requests() << " requests, " << replay.gets() << " /get, "
            << replay.dropped() << " dropped; experiment time " << server.experiment_s() << " s\n";
  return 0;
}

}  // namespace headway::cli
