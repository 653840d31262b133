// The per-channel simplifier baseline (eval/channel_decimate): its Hermite fit against a
// brute-force least-squares fit, and the greedy reduction on hand-made channels and a clip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "eval/angles.hpp"
#include "eval/channel_decimate.hpp"
#include "support/eval_clips.hpp"

using namespace mocapkf;
namespace cd = mocapkf::eval::channel_decimate;

namespace {

// Σ of squared errors of the segment's inner frames.
double squared_error(const std::vector<double>& x, const cd::Segment& s) {
  double sum = 0;
  for (int t = s.a + 1; t < s.b; ++t)
    sum += (x[static_cast<std::size_t>(t)] - s.at(t)) * (x[static_cast<std::size_t>(t)] - s.at(t));
  return sum;
}

}  // namespace

TEST(ChannelDecimate, HermiteThroughHandComputedValues) {
  // p0 = 1, p1 = 3, tangents 4 and −2 per segment, segment of 4 frames: at s = 1/2,
  // h00 = h01 = 1/2, h10 = 1/8, h11 = −1/8: 1/2 + 3/2 + 4/8 + 2/8 = 2.75.
  const cd::Segment s{10, 14, 1.0, 3.0, 4.0, -2.0};
  EXPECT_DOUBLE_EQ(s.at(10), 1.0);
  EXPECT_DOUBLE_EQ(s.at(14), 3.0);
  EXPECT_DOUBLE_EQ(s.at(12), 2.75);
  // s = 1/4: h00 = 27/32, h01 = 5/32, h10 = 9/64, h11 = −3/64 → 27/32 + 15/32 + 36/64 + 6/64.
  EXPECT_DOUBLE_EQ(s.at(11), 27.0 / 32 + 15.0 / 32 + 36.0 / 64 + 6.0 / 64);
}

TEST(ChannelDecimate, FitEqualsBruteForceLeastSquares) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(40);
  for (std::size_t t = 0; t < x.size(); ++t) x[t] = std::sin(0.3 * static_cast<double>(t)) * 10 + noise(rng);
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{0, 39}, {3, 9}, {5, 8}, {20, 31}}) {
    const cd::Segment fit = cd::fit(x.data(), 1, a, b);
    // Brute force: least squares over (m0, m1) with the basis columns built from the definition.
    Eigen::MatrixXd basis(b - a - 1, 2);
    Eigen::VectorXd rhs(b - a - 1);
    for (int t = a + 1; t < b; ++t) {
      const double s = static_cast<double>(t - a) / (b - a);
      basis(t - a - 1, 0) = s * s * s - 2 * s * s + s;
      basis(t - a - 1, 1) = s * s * s - s * s;
      rhs(t - a - 1) = x[static_cast<std::size_t>(t)] -
                       (2 * s * s * s - 3 * s * s + 1) * x[static_cast<std::size_t>(a)] -
                       (-2 * s * s * s + 3 * s * s) * x[static_cast<std::size_t>(b)];
    }
    const Eigen::Vector2d m = basis.colPivHouseholderQr().solve(rhs);
    EXPECT_NEAR(fit.m0, m[0], 1e-9 * (1 + std::abs(m[0]))) << a << "-" << b;
    EXPECT_NEAR(fit.m1, m[1], 1e-9 * (1 + std::abs(m[1]))) << a << "-" << b;
    // And no nearby tangents do better.
    const double best = squared_error(x, fit);
    for (double e0 : {-1e-3, 1e-3})
      for (double e1 : {-1e-3, 1e-3}) {
        cd::Segment moved = fit;
        moved.m0 += e0;
        moved.m1 += e1;
        EXPECT_GT(squared_error(x, moved), best);
      }
  }
}

TEST(ChannelDecimate, CubicDataFitsExactlyAndShortSegmentsMeetTheirFrame) {
  std::vector<double> x(30);
  for (std::size_t t = 0; t < x.size(); ++t) {
    const double u = static_cast<double>(t);
    x[t] = 0.01 * u * u * u - 0.4 * u * u + 2 * u - 5;
  }
  EXPECT_LT(squared_error(x, cd::fit(x.data(), 1, 0, 29)), 1e-18);
  // One inner frame: met exactly, with the least change from the chord.
  std::vector<double> y{0.0, 5.0, 2.0};
  const cd::Segment one = cd::fit(y.data(), 1, 0, 2);
  EXPECT_NEAR(one.at(1), 5.0, 1e-12);
  EXPECT_NEAR(one.m0 - 2.0, -(one.m1 - 2.0), 1e-12);  // δ0 = −δ1 (h10 = −h11 at s = 1/2)
  // No inner frame: the chord.
  const cd::Segment none = cd::fit(y.data(), 1, 1, 2);
  EXPECT_DOUBLE_EQ(none.m0, -3.0);
  EXPECT_DOUBLE_EQ(none.m1, -3.0);
}

