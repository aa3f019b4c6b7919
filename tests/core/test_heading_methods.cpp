// SPDX-License-Identifier: GPL-3.0-or-later
// The heading methods against the specification (README, "Departures from the paper") on hand-made and synthetic cases.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <random>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_kalman.hpp"
#include "headway/heading/heading_methods.hpp"

using namespace headway;

namespace {
HeadingErrorCoefficients known_coefficients() {
  HeadingErrorCoefficients c;
  c.x << 3.0, -2.0, 1.5, 0.8, -0.6;
  return c;
}

// Raw headings spread over several directions, and their exact model errors.
void spread_headings(std::vector<double>& xi, std::vector<double>& z, const HeadingErrorCoefficients& c) {
  for (double base : {5.0, 95.0, 185.0, 275.0, 140.0, 320.0}) {
    for (int k = 0; k < 4; ++k) {
      xi.push_back(wrap360(base + 7.0 * k));
      z.push_back(heading_correction_deg(c, xi.back()));
    }
  }
}

// An independent, loop-based KHD update (no Eigen), written from the specification.
struct ReferenceKalman {
  std::array<double, 5> x{};
  std::array<std::array<double, 5>, 5> p{};
  double q, r;
  ReferenceKalman(double p0, double q_, double r_) : q(q_), r(r_) {
    for (int i = 0; i < 5; ++i) p[i][i] = p0;
  }
  void update(double xi_deg, double z) {
    const double t = xi_deg * std::acos(-1.0) / 180.0;
    const std::array<double, 5> h{1.0, std::sin(t), std::cos(t), std::sin(2 * t), std::cos(2 * t)};
    for (int i = 0; i < 5; ++i) p[i][i] += q;
    std::array<double, 5> ph{};
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) ph[i] += p[i][j] * h[j];
    double s = r;
    for (int i = 0; i < 5; ++i) s += h[i] * ph[i];
    std::array<double, 5> k{};
    for (int i = 0; i < 5; ++i) k[i] = ph[i] / s;
    double hx = 0;
    for (int i = 0; i < 5; ++i) hx += h[i] * x[i];
    for (int i = 0; i < 5; ++i) x[i] += k[i] * (z - hx);
    std::array<std::array<double, 5>, 5> a{}, ap{}, np{};
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) a[i][j] = (i == j ? 1.0 : 0.0) - k[i] * h[j];
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        for (int m = 0; m < 5; ++m) ap[i][j] += a[i][m] * p[m][j];
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        for (int m = 0; m < 5; ++m) np[i][j] += ap[i][m] * a[j][m];
        np[i][j] += r * k[i] * k[j];
      }
    p = np;
  }
};
}  // namespace

TEST(HeadingModel, RowAndCorrectionUseRadians) {
  const ModelRow h = heading_model_row(90.0);
  EXPECT_NEAR(h(1), 1.0, 1e-15);
  EXPECT_NEAR(h(2), 0.0, 1e-15);
  EXPECT_NEAR(h(3), 0.0, 1e-15);
  EXPECT_NEAR(h(4), -1.0, 1e-15);  // cos 180°: the paper's Appendix A forgot this conversion
  EXPECT_NEAR(heading_correction_deg(known_coefficients(), 90.0), 3.0 - 2.0 + 0.6, 1e-12);
}

