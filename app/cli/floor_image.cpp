// SPDX-License-Identifier: GPL-3.0-or-later
#include "floor_image.hpp"

#include <iostream>

#include "headway/pipeline/project.hpp"

namespace headway::cli {

QImage load_floor_image(const std::optional<Plan>& plan, const std::string& relative_to_file) {
  if (!plan || !plan->image || plan->image->path.empty()) return {};
  const std::string path = resolve_project_path(relative_to_file, plan->image->path);
  QImage img(QString::fromStdString(path));
  if (img.isNull()) std::cerr << path << ": warning: cannot read the floor image; the map is drawn without it\n";
  return img;
}

}  // namespace headway::cli
