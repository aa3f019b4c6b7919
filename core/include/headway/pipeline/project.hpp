// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A Headway project (.headway, JSON): the recording, the plan with its corridors, the options and
// the GUI's view state. Paths are stored relative to the project file's folder when they can be.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "headway/pipeline/analysis.hpp"
#include "headway/io/recording.hpp"

namespace headway {

/// A guided lesson: a project prepared for teaching, with what to look at and what to try.
struct Lesson {
  std::string title;
  std::string text;                  ///< paragraphs separated by blank lines
  std::vector<Method> methods_shown; ///< the methods drawn when it opens; empty: all
};

/// The project's parameters (its base) are every option of the parameter table; the file keeps
/// them all, each under its key (format version 2; version 1 files, which kept some, still open).
struct Project : Parameters {
  std::string recording_path;                  ///< as stored: relative to the project folder, or absolute
  std::optional<RecordingFormat> format;       ///< forced format, else detected
  std::optional<Plan> plan;                    ///< embedded; its image path relative to the project folder
  std::optional<std::vector<double>> directions_deg;  ///< typed directions, used instead of the plan's
  bool directions_from_walk = false;           ///< no plan or typed directions: the walk's own axes
  std::optional<Lesson> lesson;                ///< when the project is a guided lesson
  nlohmann::json view = nlohmann::json::object();  ///< the GUI's state, kept as it is
  /// Walls painted in the GUI's walls layer over the plan's floor image; not in the JSON: a save
  /// writes them as a walls mask beside the project and names it in the plan's image.walls_mask.
  std::shared_ptr<const PaintedWalls> painted_walls;
};

/// A lesson from its JSON ({"title", "text", "methods_shown": ["ohd", ...]}); throws InputError.
Lesson lesson_from_json(const nlohmann::json& j, const std::string& path);
nlohmann::json lesson_to_json(const Lesson& l);

std::string project_to_json(const Project& p);
/// Throws InputError naming `path` and what is wrong.
Project project_from_json(const std::string& text, const std::string& path);
Project read_project(const std::string& path);
void write_project(const std::string& path, const Project& p);  ///< atomically

/// The recording's path resolved against the project file's folder.
std::string resolve_project_path(const std::string& project_file, const std::string& stored);

AnalysisOptions analysis_options(const Project& p);

}  // namespace headway