TEST(LeastSquares, RecoversKnownCoefficientsExactly) {
  std::vector<double> xi, z;
  const auto truth = known_coefficients();
  spread_headings(xi, z, truth);
  const auto fit = fit_least_squares(xi, z);
  EXPECT_LT((fit.x - truth.x).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(LeastSquares, MinimumNormWhenRankDeficient) {
  // All headings equal: only A + B sin ξ + ... at that ξ is determined; the minimum-norm
  // solution is x = h(ξ)ᵀ z / |h|².
  const std::vector<double> xi(10, 30.0), z(10, 4.0);
  const auto fit = fit_least_squares(xi, z);
  const ModelRow h = heading_model_row(30.0);
  const Eigen::Matrix<double, 5, 1> expected = h.transpose() * (4.0 / h.squaredNorm());
  EXPECT_LT((fit.x - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(heading_correction_deg(fit, 30.0), 4.0, 1e-9);
}

TEST(Kalman, RecoversKnownCoefficients) {
  std::vector<double> xi, z;
  const auto truth = known_coefficients();
  spread_headings(xi, z, truth);
  HeadingKalman kf(1000.0, 0.0, 1e-4);
  for (std::size_t k = 0; k < xi.size(); ++k) kf.update(xi[k], z[k]);
  EXPECT_LT((kf.coefficients().x - truth.x).cwiseAbs().maxCoeff(), 1e-6);
  // and with the paper's process noise too
  HeadingKalman kfq(1000.0, 1e-4, 1e-4);
  for (int pass = 0; pass < 3; ++pass)
    for (std::size_t k = 0; k < xi.size(); ++k) kfq.update(xi[k], z[k]);
  EXPECT_LT((kfq.coefficients().x - truth.x).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Kalman, MatchesAnIndependentImplementation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> heading(0.0, 360.0), err(-10.0, 10.0);
  HeadingKalman kf(1000.0, 1e-4, 1e-4);
  ReferenceKalman ref(1000.0, 1e-4, 1e-4);
  for (int k = 0; k < 10; ++k) {
    const double xi = heading(rng), z = err(rng);
    kf.update(xi, z);
    ref.update(xi, z);
    for (int i = 0; i < 5; ++i) {
      EXPECT_NEAR(kf.coefficients().x(i), ref.x[static_cast<std::size_t>(i)], 1e-6 * (1 + std::abs(ref.x[static_cast<std::size_t>(i)])));
      EXPECT_NEAR(kf.covariance()(i, i), ref.p[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)],
                  1e-6 * ref.p[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] + 1e-9);
    }
  }
}

TEST(Kalman, CovarianceStaysSymmetricPositiveDefinite) {
  // Nearly collinear headings (one corridor), the paper's p0 = 1000 and r = 1e-4: the hard case.
  std::mt19937 rng(11);
  std::normal_distribution<double> jitter(0.0, 1.5);
  HeadingKalman kf(1000.0, 1e-4, 1e-4);
  for (int k = 0; k < 200; ++k) {
    const double base = (k / 10) % 2 == 0 ? 90.0 : 0.0;
    kf.update(wrap360(base + jitter(rng)), jitter(rng));
    const auto& p = kf.covariance();
    EXPECT_EQ((p - p.transpose()).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> eig(p);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "update " << k;
  }
}

TEST(TurningSteps, Eq7) {
  const std::vector<double> s{15, 12, -20, -25, 5, 11, 9};
  const auto t = turning_steps(s, 10.0);
  const std::vector<bool> expected{true, true, false, true, false, true, false};  // 11·5 > 0 and |11| > 10
  EXPECT_EQ(t, expected);
}

TEST(NearestDirection, WrapsAcrossNorthAndPrefersFirstOfEquals) {
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  EXPECT_DOUBLE_EQ(nearest_direction_deg(d, 355.0), 0.0);
  EXPECT_DOUBLE_EQ(nearest_direction_deg(d, 44.0), 0.0);
  EXPECT_DOUBLE_EQ(nearest_direction_deg(d, 45.0), 0.0);
  EXPECT_DOUBLE_EQ(nearest_direction_deg(d, 46.0), 90.0);
}

TEST(HeadingMethods, CorridorAtNorthWithHeadingsOnBothSides) {
  // 12 straight steps alternating either side of north; N = 10.
  std::vector<double> xi, s;
  for (int k = 0; k < 12; ++k) {
    xi.push_back(k % 2 == 0 ? 358.0 : 3.0);
    s.push_back(k % 2 == 0 ? 1.0 : -1.0);
  }
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  const auto r = run_heading_methods(xi, s, d);
  ASSERT_EQ(r.segments.size(), 1u);
  const auto& seg = r.segments[0];
  ASSERT_TRUE(seg.mean_heading_deg.has_value());
  EXPECT_NEAR(wrap180(*seg.mean_heading_deg), 0.5, 1e-9);  // circular, not (358+3)/2 = 180.5
  EXPECT_DOUBLE_EQ(*seg.direction_deg, 0.0);
  EXPECT_TRUE(seg.fitted);
  // Targets z = wrap(0 − ξ) = +2 and −3: the fit pulls both groups onto 0°.
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_FALSE(r.khd_delta_deg[i].has_value()) << i;
    EXPECT_DOUBLE_EQ(r.khd_deg[i], xi[i]);
  }
  for (std::size_t i = 9; i < 12; ++i) {
    ASSERT_TRUE(r.khd_delta_deg[i].has_value()) << i;
    ASSERT_TRUE(r.lhd_delta_deg[i].has_value()) << i;
    EXPECT_NEAR(*r.lhd_delta_deg[i], xi[i] > 180 ? 2.0 : -3.0, 1e-6);
    EXPECT_NEAR(*r.khd_delta_deg[i], xi[i] > 180 ? 2.0 : -3.0, 1e-3);
    EXPECT_NEAR(wrap180(r.lhd_deg[i]), 0.0, 1e-6);
    EXPECT_GE(r.khd_deg[i], 0.0);
    EXPECT_LT(r.khd_deg[i], 360.0);
  }
  for (std::size_t i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(r.ghd_deg[i], 0.0);
  EXPECT_EQ(r.kf_trace.size(), 10u);
  EXPECT_EQ(r.kf_trace.front().update, 1u);
  // P's diagonal shrinks from p0 (Figure 6)
  EXPECT_LT(r.kf_trace.back().p_diagonal(0), r.kf_trace.front().p_diagonal(0));
}

TEST(HeadingMethods, TurnsStartNewSegmentsAndTheGateRejects) {
  std::vector<double> xi, s;
  auto add = [&](int n, double heading, double gyro) {
    for (int k = 0; k < n; ++k) {
      xi.push_back(heading + (k % 2 ? 1.0 : -1.0));
      s.push_back(gyro);
    }
  };
  add(12, 92.0, 1.0);    // segment 0: near 90°, fitted
  add(2, 140.0, 30.0);   // turning
  add(12, 205.0, -1.0);  // segment 1: 25° from 180°: beyond the 15° gate, no fit
  add(1, 230.0, 40.0);   // |s| > T but s · s_prev < 0: not a turn (eq. 7), stays in segment 1
  add(1, 250.0, 40.0);   // turning
  add(5, 270.0, 2.0);    // segment 3: too short for N = 10
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  const auto r = run_heading_methods(xi, s, d);
  ASSERT_TRUE(r.turning[12] && r.turning[13]);
  EXPECT_FALSE(r.turning[26]);
  EXPECT_TRUE(r.turning[27]);
  ASSERT_EQ(r.segments.size(), 3u);
  EXPECT_EQ(r.segments[1].last_step, 26u);
  EXPECT_TRUE(r.segments[0].fitted);
  EXPECT_EQ(r.segments[1].first_step, 14u);
  EXPECT_FALSE(r.segments[1].fitted);
  EXPECT_DOUBLE_EQ(*r.segments[1].direction_deg, 180.0);
  for (std::size_t i = 14; i < 26; ++i) {
    EXPECT_FALSE(r.khd_delta_deg[i].has_value());
    EXPECT_DOUBLE_EQ(r.khd_deg[i], xi[i]);
    EXPECT_DOUBLE_EQ(r.ghd_deg[i], 180.0);  // GHD snaps regardless of the gate
  }
  for (std::size_t i : {12u, 13u}) {
    EXPECT_DOUBLE_EQ(r.ghd_deg[i], xi[i]);  // turning steps keep the raw heading
    EXPECT_FALSE(r.lhd_delta_deg[i].has_value());
  }
  const auto& last = r.segments.back();
  EXPECT_LT(last.training_steps.size(), 10u);
  EXPECT_FALSE(last.mean_heading_deg.has_value());
}

TEST(HeadingMethods, OutputsStayInRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 360.0), g(-30.0, 30.0);
  std::vector<double> xi(500), s(500);
  for (std::size_t i = 0; i < 500; ++i) {
    xi[i] = (i / 20) % 2 ? wrap360(359.0 + g(rng) / 10) : u(rng);
    s[i] = g(rng) / 4;
  }
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  const auto r = run_heading_methods(xi, s, d);
  for (const auto* v : {&r.ohd_deg, &r.ghd_deg, &r.lhd_deg, &r.khd_deg}) {
    for (double h : *v) {
      EXPECT_GE(h, 0.0);
      EXPECT_LT(h, 360.0);
    }
  }
}

TEST(HeadingMethods, RejectsBadInput) {
  const std::vector<double> xi{1.0}, s{0.0};
  EXPECT_THROW(run_heading_methods(xi, s, std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(run_heading_methods(xi, s, std::vector<double>{360.0}), std::invalid_argument);
  EXPECT_THROW(run_heading_methods(xi, s, std::vector<double>{-1.0}), std::invalid_argument);
  EXPECT_THROW(run_heading_methods(std::vector<double>{NAN}, s, std::vector<double>{0.0}), std::invalid_argument);
  HeadingMethodOptions o;
  o.train_steps = 0;
  EXPECT_THROW(run_heading_methods(xi, s, std::vector<double>{0.0}, o), std::invalid_argument);
}
