// The cubic segment costs behind 'optimal' and 'nearopt' under --interp cubic: the closed form
// against a brute-force least-squares fit, the one-pass and prefix-sum forms against it, and the
// prefix sums' precision far into a long clip.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "keyframes/hermite_cost.hpp"

using namespace mocapkf::keyframes;

namespace {

// Brute force: per column the least-squares tangents of the Hermite basis over the inner frames
// (Eigen's QR on the basis matrix built from the Hermite definition), then the squared errors.
double brute_force(const Trajectory& u, int a, int b) {
  if (b - a < 3) return 0.0;
  double cost = 0;
  const int n = b - a - 1;
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    Eigen::MatrixXd basis(n, 2);
    Eigen::VectorXd rhs(n);
    for (int t = a + 1; t < b; ++t) {
      const double s = static_cast<double>(t - a) / (b - a);
      basis(t - a - 1, 0) = s * s * s - 2 * s * s + s;
      basis(t - a - 1, 1) = s * s * s - s * s;
      rhs(t - a - 1) = u(t, c) - (2 * s * s * s - 3 * s * s + 1) * u(a, c) - (-2 * s * s * s + 3 * s * s) * u(b, c);
    }
    const Eigen::Vector2d m = basis.colPivHouseholderQr().solve(rhs);
    cost += (rhs - basis * m).squaredNorm();
  }
  return cost;
}

Trajectory random_walk(int frames, int columns, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 1.0);
  Trajectory u(frames, columns);
  for (int c = 0; c < columns; ++c) {
    double v = 1e4 + 50.0 * c, slope = 0;  // far from 0, as a root that walks away
    for (int t = 0; t < frames; ++t) {
      slope = 0.9 * slope + step(rng);
      v += slope;
      u(t, c) = v;
    }
  }
  return u;
}

}  // namespace

TEST(HermiteCost, ClosedFormEqualsBruteForce) {
  const Trajectory u = random_walk(300, 5, 11);
  std::vector<double> out, moments;
  const HermiteSegmentCosts fast(u, {});
  for (int a : {0, 1, 17, 63, 64, 100, 200}) {
    hermite_costs_from(u, a, std::min(90, 299 - a), out, moments);
    for (int len = 1; len <= std::min(90, 299 - a); ++len) {
      const double want = brute_force(u, a, a + len);
      const double tolerance = 1e-9 * (1.0 + want);
      EXPECT_NEAR(hermite_segment_cost(u, a, a + len), want, tolerance) << a << "+" << len;
      EXPECT_NEAR(out[static_cast<std::size_t>(len)], want, tolerance) << a << "+" << len;
      EXPECT_NEAR(fast(a, a + len), want, 1e-7 * (1.0 + want)) << a << "+" << len;
    }
  }
}

TEST(HermiteCost, CubicDataCostsNothingAndShortSegmentsAreFree) {
  Trajectory u(40, 2);
  for (int t = 0; t < 40; ++t) {
    const double x = t;
    u(t, 0) = 0.02 * x * x * x - x * x + 3 * x + 7;
    u(t, 1) = -4 * x + 1;
  }
  std::vector<double> out, moments;
  hermite_costs_from(u, 0, 39, out, moments);
  const HermiteSegmentCosts fast(u, {});
  for (int len = 1; len <= 39; ++len) {
    EXPECT_NEAR(out[static_cast<std::size_t>(len)], 0.0, 1e-12 * 1e4) << len;
    EXPECT_NEAR(fast(0, len), 0.0, 1e-6) << len;
  }
  // A kink is not cubic: it costs, and a segment with one or no inner frame never does.
  Trajectory kink(9, 1);
  for (int t = 0; t < 9; ++t) kink(t, 0) = std::abs(t - 4.0);
  EXPECT_GT(hermite_segment_cost(kink, 0, 8), 0.1);
  EXPECT_EQ(hermite_segment_cost(kink, 3, 5), 0.0);
  EXPECT_EQ(HermiteSegmentCosts(kink, {})(3, 5), 0.0);
  EXPECT_EQ(HermiteSegmentCosts(kink, {})(3, 4), 0.0);
}

TEST(HermiteCost, WeightsScaleColumnsAndStillColumnsCostNothing) {
  Trajectory u = random_walk(120, 3, 5);
  u.col(1).setConstant(4.0);
  const HermiteSegmentCosts plain(u, {});
  const HermiteSegmentCosts weighted(u, {2.0, 7.0, 0.5});
  Trajectory c0 = u.col(0), c2 = u.col(2);
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{0, 119}, {10, 30}, {60, 70}}) {
    const double want = 2.0 * hermite_segment_cost(c0, a, b) + 0.5 * hermite_segment_cost(c2, a, b);
    EXPECT_NEAR(weighted(a, b), want, 1e-7 * (1 + want));
    EXPECT_NEAR(plain(a, b), hermite_segment_cost(u, a, b), 1e-7 * (1 + want));
  }
}

TEST(HermiteCost, PrefixSumsKeepTheirDigitsFarIntoALongClip) {
  // 200,000 frames: t³ reaches 8e15, where one prefix sum over the clip would leave no digit of a
  // 5-frame segment's cost. Block sums keep it within 1e-6 of the direct fit.
  const int frames = 200000;
  const Trajectory u = random_walk(frames, 2, 3);
  const HermiteSegmentCosts fast(u, {});
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{
           {frames - 6, frames - 1}, {150000, 150004}, {199000, 199300}, {100000, 101000}, {0, 5}}) {
    const double want = hermite_segment_cost(u, a, b);
    EXPECT_NEAR(fast(a, b), want, 1e-6 * want + 1e-9) << a << "-" << b;
  }
}
