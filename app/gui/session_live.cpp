// SPDX-License-Identifier: GPL-3.0-or-later
// The session during and after a live walk (session.hpp): its options, its frames, its recording.
#include <QFileInfo>

#include "session.hpp"

namespace headway::gui {

AnalysisOptions Session::live_options() const {
  AnalysisOptions o = analysis_options(project_);
  o.plan_file = project_path_.isEmpty() ? recording_path().toStdString() : project_path_.toStdString();
  return o;
}

void Session::show_live(std::shared_ptr<const Analysis> analysis) {
  ++compute_generation_;  // a recomputation under way would draw the recording opened before
  analysis_ = std::move(analysis);
  Q_EMIT analysisReady();
}

void Session::open_live_recording(const QString& path) {
  Project p = project_;
  p.recording_path = QFileInfo(path).absoluteFilePath().toStdString();
  undo_.clear();
  project_ = p;
  project_path_.clear();
  unsaved_new_ = true;
  find_plan_on_load_ = !project_.plan && !project_.directions_deg;
  recording_.reset();
  analysis_.reset();
  load_floor_image();
  Q_EMIT projectChanged();
  start_load();
}

}  // namespace headway::gui
