// nearopt's O(C) segment costs (SegmentCosts): against the brute-force chord cost, and bit for
// bit against the closed form summed by Eigen's two-wide vectorised sum (the order the fixed,
// four-partial-sum loop must keep so that keys do not change), for every channel count that
// leaves a different tail (0 … 13 varying channels, plus constant ones that are dropped).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <Eigen/Core>

#include "keyframes/nearopt.hpp"
#include "keyframes/segment_cost.hpp"

using namespace mocapkf;
using keyframes::nearopt::SegmentCosts;

namespace {

// A random walk of `varying` channels with a constant channel before each third one.
motion::ChannelMatrix walk(int frames, int varying, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 1.5);
  const int constant = varying / 3 + 1;
  motion::ChannelMatrix m(frames, varying + constant);
  for (int c = 0, v = 0; c < m.cols(); ++c) {
    const bool fixed = c % 4 == 0 && c / 4 < constant;
    double x = fixed ? 42.0 : 10.0 * v++;
    for (int t = 0; t < frames; ++t) m(t, c) = fixed ? x : (x += step(rng));
  }
  return m;
}

// The closed form as an Eigen expression over the centred varying channels, the way the costs
// were first written: Eigen sums it two channels at a time (SSE2).
double eigen_cost(const motion::ChannelMatrix& values, int a, int b) {
  std::vector<Eigen::Index> kept;
  for (Eigen::Index c = 0; c < values.cols(); ++c)
    if (values.col(c).maxCoeff() > values.col(c).minCoeff()) kept.push_back(c);
  const auto used = static_cast<Eigen::Index>(kept.size());
  const Eigen::Index frames = values.rows();
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Rows x(frames, used), sx = Rows::Zero(frames + 1, used), stx = Rows::Zero(frames + 1, used);
  std::vector<double> sxx(static_cast<std::size_t>(frames) + 1, 0.0);
  for (Eigen::Index i = 0; i < used; ++i) {
    double mean = 0.0;
    for (Eigen::Index t = 0; t < frames; ++t) mean += values(t, kept[static_cast<std::size_t>(i)]);
    mean /= static_cast<double>(frames);
    for (Eigen::Index t = 0; t < frames; ++t) x(t, i) = values(t, kept[static_cast<std::size_t>(i)]) - mean;
  }
  for (Eigen::Index t = 0; t < frames; ++t) {
    double squares = 0.0;
    for (Eigen::Index i = 0; i < used; ++i) {
      sx(t + 1, i) = sx(t, i) + x(t, i);
      stx(t + 1, i) = stx(t, i) + static_cast<double>(t) * x(t, i);
      squares += x(t, i) * x(t, i);
    }
    sxx[static_cast<std::size_t>(t) + 1] = sxx[static_cast<std::size_t>(t)] + squares;
  }
  const double n = b - a - 1;
  if (n <= 0) return 0.0;
  const double tau1 = n * (n + 1.0) / 2.0;
  const double tau2 = n * (n + 1.0) * (2.0 * n + 1.0) / 6.0;
  using Row = Eigen::Map<const Eigen::ArrayXd>;
  const Row xa(x.row(a).data(), used), xb(x.row(b).data(), used);
  const auto s0 = Row(sx.row(b).data(), used) - Row(sx.row(a + 1).data(), used);
  const auto s1 = (Row(stx.row(b).data(), used) - Row(stx.row(a + 1).data(), used)) - static_cast<double>(a) * s0;
  const auto beta = (xb - xa) * (1.0 / (b - a));
  const double cross = (xa * (n * xa - 2.0 * s0 + (2.0 * tau1) * beta) + beta * (tau2 * beta - 2.0 * s1)).sum();
  return std::max(0.0, sxx[static_cast<std::size_t>(b)] - sxx[static_cast<std::size_t>(a) + 1] + cross);
}

}  // namespace

TEST(NearoptCosts, EveryChannelCountGivesTheBruteForceCostAndTheEigenSumsBits) {
  const int frames = 90;
  for (int varying = 0; varying <= 13; ++varying) {
    const motion::ChannelMatrix values = walk(frames, varying, 17u + static_cast<unsigned>(varying));
    const SegmentCosts cost(values, {});
    const keyframes::Trajectory u = values;
    int compared = 0;
    for (int a = 0; a < frames; a += 7)
      for (int b = a + 1; b < frames; b += 5) {
        const double fast = cost(a, b);
        EXPECT_EQ(fast, eigen_cost(values, a, b)) << varying << " channels, [" << a << ", " << b << "]";
        const double brute = keyframes::segment_cost(u, a, b);
        EXPECT_NEAR(fast, brute, 1e-9 * std::max(1.0, brute)) << varying << " channels, [" << a << ", " << b << "]";
        compared += b - a >= 2 && brute > 0.0;
      }
    EXPECT_EQ(compared > 0, varying > 0) << varying;
  }
}
