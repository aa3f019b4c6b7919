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

constexpr double kGravityMps2 = 9.80665;

// The walker along the planned steps, sample by sample.
struct WalkerState {
  double x_m = 0.0, y_m = 0.0, walked_m = 0.0;
  std::size_t step = 0;                    // the step under way, or the last one begun
  std::vector<Eigen::Vector2d> leg_sum_m;  // positions summed over each leg's straight walking
  std::vector<double> leg_samples;         // the samples summed
};

// Where the walker is in its step at one sample.
struct GaitPhase {
  bool walking = false;
  double phase = 0.0;        // through the step, 0 to 1
  double heading_deg = 0.0;  // the walking direction
};

// The surveyor's reference marks so far.
struct ReferenceMarks {
  double next_m = 0.0;          // walked distance of the next regular mark
  std::size_t last_corner = 0;  // the step of the last corner marked
};

// The raw sensors of one sample, device frame.
struct ImuSample {
  Eigen::Vector3d acc_mps2, gyr_rps, mag_ut;
};

// The phone's own orientation: its fused heading and its tilt.
struct PhoneOrientation {
  double fused_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
};

// Soft and hard iron (eq. 3): the soft iron's matrix acts on the horizontal components.
struct IronDistortion {
  Eigen::Matrix3d soft;
  Eigen::Vector3d hard_ut;
};

IronDistortion iron_distortion(const SimScenario& s) {
  Eigen::Matrix3d soft = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) soft(i, j) += s.soft_iron[i][j];
  return {soft, Eigen::Vector3d(s.hard_iron_ut[0], s.hard_iron_ut[1], 0.0)};
}

void append_log_header(std::string& out, const SimScenario& s) {
  out += "% LogFile created by the 'GetSensorData' App for Android.\n";
  out += "% Simulated by Headway: scenario '" + s.name + "', seed " + std::to_string(s.seed) + "\n";
  out += "% Manufacturer:\tHeadway simulator\n% Model:\thand-held phone, " + std::to_string(s.rate_hz) + " Hz\n";
}

// Moves the walker through one sample of its planned steps.
GaitPhase walk_one_sample(WalkerState& w, const std::vector<SimStep>& steps, double t, double dt) {
  while (w.step + 1 < steps.size() && t >= steps[w.step + 1].t0_s) ++w.step;
  const SimStep& st = steps[w.step];
  GaitPhase g;
  g.walking = t >= st.t0_s && t < st.t0_s + st.period_s;
  g.phase = g.walking ? (t - st.t0_s) / st.period_s : 0.0;
  g.heading_deg = st.heading0_deg;  // standing before the first step, or during a pause
  if (g.walking) g.heading_deg = wrap360(st.heading0_deg + st.turn_deg * g.phase);
  else if (t >= st.t0_s + st.period_s) g.heading_deg = wrap360(st.heading0_deg + st.turn_deg);
  if (g.walking) {
    const double v = st.length_m / st.period_s;
    w.x_m += v * dt * std::sin(deg_to_rad(g.heading_deg));
    w.y_m += v * dt * std::cos(deg_to_rad(g.heading_deg));
    w.walked_m += v * dt;
  }
  if (g.walking && st.turn_deg == 0.0) {
    w.leg_sum_m[st.leg] += Eigen::Vector2d(w.x_m, w.y_m);
    w.leg_samples[st.leg] += 1.0;
  }
  return g;
}

// Reference points, as a surveyor marks them: the start, every corner, and every
// reference_spacing_m of walking. True when sample i is one.
bool reference_due(std::size_t i, const GaitPhase& g, const WalkerState& w, const std::vector<SimStep>& steps,
                   double spacing_m, ReferenceMarks& marks) {
  if (i == 0) return true;
  if (g.walking && steps[w.step].starts_turn && w.step != marks.last_corner) {
    marks.last_corner = w.step;
    return true;
  }
  if (g.walking && w.walked_m >= marks.next_m) {
    marks.next_m += spacing_m;
    return true;
  }
  return false;
}

void add_reference_point(SimResult& r, const GeographicLib::LocalCartesian& enu, double t, double x_m, double y_m) {
  r.reference_points.push_back({t, x_m, y_m, 0.0});
  double lat = 0, lon = 0, h = 0;
  enu.Reverse(x_m, y_m, 0.0, lat, lon, h);
  char line[200];
  std::snprintf(line, sizeof line, "POSI;%.4f;%zu;%.12f;%.12f;4;1\n", t, r.reference_points.size(), lat, lon);
  r.ipin_log += line;
}

// The phone yaws with the stride (a left and a right step: one sway period per two steps).
double phone_heading_deg(const SimScenario& s, const GaitPhase& g, std::size_t step) {
  const double stride_phase = g.walking ? (static_cast<double>(step % 2) + g.phase) / 2.0 : 0.0;
  return wrap360(g.heading_deg + (g.walking ? s.sway_deg * std::sin(2 * std::numbers::pi * stride_phase) : 0.0));
}

