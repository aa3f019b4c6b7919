// SPDX-License-Identifier: GPL-3.0-or-later
#include "particle_cloud_layer.hpp"

#include <algorithm>

#include "headway/widgets/method_style.hpp"

namespace headway::widgets {

ParticleCloudLayer::ParticleCloudLayer(QCustomPlot* plot, const QString& layer) : QCPLayerable(plot, layer) {}

void ParticleCloudLayer::set_cloud(int step, const std::vector<Particle>& particles,
                                   const std::vector<std::array<double, 4>>& killed_moves, const MapMatchingStepInfo& info) {
  dots_.clear();
  double heaviest = 0.0;
  for (const Particle& p : particles) heaviest = std::max(heaviest, p.weight);
  for (const Particle& p : particles) {
    if (!(p.weight > 0.0)) continue;  // dead: drawn by its killed move
    dots_.push_back({p.x_m, p.y_m, 70 + static_cast<int>(110.0 * p.weight / heaviest)});  // translucent: density shows
  }
  killed_ = killed_moves;
  caption_ = QObject::tr("MPF particles at step %1: %2 entered, %3 died at a wall, %4 alive%5")
                 .arg(step + 1)
                 .arg(info.alive_before)
                 .arg(info.died)
                 .arg(info.alive_after)
                 .arg(info.resampled ? QObject::tr(", resampled") : QString());
  if (info.recovery > 0 && info.recovery <= 3) caption_ += QObject::tr(", every particle died: recovered (attempt %1)").arg(info.recovery);
  if (info.recovery > 3) caption_ += QObject::tr(", every particle died: the walls were ignored");
}

void ParticleCloudLayer::clear_cloud() {
  dots_.clear();
  killed_.clear();
  caption_.clear();
}

void ParticleCloudLayer::applyDefaultAntialiasingHint(QCPPainter* painter) const { painter->setAntialiasing(true); }

QRect ParticleCloudLayer::clipRect() const { return parentPlot()->axisRect()->rect(); }

void ParticleCloudLayer::draw(QCPPainter* painter) {
  if (dots_.empty() && killed_.empty()) return;
  const QCPAxis* x = parentPlot()->xAxis;
  const QCPAxis* y = parentPlot()->yAxis;
  // The killed moves first, faint: where the hypotheses were going when a wall stopped them.
  painter->setPen(QPen(QColor(200, 30, 30, 150), 1.2));
  for (const auto& m : killed_) {
    painter->drawLine(QPointF(x->coordToPixel(m[0]), y->coordToPixel(m[1])), QPointF(x->coordToPixel(m[2]), y->coordToPixel(m[3])));
  }
  // A pale halo under the dots, then the dots in a dark purple: they stand out over MPF's own trail.
  painter->setPen(Qt::NoPen);
  painter->setBrush(QColor(255, 255, 255, 170));
  for (const Dot& d : dots_) painter->drawEllipse(QPointF(x->coordToPixel(d.x_m), y->coordToPixel(d.y_m)), 2.8, 2.8);
  QColor c = method_color(Method::mpf).darker(150);
  for (const Dot& d : dots_) {
    c.setAlpha(d.alpha);
    painter->setBrush(c);
    painter->drawEllipse(QPointF(x->coordToPixel(d.x_m), y->coordToPixel(d.y_m)), 1.6, 1.6);
  }
  // The caption, bottom left inside the axis rect, on a pale box.
  const QRect r = parentPlot()->axisRect()->rect();
  const QFontMetrics fm(painter->font());
  const QRect text = fm.boundingRect(caption_).adjusted(-4, -2, 4, 2);
  const QRect box(r.left() + 6, r.bottom() - 6 - text.height(), text.width(), text.height());
  painter->setPen(Qt::NoPen);
  painter->setBrush(QColor(255, 255, 255, 215));
  painter->drawRect(box);
  painter->setPen(method_color(Method::mpf).darker(130));
  painter->drawText(box, Qt::AlignCenter, caption_);
}

}  // namespace headway::widgets
