// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli: Headway's command line. Thin: it parses, calls core, writes files.
#include <QApplication>
#include <iostream>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/version.hpp"
#include "huge_pages.hpp"
#include "parameter_flags.hpp"

namespace {
constexpr const char* kUsage =
    "usage: headway-cli COMMAND [options]   (headway-cli COMMAND --help for its options)\n"
    "commands:\n"
    "  run LOG --out DIR       PDR and the heading methods on a recording\n"
    "  headings STEPS.csv --directions LIST --out OUT.csv\n"
    "                          the four heading methods on per-step headings and gyro sums\n"
    "  simulate --scenario NAME --out DIR\n"
    "                          a simulated walk (IPIN logfile, plan, truth) with known truth\n"
    "  reproduce --out FILE.md the paper's Tables 1-5 on the simulated scenarios\n"
    "  plan-image PLAN.json --out IMAGE.png\n"
    "                          draws the plan's corridors and places the image in the plan\n"
    "  export (--project FILE | LOG [run options]) --out DIR [--formats png,pdf,svg] [--size WxH] [--dpi N]\n"
    "                          every figure (offscreen), an HTML report, and what run writes\n"
    "  batch (LOG... | FOLDER) --out DIR [run options] [--jobs N]\n"
    "                          many recordings: per-recording outputs and one table of metrics\n"
    "  new-project LOG [--plan PLAN.json] --out FILE.headway\n"
    "                          a project file for the desktop application\n"
    "  evaluate SET... --out DIR [run options] [--sweep OPTION=V1,V2,...] [--folds group]\n"
    "                          every method on a set of walks: tables, a paired bootstrap, cross-validated sweeps\n"
    "  calibrate LOG --out PROFILE.json\n"
    "                          fits the walker's Weinberg K and heading offset on a recording with truth\n"
    "  serve-phone RECORDING [--port P] [--speed X] [--drop-every N] [--duplicate-every N] [--late-every N]\n"
    "                          replays a recording over phyphox's remote-access interface on 127.0.0.1\n"
    "  live ADDRESS --out DIR [run options]\n"
    "                          a walk streamed from phyphox on a phone, saved as it comes, analysed when it ends\n"
    "  parameters [--format markdown|json]\n"
    "                          every parameter: its flag, its key in projects and summary.json, range, default\n"
    "  --version               the version and the git commit of this build\n";
}

int main(int argc, char** argv) {
  headway::cli::use_huge_pages(argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "headway-cli " << headway::kVersionLine << '\n';
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "run") return headway::cli::command_run(args);
    if (command == "headings") return headway::cli::command_headings(args);
    if (command == "simulate") return headway::cli::command_simulate(args);
    if (command == "reproduce") return headway::cli::command_reproduce(args);
    if (command == "batch") return headway::cli::command_batch(args);
    if (command == "new-project") return headway::cli::command_new_project(args);
    if (command == "calibrate") return headway::cli::command_calibrate(args);
    if (command == "parameters") return headway::cli::command_parameters(args);
    if (command == "serve-phone" || command == "live") {
      QCoreApplication app(argc, argv);
      return command == "live" ? headway::cli::command_live(args) : headway::cli::command_serve_phone(args);
    }
    if (command == "plan-image" || command == "export" || command == "evaluate") {
      // Qt draws offscreen when there is no display: no X server or Xvfb is needed.
      if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM") && !qEnvironmentVariableIsSet("DISPLAY") &&
          !qEnvironmentVariableIsSet("WAYLAND_DISPLAY")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
      }
      QApplication app(argc, argv);
      if (command == "evaluate") return headway::cli::command_evaluate(args);
      return command == "export" ? headway::cli::command_export(args) : headway::cli::command_plan_image(args);
    }
    std::cerr << "headway-cli: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const headway::cli::UsageError& e) {
    std::cerr << "headway-cli " << command << ": " << e.what() << '\n';
    return 2;
  } catch (const headway::InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "headway-cli " << command << ": error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "headway-cli " << command << ": error: " << e.what() << '\n';
    return 2;
  }
}