// The exact path: every sample into the trajectory, the truth CSV at 10 Hz.
void record_truth(SimResult& r, const SimScenario& s, std::size_t i, double t, const WalkerState& w,
                  const GaitPhase& g, double phone_heading) {
  r.trajectory.push_back({t, w.x_m, w.y_m, phone_heading});
  if (i % static_cast<std::size_t>(std::max(1.0, std::round(s.rate_hz / 10.0))) == 0) {
    char line[200];
    std::snprintf(line, sizeof line, "%.2f,%.4f,%.4f,%.3f\n", t, w.x_m, w.y_m, g.heading_deg);
    r.truth_csv += line;
  }
}

// The level → device rotation at one sample: the phone's pitch and roll, jittering with the gait.
Eigen::Matrix3d device_rotation(const SimScenario& s, const GaitPhase& g) {
  const double jitter = g.walking ? s.tilt_jitter_deg * std::sin(2.0 * std::numbers::pi * g.phase) : 0.0;
  return level_to_device(s.pitch_deg + jitter, s.roll_deg + 0.5 * jitter);
}

// Gait: vertical specific force with valleys at step boundaries; its peak − valley is the
// amplitude that gives the step's length by the default step length model (excursion) for this
// walker's K: L = K·(amp·(T/T₀)²)^¼, so amp = (L/K)⁴·(T₀/T)².
Eigen::Vector3d accelerometer_mps2(const SimScenario& s, const SimStep& st, const GaitPhase& g,
                                   const Eigen::Matrix3d& r_ld, std::mt19937_64& rng,
                                   std::normal_distribution<double>& unit) {
  const double amp = g.walking ? std::pow(st.length_m / s.step_k, 4.0) *
                                     std::pow(kReferenceStepPeriodS / st.period_s, 2.0)
                               : 0.0;
  const double a_vert = -0.5 * amp * std::cos(2.0 * std::numbers::pi * g.phase);
  const double a_fwd = g.walking ? 0.3 * amp * std::sin(2.0 * std::numbers::pi * g.phase) : 0.0;
  const Eigen::Vector3d f_level(0.0, a_fwd, kGravityMps2 + a_vert);
  return r_ld * f_level + s.accel_noise_mps2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
}

Eigen::Vector3d gyroscope_rps(const SimScenario& s, const Eigen::Matrix3d& r_ld, double yaw_rate_dps,
                              std::mt19937_64& rng, std::normal_distribution<double>& unit) {
  Eigen::Vector3d gyr = r_ld * Eigen::Vector3d(0.0, 0.0, -deg_to_rad(yaw_rate_dps));
  for (int a = 0; a < 3; ++a) gyr(a) += deg_to_rad(s.gyro_bias_dps[a] + s.gyro_noise_dps * unit(rng));
  return gyr;
}

// Eq. 3: the geomagnetic field in the level frame, local anomalies, soft and hard iron, tilt.
Eigen::Vector3d magnetometer_ut(const SimScenario& s, const Eigen::Matrix3d& r_ld, const IronDistortion& iron,
                                double phone_heading, double x_m, double y_m, std::mt19937_64& rng,
                                std::normal_distribution<double>& unit) {
  const double hr = deg_to_rad(phone_heading);
  Eigen::Vector3d m_h(-s.field_horizontal_ut * std::sin(hr), s.field_horizontal_ut * std::cos(hr), -s.field_down_ut);
  for (const SimAnomaly& an : s.anomalies) {
    const double d2 = (x_m - an.x_m) * (x_m - an.x_m) + (y_m - an.y_m) * (y_m - an.y_m);
    const double w = std::exp(-d2 / (2.0 * an.radius_m * an.radius_m));
    m_h += w * Eigen::Vector3d(an.field_ut[0], an.field_ut[1], an.field_ut[2]);
  }
  return r_ld * (iron.soft * m_h + iron.hard_ut) + s.mag_noise_ut * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
}

// The phone's own orientation: a tilt-compensated compass fused with the gyro (eq. 6); `fused_deg`
// carries the fusion from sample to sample.
PhoneOrientation phone_orientation(const ImuSample& imu, double& fused_deg, bool first, double dt,
                                   double fusion_weight) {
  const Eigen::Vector3d up = imu.acc_mps2.normalized();
  const Eigen::Vector3d east = imu.mag_ut.cross(up), north = up.cross(east);
  const double compass = wrap360(rad_to_deg(std::atan2(east.y(), north.y())));
  if (first) {
    fused_deg = compass;
  } else {
    const double p = fused_deg - rad_to_deg(imu.gyr_rps.dot(up)) * dt;
    fused_deg = wrap360(p + fusion_weight * angle_diff(compass, p));
  }
  PhoneOrientation o;
  o.fused_deg = fused_deg;
  o.pitch_deg = rad_to_deg(std::asin(std::clamp(up.y(), -1.0, 1.0)));
  o.roll_deg = rad_to_deg(std::atan2(-up.x(), up.z()));
  return o;
}

