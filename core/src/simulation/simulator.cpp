// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/simulation/simulator.hpp"

#include <Eigen/Geometry>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/pdr/step_length.hpp"

namespace headway {
namespace {

struct SimStep {
  double t0_s, period_s, length_m;
  double heading0_deg, turn_deg;  ///< walking direction at the step's start, and its change over the step
  bool starts_turn = false;       ///< the first step of a turn: the walker is at a corner
  std::size_t leg = 0;
};

// The corridors of the walk: for each leg the line at the leg's nominal direction through the
// walker's mean position on its straight steps; corners where consecutive lines meet.
std::vector<Corridor> corridors_along(const SimScenario& s, const std::vector<Eigen::Vector2d>& leg_mean,
                                      Eigen::Vector2d start, Eigen::Vector2d end) {
  const std::size_t n = s.legs.size();
  std::vector<Eigen::Vector2d> dir(n);
  for (std::size_t l = 0; l < n; ++l) {
    dir[l] = {std::sin(deg_to_rad(s.legs[l].heading_deg)), std::cos(deg_to_rad(s.legs[l].heading_deg))};
  }
  auto project = [&](std::size_t l, const Eigen::Vector2d& p) { return leg_mean[l] + dir[l] * dir[l].dot(p - leg_mean[l]); };
  std::vector<Eigen::Vector2d> corner(n + 1);
  corner[0] = project(0, start);
  corner[n] = project(n - 1, end);
  for (std::size_t l = 1; l < n; ++l) {
    Eigen::Matrix2d m;
    m << dir[l - 1], -dir[l];
    if (std::abs(m.determinant()) < 1e-6) {  // parallel legs (a U-turn): meet half-way
      corner[l] = 0.5 * (project(l - 1, leg_mean[l]) + leg_mean[l]);
    } else {
      const Eigen::Vector2d ts = m.colPivHouseholderQr().solve(leg_mean[l] - leg_mean[l - 1]);
      corner[l] = leg_mean[l - 1] + ts(0) * dir[l - 1];
    }
  }
  std::vector<Corridor> out;
  for (std::size_t l = 0; l < n; ++l) {
    Corridor c;
    c.name = "leg " + std::to_string(l + 1);
    c.x0_m = corner[l].x();
    c.y0_m = corner[l].y();
    // The end point is placed along the nominal direction so the corridor's direction is exact.
    const double len = std::max(1.0, dir[l].dot(corner[l + 1] - corner[l]));
    c.x1_m = c.x0_m + len * dir[l].x();
    c.y1_m = c.y0_m + len * dir[l].y();
    c.both_ways = false;  // the paper's D holds the walked directions
    out.push_back(c);
  }
  return out;
}

// Level frame (x right, y forward, z up) -> device frame, phone flat with the top of the screen
// forward, pitched about x and rolled about y.
Eigen::Matrix3d level_to_device(double pitch_deg, double roll_deg) {
  const Eigen::Matrix3d device_to_level =
      (Eigen::AngleAxisd(deg_to_rad(pitch_deg), Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(deg_to_rad(roll_deg), Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  return device_to_level.transpose();
}

std::vector<SimStep> plan_steps(const SimScenario& s, std::mt19937_64& rng) {
  std::normal_distribution<double> len(s.step_length_m, s.step_length_sd_m), per(s.step_period_s, s.step_period_sd_s),
      offset(0.0, s.leg_offset_sd_deg);
  auto period = [&] { return std::max(0.3, per(rng)); };
  auto length = [&] { return std::max(0.2, len(rng)); };
  std::vector<SimStep> steps;
  double t = s.stand_start_s;
  double heading = wrap360(s.legs.front().heading_deg + offset(rng));
  for (std::size_t l = 0; l < s.legs.size(); ++l) {
    const SimLeg& leg = s.legs[l];
    t += leg.pause_s;
    int straight = leg.steps;
    if (l > 0) {
      const double target = wrap360(leg.heading_deg + offset(rng));
      const double delta = angle_diff(target, heading) + leg.extra_turn_deg;
      const int wanted = leg.turn_steps >= 0 ? leg.turn_steps : s.turn_steps;
      const int n = std::clamp(wanted, 1, std::max(1, straight - 1));
      for (int k = 0; k < n; ++k) {
        const double p = period();
        steps.push_back({t, p, 0.85 * length(), wrap360(heading + delta * k / n), delta / n, k == 0, l});
        t += p;
      }
      straight -= n;
      heading = target;
    }
    for (int k = 0; k < straight; ++k) {
      const double p = period();
      steps.push_back({t, p, length(), heading, 0.0, false, l});
      t += p;
    }
  }
  return steps;
}

}  // namespace

SimResult simulate_walk(const SimScenario& s) {
  if (s.legs.empty()) throw std::invalid_argument("a scenario needs at least one leg");
  if (!(s.rate_hz >= 10.0)) throw std::invalid_argument("the sample rate must be at least 10 Hz");
  std::mt19937_64 rng(s.seed);
  const std::vector<SimStep> steps = plan_steps(s, rng);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double g = 9.80665, dt = 1.0 / s.rate_hz;
  const double t_end = steps.back().t0_s + steps.back().period_s + s.stand_end_s;
  const auto n = static_cast<std::size_t>(t_end * s.rate_hz);

  Eigen::Matrix3d soft = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) soft(i, j) += s.soft_iron[i][j];
  const Eigen::Vector3d hard(s.hard_iron_ut[0], s.hard_iron_ut[1], 0.0);
  const GeographicLib::LocalCartesian enu(s.origin_lat_deg, s.origin_lon_deg, 0.0);

  SimResult r;
  r.steps = static_cast<int>(steps.size());
  std::string& out = r.ipin_log;
  out.reserve(n * 200);
  out += "% LogFile created by the 'GetSensorData' App for Android.\n";
  out += "% Simulated by Headway: scenario '" + s.name + "', seed " + std::to_string(s.seed) + "\n";
  out += "% Manufacturer:\tHeadway simulator\n% Model:\thand-held phone, " + std::to_string(s.rate_hz) + " Hz\n";
  r.truth_csv = "t_s,x_m,y_m,heading_deg\n";
  char line[200];

  double x = 0.0, y = 0.0, fused = 0.0, walked_m = 0.0, next_ref_m = s.reference_spacing_m;
  double prev_phone_heading = steps.front().heading0_deg;
  std::size_t k = 0, last_corner = 0;
  std::vector<Eigen::Vector2d> leg_sum(s.legs.size(), Eigen::Vector2d::Zero());
  std::vector<double> leg_count(s.legs.size(), 0.0);
  auto add_reference = [&](double t) {
    r.reference_points.push_back({t, x, y, 0.0});
    double lat = 0, lon = 0, h = 0;
    enu.Reverse(x, y, 0.0, lat, lon, h);
    std::snprintf(line, sizeof line, "POSI;%.4f;%zu;%.12f;%.12f;4;1\n", t, r.reference_points.size(), lat, lon);
    out += line;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    while (k + 1 < steps.size() && t >= steps[k + 1].t0_s) ++k;
    const SimStep& st = steps[k];
    const bool walking = t >= st.t0_s && t < st.t0_s + st.period_s;
    const double phase = walking ? (t - st.t0_s) / st.period_s : 0.0;
    double heading = st.heading0_deg;  // standing before the first step, or during a pause
    if (walking) heading = wrap360(st.heading0_deg + st.turn_deg * phase);
    else if (t >= st.t0_s + st.period_s) heading = wrap360(st.heading0_deg + st.turn_deg);
    if (walking) {
      const double v = st.length_m / st.period_s;
      x += v * dt * std::sin(deg_to_rad(heading));
      y += v * dt * std::cos(deg_to_rad(heading));
      walked_m += v * dt;
    }
    if (walking && st.turn_deg == 0.0) {
      leg_sum[st.leg] += Eigen::Vector2d(x, y);
      leg_count[st.leg] += 1.0;
    }
    // Reference points, as a surveyor marks them: the start, every corner, and every
    // reference_spacing_m of walking.
    if (i == 0) {
      add_reference(t);
    } else if (walking && st.starts_turn && k != last_corner) {
      last_corner = k;
      add_reference(t);
    } else if (walking && walked_m >= next_ref_m) {
      next_ref_m += s.reference_spacing_m;
      add_reference(t);
    }
    // The phone yaws with the stride (a left and a right step: one sway period per two steps).
    const double stride_phase = walking ? (static_cast<double>(k % 2) + phase) / 2.0 : 0.0;
    const double phone_heading = wrap360(heading + (walking ? s.sway_deg * std::sin(2 * std::numbers::pi * stride_phase) : 0.0));
    r.trajectory.push_back({t, x, y, phone_heading});
    if (i % static_cast<std::size_t>(std::max(1.0, std::round(s.rate_hz / 10.0))) == 0) {
      std::snprintf(line, sizeof line, "%.2f,%.4f,%.4f,%.3f\n", t, x, y, heading);
      r.truth_csv += line;
    }
    const double yaw_rate_dps = angle_diff(phone_heading, prev_phone_heading) / dt;  // clockwise
    prev_phone_heading = phone_heading;

    // Gait: vertical specific force with valleys at step boundaries; its peak − valley is the
    // amplitude that gives the step's length by the default step length model (excursion) for this
    // walker's K: L = K·(amp·(T/T₀)²)^¼, so amp = (L/K)⁴·(T₀/T)².
    const double amp = walking ? std::pow(st.length_m / s.step_k, 4.0) *
                                     std::pow(kReferenceStepPeriodS / st.period_s, 2.0)
                               : 0.0;
    const double a_vert = -0.5 * amp * std::cos(2.0 * std::numbers::pi * phase);
    const double a_fwd = walking ? 0.3 * amp * std::sin(2.0 * std::numbers::pi * phase) : 0.0;
    const double jitter = walking ? s.tilt_jitter_deg * std::sin(2.0 * std::numbers::pi * phase) : 0.0;
    const Eigen::Matrix3d r_ld = level_to_device(s.pitch_deg + jitter, s.roll_deg + 0.5 * jitter);
    const Eigen::Vector3d f_level(0.0, a_fwd, g + a_vert);
    const Eigen::Vector3d acc = r_ld * f_level + s.accel_noise_mps2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    Eigen::Vector3d gyr = r_ld * Eigen::Vector3d(0.0, 0.0, -deg_to_rad(yaw_rate_dps));
    for (int a = 0; a < 3; ++a) gyr(a) += deg_to_rad(s.gyro_bias_dps[a] + s.gyro_noise_dps * unit(rng));

    // Eq. 3: the geomagnetic field in the level frame, local anomalies, soft and hard iron, tilt.
    const double hr = deg_to_rad(phone_heading);
    Eigen::Vector3d m_h(-s.field_horizontal_ut * std::sin(hr), s.field_horizontal_ut * std::cos(hr), -s.field_down_ut);
    for (const SimAnomaly& an : s.anomalies) {
      const double d2 = (x - an.x_m) * (x - an.x_m) + (y - an.y_m) * (y - an.y_m);
      const double w = std::exp(-d2 / (2.0 * an.radius_m * an.radius_m));
      m_h += w * Eigen::Vector3d(an.field_ut[0], an.field_ut[1], an.field_ut[2]);
    }
    const Eigen::Vector3d mag =
        r_ld * (soft * m_h + hard) + s.mag_noise_ut * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));

    // The phone's own orientation: a tilt-compensated compass fused with the gyro (eq. 6).
    const Eigen::Vector3d up = acc.normalized();
    const Eigen::Vector3d east = mag.cross(up), north = up.cross(east);
    const double compass = wrap360(rad_to_deg(std::atan2(east.y(), north.y())));
    if (i == 0) {
      fused = compass;
    } else {
      const double p = fused - rad_to_deg(gyr.dot(up)) * dt;
      fused = wrap360(p + s.fusion_weight * angle_diff(compass, p));
    }
    const double pitch = rad_to_deg(std::asin(std::clamp(up.y(), -1.0, 1.0)));
    const double roll = rad_to_deg(std::atan2(-up.x(), up.z()));

    const double sensor_t = 1000.0 + t;
    std::snprintf(line, sizeof line, "ACCE;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t, sensor_t, acc.x(), acc.y(), acc.z());
    out += line;
    std::snprintf(line, sizeof line, "GYRO;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t, sensor_t, gyr.x(), gyr.y(), gyr.z());
    out += line;
    std::snprintf(line, sizeof line, "MAGN;%.4f;%.4f;%.4f;%.4f;%.4f;3\n", t, sensor_t, mag.x(), mag.y(), mag.z());
    out += line;
    // GetSensorData's YawZ is counter-clockwise: the negated azimuth, in (−180, 180].
    std::snprintf(line, sizeof line, "AHRS;%.4f;%.4f;%.3f;%.3f;%.3f;0;0;0;3\n", t, sensor_t, pitch, roll,
                  wrap180(-fused));
    out += line;
  }
  add_reference(static_cast<double>(n - 1) * dt);

  r.plan.name = s.name;
  std::vector<Eigen::Vector2d> leg_mean(s.legs.size());
  for (std::size_t l = 0; l < s.legs.size(); ++l) {
    leg_mean[l] = leg_count[l] > 0 ? Eigen::Vector2d(leg_sum[l] / leg_count[l]) : Eigen::Vector2d(x, y);
  }
  r.plan.corridors = corridors_along(s, leg_mean, {0.0, 0.0}, {x, y});
  return r;
}

std::vector<std::string> paper_scenario_names() {
  return {"sessi-4th-floor", "rectangle-3rd-floor", "circle-at-corner", "b-to-c-5th-floor", "c-to-b-5th-floor"};
}

SimScenario scenario_by_name(const std::string& name) {
  SimScenario s;
  s.name = name;
  if (name == "sessi-4th-floor") {
    // Section 4: C → A → B, corridors at 125°, 90°, 0° and 270°, 314 steps, phone held level.
    s.legs = {{125.0, 80}, {90.0, 80}, {0.0, 80}, {270.0, 74}};
    s.anomalies.push_back({60.0, -30.0, 3.0, {7.0, -5.0, 3.0}});
    s.seed = 4;
  } else if (name == "rectangle-3rd-floor") {
    // Section 4.3: a rectangular corridor walked with right-angle (right) turns.
    s.legs = {{90.0, 45}, {180.0, 25}, {270.0, 45}, {0.0, 25}};
    s.seed = 3;
  } else if (name == "circle-at-corner") {
    // Figure 14: the rectangle again, turning a full circle at the second corner.
    s.legs = {{90.0, 45}, {180.0, 33, 360.0, 11}, {270.0, 45}, {0.0, 25}};
    s.seed = 14;
  } else if (name == "b-to-c-5th-floor") {
    // Section 4.3: B → C, three obvious right turns; the walker stops for 4 s before the third leg.
    s.legs = {{0.0, 40}, {90.0, 30}, {180.0, 20, 0.0, -1, 4.0}, {270.0, 40}};
    s.anomalies.push_back({10.0, 20.0, 2.0, {-5.0, 6.0, 2.0}});
    s.seed = 5;
  } else if (name == "c-to-b-5th-floor") {
    // The way back, C → B: three left turns.
    s.legs = {{90.0, 40}, {0.0, 20}, {270.0, 30}, {180.0, 40}};
    s.anomalies.push_back({-10.0, 20.0, 2.0, {-5.0, 6.0, 2.0}});
    s.seed = 6;
  } else if (name == "magnetic-clasp") {
    // For the lessons: the rectangle walked with a phone in a case with a magnetic clasp. The
    // clasp's hard iron (about 24 µT against a 33 µT horizontal field) turns the compass by up to
    // about 45°: the predictable five-term error at its worst, where GHD snaps to the wrong
    // corridor and KHD learns the error.
    s.legs = {{90.0, 45}, {180.0, 25}, {270.0, 45}, {0.0, 25}};
    s.hard_iron_ut[0] = 24.0;
    s.hard_iron_ut[1] = -14.0;
    s.seed = 7;
  } else if (name == "one-hour-loop") {
    for (int lap = 0; lap < 47; ++lap) {
      for (SimLeg leg : std::vector<SimLeg>{{90.0, 45}, {180.0, 25}, {270.0, 45}, {0.0, 25}}) s.legs.push_back(leg);
    }
    s.seed = 60;
  } else {
    throw std::invalid_argument("unknown scenario '" + name + "'");
  }
  return s;
}

std::vector<SimWalker> paper_walkers() {
  // Section 4.3: four men (two about 1.80 m, two about 1.75 m) and two women (1.62 m, 1.58 m).
  return {{"walker 1 (m, 1.80 m)", 1.80, 0.56, 0.47}, {"walker 2 (m, 1.80 m)", 1.80, 0.53, 0.44},
          {"walker 3 (m, 1.75 m)", 1.75, 0.55, 0.46}, {"walker 4 (m, 1.75 m)", 1.75, 0.52, 0.43},
          {"walker 5 (f, 1.62 m)", 1.62, 0.50, 0.42}, {"walker 6 (f, 1.58 m)", 1.58, 0.49, 0.44}};
}

SimScenario with_walker(SimScenario s, const SimWalker& w) {
  s.step_length_m = 0.41 * w.height_m;
  s.step_period_s = w.step_period_s;
  s.step_k = w.step_k;
  return s;
}

}  // namespace headway
