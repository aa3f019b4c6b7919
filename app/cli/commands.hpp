// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

namespace headway::cli {

/// Each command returns the process exit status: 0 success, 2 bad input or usage.
int command_run(const std::vector<std::string>& args);
int command_headings(const std::vector<std::string>& args);
int command_simulate(const std::vector<std::string>& args);
int command_reproduce(const std::vector<std::string>& args);
int command_plan_image(const std::vector<std::string>& args);
int command_export(const std::vector<std::string>& args);
int command_batch(const std::vector<std::string>& args);
int command_new_project(const std::vector<std::string>& args);
int command_calibrate(const std::vector<std::string>& args);
int command_evaluate(const std::vector<std::string>& args);
/// Need a QCoreApplication (Qt Network).
int command_serve_phone(const std::vector<std::string>& args);
int command_live(const std::vector<std::string>& args);

}  // namespace headway::cli