void append_sensor_lines(std::string& out, double t, const ImuSample& imu, const PhoneOrientation& o) {
  const double sensor_t = 1000.0 + t;
  const Eigen::Vector3d &acc = imu.acc_mps2, &gyr = imu.gyr_rps, &mag = imu.mag_ut;
  char line[200];
  std::snprintf(line, sizeof line, "ACCE;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t, sensor_t, acc.x(), acc.y(), acc.z());
  out += line;
  std::snprintf(line, sizeof line, "GYRO;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t, sensor_t, gyr.x(), gyr.y(), gyr.z());
  out += line;
  std::snprintf(line, sizeof line, "MAGN;%.4f;%.4f;%.4f;%.4f;%.4f;3\n", t, sensor_t, mag.x(), mag.y(), mag.z());
  out += line;
  // GetSensorData's YawZ is counter-clockwise: the negated azimuth, in (−180, 180].
  std::snprintf(line, sizeof line, "AHRS;%.4f;%.4f;%.3f;%.3f;%.3f;0;0;0;3\n", t, sensor_t, o.pitch_deg, o.roll_deg,
                wrap180(-o.fused_deg));
  out += line;
}

// The plan: corridors along each leg's mean position on its straight steps (the end where a leg had none).
Plan plan_along_legs(const SimScenario& s, const WalkerState& w) {
  Plan plan;
  plan.name = s.name;
  std::vector<Eigen::Vector2d> leg_mean(s.legs.size());
  for (std::size_t l = 0; l < s.legs.size(); ++l) {
    leg_mean[l] = w.leg_samples[l] > 0 ? Eigen::Vector2d(w.leg_sum_m[l] / w.leg_samples[l])
                                       : Eigen::Vector2d(w.x_m, w.y_m);
  }
  plan.corridors = corridors_along(s, leg_mean, {0.0, 0.0}, {w.x_m, w.y_m});
  return plan;
}

}  // namespace

SimResult simulate_walk(const SimScenario& s) {
  if (s.legs.empty()) throw std::invalid_argument("a scenario needs at least one leg");
  if (!(s.rate_hz >= 10.0)) throw std::invalid_argument("the sample rate must be at least 10 Hz");
  std::mt19937_64 rng(s.seed);
  const std::vector<SimStep> steps = plan_steps(s, rng);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dt = 1.0 / s.rate_hz;
  const double t_end = steps.back().t0_s + steps.back().period_s + s.stand_end_s;
  const auto n = static_cast<std::size_t>(t_end * s.rate_hz);
  const IronDistortion iron = iron_distortion(s);
  const GeographicLib::LocalCartesian enu(s.origin_lat_deg, s.origin_lon_deg, 0.0);

  SimResult r;
  r.steps = static_cast<int>(steps.size());
  r.ipin_log.reserve(n * 200);
  append_log_header(r.ipin_log, s);
  r.truth_csv = "t_s,x_m,y_m,heading_deg\n";

  WalkerState w;
  w.leg_sum_m.assign(s.legs.size(), Eigen::Vector2d::Zero());
  w.leg_samples.assign(s.legs.size(), 0.0);
  ReferenceMarks marks;
  marks.next_m = s.reference_spacing_m;
  double fused_deg = 0.0;
  double prev_phone_heading = steps.front().heading0_deg;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const GaitPhase g = walk_one_sample(w, steps, t, dt);
    if (reference_due(i, g, w, steps, s.reference_spacing_m, marks)) add_reference_point(r, enu, t, w.x_m, w.y_m);
    const double phone_heading = phone_heading_deg(s, g, w.step);
    record_truth(r, s, i, t, w, g, phone_heading);
    const double yaw_rate_dps = angle_diff(phone_heading, prev_phone_heading) / dt;  // clockwise
    prev_phone_heading = phone_heading;

    const Eigen::Matrix3d r_ld = device_rotation(s, g);
    ImuSample imu;
    imu.acc_mps2 = accelerometer_mps2(s, steps[w.step], g, r_ld, rng, unit);
    imu.gyr_rps = gyroscope_rps(s, r_ld, yaw_rate_dps, rng, unit);
    imu.mag_ut = magnetometer_ut(s, r_ld, iron, phone_heading, w.x_m, w.y_m, rng, unit);
    const PhoneOrientation o = phone_orientation(imu, fused_deg, i == 0, dt, s.fusion_weight);
    append_sensor_lines(r.ipin_log, t, imu, o);
  }
  add_reference_point(r, enu, static_cast<double>(n - 1) * dt, w.x_m, w.y_m);
  r.plan = plan_along_legs(s, w);
  return r;
}

}  // namespace headway
