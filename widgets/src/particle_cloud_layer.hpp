// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The map's drawing of MPF's particle cloud at the cursor's step: the live particles as small
// purple dots (the heavier, the more opaque), the moves that died at a wall at that step as faint
// red strokes from where they started to where they hit, and a caption with the counts.
#include <array>
#include <qcustomplot.h>
#include <vector>

#include "headway/mapmatching/particle_filter.hpp"

namespace headway::widgets {

class ParticleCloudLayer : public QCPLayerable {
 public:
  ParticleCloudLayer(QCustomPlot* plot, const QString& layer);
  void set_cloud(int step, const std::vector<Particle>& particles, const std::vector<std::array<double, 4>>& killed_moves,
                 const MapMatchingStepInfo& info);
  void clear_cloud();
  int live_points() const { return static_cast<int>(dots_.size()); }
  int killed_moves() const { return static_cast<int>(killed_.size()); }
  QString caption() const { return caption_; }

 protected:
  void applyDefaultAntialiasingHint(QCPPainter* painter) const override;
  void draw(QCPPainter* painter) override;
  QRect clipRect() const override;

 private:
  struct Dot {
    double x_m = 0.0, y_m = 0.0;
    int alpha = 255;
  };
  std::vector<Dot> dots_;
  std::vector<std::array<double, 4>> killed_;
  QString caption_;
};

}  // namespace headway::widgets
