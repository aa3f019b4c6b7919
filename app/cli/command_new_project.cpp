// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli new-project LOG [--plan PLAN.json] [--directions LIST] [--lesson LESSON.json] --out FILE.headway:
// a project the GUI opens, with the plan embedded and paths relative to the project file; with
// --lesson, a guided lesson (title, text, the methods it shows) the GUI shows beside it.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/plan/plan.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/pipeline/project.hpp"
#include "method_options.hpp"
#include "parameter_flags.hpp"

namespace headway::cli {
namespace fs = std::filesystem;

int command_new_project(const std::vector<std::string>& args) {
  std::set<std::string> value_options = parameter_flags();
  value_options.insert({"out", "plan", "lesson", "directions"});
  const Arguments a(args, value_options, {"help", "help-all"});
  constexpr const char* usage =
      "usage: headway-cli new-project LOG [--plan PLAN.json] [--directions LIST|walk] [--lesson LESSON.json]\n"
      "                            [parameters] --out FILE.headway\n";
  if (a.has("help") || a.has("help-all")) {
    std::cout << usage << "Parameters (kept in the project under their keys):\n" << parameter_help(a.has("help-all"));
    return 0;
  }
  const auto out = a.get("out");
  if (a.positional().size() != 1 || !out) throw UsageError(usage);
  const fs::path project_dir = fs::absolute(*out).parent_path();
  Project p;
  p.recording_path = fs::relative(fs::absolute(a.positional()[0]), project_dir).string();
  apply_parameter_flags(a, p, std::cerr);
  try {
    validate(p.methods);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  p.directions_deg = directions_option(a);
  p.directions_from_walk = a.get("directions") == std::optional<std::string>("walk");
  if (auto plan_path = a.get("plan")) {
    p.plan = read_plan(*plan_path);
    if (p.plan->image && !p.plan->image->path.empty()) {
      const fs::path img = resolve_project_path(*plan_path, p.plan->image->path);
      p.plan->image->path = fs::relative(img, project_dir).string();
    }
  }
  if (auto lesson_path = a.get("lesson")) {
    const std::string text = read_text_file(*lesson_path);
    try {
      p.lesson = lesson_from_json(nlohmann::json::parse(text), *lesson_path);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(*lesson_path, 0, std::string("not valid JSON: ") + e.what());
    }
  }
  fs::create_directories(project_dir);
  write_project(*out, p);
  std::cerr << "project -> " << *out << '\n';
  return 0;
}

}  // namespace headway::cli