TEST(ChannelDecimate, KeepsOnlyTheCornersOfPiecewiseCubicCurves) {
  // Three cubic pieces joined with a kink at frames 20 and 45. Within 1e-9 every key away from a
  // corner goes; a segment with at most two inner frames always fits exactly, so greedy removal
  // may trade a corner for its two neighbours (as Blender's does), never more.
  std::vector<double> x(70);
  for (int t = 0; t < 70; ++t) {
    const double u = t;
    x[static_cast<std::size_t>(t)] = t <= 20   ? 0.002 * u * u * u
                                     : t <= 45 ? 16.0 - 0.5 * (u - 20) + 0.03 * (u - 20) * (u - 20)
                                               : x[45] + 2.0 * (u - 45) - 0.001 * (u - 45) * (u - 45) * (u - 45);
  }
  const cd::Reduction r = cd::reduce(x.data(), 70, 1);
  EXPECT_EQ(r.removed.size(), 68u);  // run to the end: every inner frame removed once
  const std::vector<int> exact = cd::keys(r, 1e-9);
  EXPECT_GE(exact.size(), 4u);
  EXPECT_LE(exact.size(), 6u);
  for (const int k : exact) EXPECT_TRUE(k == 0 || k == 69 || std::abs(k - 20) <= 2 || std::abs(k - 45) <= 2) << k;
  // A larger tolerance keeps no more keys, and the rebuild keeps every frame within it.
  std::size_t previous = 70;
  for (double tolerance : {1e-9, 0.05, 0.5, 2.0, 1e9}) {
    const std::vector<int> k = cd::keys(r, tolerance);
    EXPECT_LE(k.size(), previous);
    previous = k.size();
    std::vector<double> out(70);
    cd::rebuild(x.data(), 70, 1, k, out.data());
    double worst = 0;
    for (int t = 0; t < 70; ++t)
      worst = std::max(worst, std::abs(out[static_cast<std::size_t>(t)] - x[static_cast<std::size_t>(t)]));
    EXPECT_LE(worst, tolerance) << tolerance;
  }
  EXPECT_EQ(cd::keys(r, 1e9), (std::vector<int>{0, 69}));
}

TEST(ChannelDecimate, HandMadeClipEachChannelWithinItsTolerance) {
  // A 2-joint clip of 200 frames: root translation and two rotation channels moving at different
  // rates, one channel still. Each channel keeps its own keys; the still one keeps only its ends.
  using CK = motion::ChannelKind;
  std::vector<motion::Joint> joints{
      mocapkf::testing::joint("root", -1, {0, 0, 0},
                              {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation}),
      mocapkf::testing::joint("arm", 0, {0, 10, 0}, {CK::Zrotation}), mocapkf::testing::joint("end", 1, {5, 0, 0}, {})};
  motion::ChannelMatrix v(200, 6);
  for (int t = 0; t < 200; ++t) {
    const double u = t / 120.0;
    v.row(t) << 3 * std::sin(u), 0.0, 10 * u, 40 * std::sin(3 * u), 0.0, 80 * std::sin(9 * u) + 5 * std::sin(40 * u);
  }
  const motion::Clip clip = mocapkf::testing::clip(joints, v);
  const motion::ChannelMatrix u = eval::unwrap_rotation_channels(clip);
  std::vector<std::size_t> counts;
  for (int c = 0; c < 6; ++c) {
    const cd::Reduction r = cd::reduce(u.data() + c, 200, 6);
    const std::vector<int> k = cd::keys(r, 0.01);
    counts.push_back(k.size());
    motion::ChannelMatrix out = motion::ChannelMatrix::Zero(200, 6);  // the same layout as the values
    cd::rebuild(u.data() + c, 200, 6, k, out.data() + c);
    for (int t = 0; t < 200; ++t) EXPECT_LE(std::abs(out(t, c) - u(t, c)), 0.01) << c << " " << t;
  }
  EXPECT_EQ(counts[1], 2u);  // still
  EXPECT_EQ(counts[4], 2u);
  EXPECT_EQ(counts[2], 2u);         // a straight line
  EXPECT_GT(counts[5], counts[3]);  // the fast channel needs more keys than the slow one
  EXPECT_GT(counts[3], counts[0]);
}
