// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli plan-image PLAN.json --out IMAGE.png [--px-per-m N]: draws the plan's corridors and
// places the image in the plan (the plan file gains its "image" entry).
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/plan/plan.hpp"
#include "headway/widgets/plan_painter.hpp"

namespace headway::cli {

int command_plan_image(const std::vector<std::string>& args) {
  const Arguments a(args, {"out", "px-per-m"}, {"help"});
  constexpr const char* usage = "usage: headway-cli plan-image PLAN.json --out IMAGE.png [--px-per-m N]\n";
  if (a.has("help")) {
    std::cout << usage;
    return 0;
  }
  const auto out = a.get("out");
  if (a.positional().size() != 1 || !out) throw UsageError(usage);
  widgets::PlanImageOptions o;
  if (auto v = a.number("px-per-m")) {
    if (*v <= 0 || *v > 200) throw UsageError("--px-per-m must be in (0, 200]");
    o.pixels_per_metre = *v;
  }
  const std::string& plan_path = a.positional()[0];
  Plan plan = read_plan(plan_path);
  widgets::PlanImage img = widgets::render_plan_image(plan, o);
  if (!img.image.save(QString::fromStdString(*out), "PNG")) {
    throw std::runtime_error(*out + ": cannot write the image");
  }
  img.placement.path = std::filesystem::relative(std::filesystem::absolute(*out),
                                                 std::filesystem::absolute(plan_path).parent_path())
                           .string();
  plan.image = img.placement;
  write_plan(plan_path, plan);
  std::cerr << img.image.width() << "x" << img.image.height() << " px -> " << *out << '\n';
  return 0;
}

}  // namespace headway::cli
