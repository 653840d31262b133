// --interp cubic: the Hermite basis and the least-squares tangents against hand-computed values
// and a general least-squares solve, exact rebuilds of cubic motion, the sign chain of the
// exported curves, and the curves reproducing what the interpolator rebuilds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "eval/cubic_fit.hpp"
#include "eval/hermite.hpp"
#include "eval/interpolator.hpp"
#include "eval/metrics.hpp"
#include "eval/reconstruct.hpp"
#include "eval/rotation_tracks.hpp"
#include "motion/fk.hpp"
#include "motion/rotation.hpp"
#include "support/eval_clips.hpp"

using namespace mocapkf;
using eval::Interpolation;
using mocapkf::testing::clip;
using mocapkf::testing::cmu_like_clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

// The fitted tangents of one component through the TangentWeights' weighted sums.
std::pair<double, double> fitted(int n, double p0, double p1, const std::vector<double>& interior) {
  eval::TangentWeights w;
  w.set_length(n);
  double y0 = 0.0, y1 = 0.0;
  for (int i = 1; i < n; ++i) {
    y0 += w.w0()[i - 1] * interior[static_cast<std::size_t>(i - 1)];
    y1 += w.w1()[i - 1] * interior[static_cast<std::size_t>(i - 1)];
  }
  double m0 = 0.0, m1 = 0.0;
  w.tangents(p0, p1, y0, y1, m0, m1);
  return {m0, m1};
}

double squared_error(int n, double p0, double p1, double m0, double m1, const std::vector<double>& interior) {
  double sum = 0.0;
  for (int i = 1; i < n; ++i) {
    const double d = eval::hermite(eval::hermite_basis(static_cast<double>(i) / n), p0, m0, p1, m1) -
                     interior[static_cast<std::size_t>(i - 1)];
    sum += d * d;
  }
  return sum;
}

Eigen::Quaterniond joint_rotation(const motion::Joint& j, const double* row) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::uint8_t index : j.rotation_order)
    q = q *
        motion::axis_quaternion(motion::axis_of(j.channels[index]), motion::deg_to_rad(row[j.first_channel + index]));
  return q;
}

}  // namespace

TEST(Hermite, BasisAndValueByHand) {
  const eval::HermiteBasis h = eval::hermite_basis(0.25);
  EXPECT_DOUBLE_EQ(h.h00, 0.84375);    // 2/64 − 3/16 + 1
  EXPECT_DOUBLE_EQ(h.h10, 0.140625);   // 1/64 − 2/16 + 1/4
  EXPECT_DOUBLE_EQ(h.h01, 0.15625);    // −2/64 + 3/16
  EXPECT_DOUBLE_EQ(h.h11, -0.046875);  // 1/64 − 1/16
  // p0 = 1, m0 = 2, p1 = 3, m1 = −4: 0.84375 + 0.28125 + 0.46875 + 0.1875.
  EXPECT_DOUBLE_EQ(eval::hermite(h, 1.0, 2.0, 3.0, -4.0), 1.78125);
  const eval::HermiteBasis mid = eval::hermite_basis(0.5);
  EXPECT_DOUBLE_EQ(mid.h00, 0.5);
  EXPECT_DOUBLE_EQ(mid.h10, 0.125);
  EXPECT_DOUBLE_EQ(mid.h11, -0.125);
  const eval::HermiteBasis end = eval::hermite_basis(1.0);
  EXPECT_EQ(end.h01, 1.0);
  EXPECT_EQ(end.h00, 0.0);
}

TEST(Hermite, LeastSquaresTangentsEqualAGeneralSolveAndBeatEveryNeighbour) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int n : {3, 4, 7, 20, 151}) {
    const double p0 = u(rng), p1 = u(rng);
    std::vector<double> y(static_cast<std::size_t>(n - 1));
    for (double& v : y) v = u(rng);
    const auto [m0, m1] = fitted(n, p0, p1, y);
    // The design matrix [h10 h11] against y − h00·p0 − h01·p1, solved by Householder QR.
    Eigen::MatrixXd design(n - 1, 2);
    Eigen::VectorXd rhs(n - 1);
    for (int i = 1; i < n; ++i) {
      const eval::HermiteBasis h = eval::hermite_basis(static_cast<double>(i) / n);
      design(i - 1, 0) = h.h10;
      design(i - 1, 1) = h.h11;
      rhs(i - 1) = y[static_cast<std::size_t>(i - 1)] - h.h00 * p0 - h.h01 * p1;
    }
    const Eigen::Vector2d best = design.colPivHouseholderQr().solve(rhs);
    EXPECT_NEAR(m0, best[0], 1e-8 * (1.0 + std::abs(best[0]))) << n;
    EXPECT_NEAR(m1, best[1], 1e-8 * (1.0 + std::abs(best[1]))) << n;
    // Brute force: no tangent pair on a grid around the fit does better.
    const double e = squared_error(n, p0, p1, m0, m1, y);
    for (double d0 : {-0.01, 0.0, 0.01})
      for (double d1 : {-0.01, 0.0, 0.01}) EXPECT_GE(squared_error(n, p0, p1, m0 + d0, m1 + d1, y), e - 1e-12) << n;
  }
}

TEST(Hermite, DegenerateSegmentsAreTheChordOrTheNearestExactFit) {
  // No interior frame: both tangents are the chord, so the segment is the straight line.
  auto [c0, c1] = fitted(1, 2.0, 5.0, {});
  EXPECT_DOUBLE_EQ(c0, 3.0);
  EXPECT_DOUBLE_EQ(c1, 3.0);
  // One interior frame (s = 1/2, h10 = 1/8, h11 = −1/8): the line gives 3.5, the frame is 4.5,
  // so d = (1, −1)·1 / (2/64) · 1/8 = (4, −4): tangents 3 ± 4, through the frame exactly.
  auto [m0, m1] = fitted(2, 2.0, 5.0, {4.5});
  EXPECT_DOUBLE_EQ(m0, 7.0);
  EXPECT_DOUBLE_EQ(m1, -1.0);
  EXPECT_DOUBLE_EQ(eval::hermite(eval::hermite_basis(0.5), 2.0, m0, 5.0, m1), 4.5);
  // Straight data keeps the chord at every length.
  for (int n : {2, 3, 9}) {
    std::vector<double> line;
    for (int i = 1; i < n; ++i) line.push_back(2.0 + 3.0 * i / n);
    auto [l0, l1] = fitted(n, 2.0, 5.0, line);
    EXPECT_NEAR(l0, 3.0, 1e-12) << n;
    EXPECT_NEAR(l1, 3.0, 1e-12) << n;
  }
}

TEST(CubicRebuild, CubicMotionIsRebuiltExactlyFromItsEnds) {
  // Root positions cubic in t, and a constant rotation: one segment of 12 frames rebuilds all.
  const int frames = 13;
  motion::ChannelMatrix v(frames, 6);
  for (int t = 0; t < frames; ++t) {
    const double x = t;
    v.row(t) << 0.02 * x * x * x - 0.3 * x * x + x, 5.0 - 0.01 * x * x * x, 2.0 * x, 30.0, -20.0, 10.0;
  }
  const motion::Clip c =
      clip({joint("root", -1, {0, 0, 0},
                  {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation}),
            joint("tip", 0, {0, 10, 0}, {})},
           v, 1.0);
  const motion::ChannelMatrix r = eval::reconstruct(c, {0, frames - 1}, Interpolation::Cubic);
  EXPECT_LT((r - v).cwiseAbs().maxCoeff(), 1e-9);
  const eval::Metrics m = eval::measure(c, motion::forward_kinematics(c), {0, frames - 1}, Interpolation::Cubic, 10.0);
  EXPECT_LT(m.pos_max_cm, 1e-9);
  // Linear misses the curve by a visible amount (the check can fail).
  const eval::Metrics linear =
      eval::measure(c, motion::forward_kinematics(c), {0, frames - 1}, Interpolation::Linear, 10.0);
  EXPECT_GT(linear.pos_max_cm, 0.5);
}

TEST(CubicRebuild, RotationsAreTheNormalisedHermiteOfTheQuaternions) {
  // A 3-channel joint and a one-channel one (ASF-like elbow) with smooth motion.
  const int frames = 21;
  motion::ChannelMatrix v(frames, 4);
  for (int t = 0; t < frames; ++t)
    v.row(t) << 60.0 * std::sin(0.15 * t), 25.0 * t / frames, -40.0 * std::cos(0.1 * t), 100.0 * std::sin(0.2 * t);
  const motion::Clip c = clip({joint("root", -1, {0, 0, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}),
                               joint("elbow", 0, {0, 10, 0}, {CK::Xrotation}), joint("tip", 1, {0, 8, 0}, {})},
                              v, 1.0);
  const std::vector<int> keys{0, 7, 20};
  const motion::ChannelMatrix r = eval::reconstruct(c, keys, Interpolation::Cubic);
  const eval::CubicCurves curves = eval::cubic_curves(c, keys);
  ASSERT_EQ(curves.tracks.size(), 2u);
  EXPECT_EQ(curves.tracks[0].kind, eval::RotationTrack::Kind::Quaternion);
  EXPECT_EQ(curves.tracks[1].kind, eval::RotationTrack::Kind::Axis);
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const int a = keys[k], b = keys[k + 1];
    for (int t = a; t <= b; ++t) {
      const eval::HermiteBasis h = eval::hermite_basis(static_cast<double>(t - a) / (b - a));
      const auto i = static_cast<Eigen::Index>(k);
      auto component = [&](int col) {
        return eval::hermite(h, curves.rotation_values(i, col), curves.rotation_out(i, col),
                             curves.rotation_values(i + 1, col), curves.rotation_in(i, col));
      };
      Eigen::Quaterniond q(component(3), component(0), component(1), component(2));  // (w, x, y, z)
      q.normalize();
      const Eigen::Quaterniond rebuilt = joint_rotation(c.skeleton.joints[0], r.row(t).data());
      EXPECT_NEAR(std::abs(q.dot(rebuilt)), 1.0, 1e-12) << t;
      // The elbow: (cos θ/2, sin θ/2) rebuilt, θ as the channel holds it (up to whole turns).
      const double theta = 2.0 * std::atan2(component(5), component(4));
      EXPECT_NEAR(std::remainder(motion::rad_to_deg(theta) - r(t, 3), 360.0), 0.0, 1e-9) << t;
      if (t == a || t == b) {
        EXPECT_EQ(r(t, 3), v(t, 3));
      }
    }
  }
  // Between the keys the cubic follows the motion far closer than the straight line.
  const motion::ClipPositions p = motion::forward_kinematics(c);
  EXPECT_LT(eval::measure(c, p, keys, Interpolation::Cubic, 18.0).pos_max_cm,
            0.25 * eval::measure(c, p, keys, Interpolation::Slerp, 18.0).pos_max_cm);
}

TEST(RotationTracks, ValuesAreEachFramesRotationOnThePreviousFramesSide) {
  // The track values take their sines and cosines from motion::sincos_degrees (libm's beyond
  // 1e5 degrees): the same rotations as track_rotation's libm ones to rounding, every frame on
  // the previous one's side of the sphere. Angles from small to a spinning joint's many turns.
  const int frames = 40;
  motion::ChannelMatrix v(frames, 4);
  for (int t = 0; t < frames; ++t)
    v.row(t) << 170.0 * std::sin(0.4 * t) + 37.0 * t, 25.0 * t - 400.0, -90.0 + 1e-7 * t,
        t == 30 ? 3.0e6 : 1000.0 * std::sin(0.3 * t) - 7.5 * t * t;
  const motion::Clip c = clip({joint("root", -1, {0, 0, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}),
                               joint("elbow", 0, {0, 10, 0}, {CK::Xrotation}), joint("tip", 1, {0, 8, 0}, {})},
                              v, 1.0);
  const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(c.skeleton, true);
  ASSERT_EQ(tracks.size(), 2u);
  const motion::ChannelMatrix r = eval::rotation_track_values(tracks, v);
  ASSERT_EQ(r.cols(), 6);
  double worst = 0.0;
  for (int t = 0; t < frames; ++t)
    for (const eval::RotationTrack& track : tracks) {
      std::array<double, 4> expected{};
      eval::track_rotation(track, v.row(t).data(), expected.data());
      double dot = 0.0, norm = 0.0;
      for (int i = 0; i < track.size(); ++i) {
        dot += expected[static_cast<std::size_t>(i)] * r(t, track.first + i);
        norm += r(t, track.first + i) * r(t, track.first + i);
      }
      EXPECT_NEAR(norm, 1.0, 1e-15) << t;
      const double sign = dot < 0.0 ? -1.0 : 1.0;
      for (int i = 0; i < track.size(); ++i)
        worst = std::max(worst, std::abs(sign * r(t, track.first + i) - expected[static_cast<std::size_t>(i)]));
      if (t > 0) {
        double previous = 0.0;
        for (int i = 0; i < track.size(); ++i) previous += r(t, track.first + i) * r(t - 1, track.first + i);
        EXPECT_GE(previous, 0.0) << t;
      }
    }
  // The reference's own rounding: it turns up to ~12,000 degrees into radians before libm.
  EXPECT_LT(worst, 2e-14);
  EXPECT_GT(worst, 0.0) << "not libm's sines, so not its bits";
}

TEST(CubicCurves, KeyQuaternionsChainOnThePreviousKeysSide) {
  // Z turns 20° a frame: keys 10 frames apart are 200° apart, past the half turn, so each key's
  // stored quaternion lies on the far side of the previous one's and the chain must flip it.
  const int frames = 41;
  motion::ChannelMatrix v(frames, 3);
  for (int t = 0; t < frames; ++t) v.row(t) << 20.0 * t, 5.0, 0.0;
  const motion::Clip c = clip(
      {joint("root", -1, {0, 0, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}), joint("tip", 0, {0, 10, 0}, {})}, v,
      1.0);
  const std::vector<int> keys{0, 10, 20, 30, 40};
  const eval::CubicCurves curves = eval::cubic_curves(c, keys);
  const eval::KeyValues stored(c, Interpolation::Cubic);
  int flips = 0;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Eigen::Vector4d value = curves.rotation_values.row(static_cast<Eigen::Index>(k)).transpose();
    const Eigen::Vector4d own = stored.rotations.row(keys[k]).transpose();
    EXPECT_NEAR(value.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(value.dot(own)), 1.0, 1e-12) << "the key's own rotation, up to sign";
    if (value.dot(own) < 0.0) ++flips;
    if (k > 0) {
      EXPECT_GE(value.dot(curves.rotation_values.row(static_cast<Eigen::Index>(k) - 1).transpose()), 0.0) << k;
    }
  }
  EXPECT_GT(flips, 0) << "the stored values alone do not chain";
  // Each segment played from the chain is the rotation the interpolator rebuilds.
  const motion::ChannelMatrix r = eval::reconstruct(c, keys, Interpolation::Cubic);
  for (std::size_t k = 0; k + 1 < keys.size(); ++k)
    for (int t = keys[k]; t <= keys[k + 1]; ++t) {
      const eval::HermiteBasis h = eval::hermite_basis(static_cast<double>(t - keys[k]) / (keys[k + 1] - keys[k]));
      const auto i = static_cast<Eigen::Index>(k);
      Eigen::Vector4d q;
      for (int col = 0; col < 4; ++col)
        q[col] = eval::hermite(h, curves.rotation_values(i, col), curves.rotation_out(i, col),
                               curves.rotation_values(i + 1, col), curves.rotation_in(i, col));
      const Eigen::Quaterniond played(q[3], q[0], q[1], q[2]);
      EXPECT_NEAR(std::abs(played.normalized().dot(joint_rotation(c.skeleton.joints[0], r.row(t).data()))), 1.0, 1e-12)
          << t;
    }
  EXPECT_DOUBLE_EQ(curves.segment_seconds(1), 10 * c.frame_time);
}

TEST(CubicCurves, ChannelTangentsAreTheInterpolatorsAndKeysHoldTheUnwrappedValues) {
  const motion::Clip c = cmu_like_clip(90, 3);
  const std::vector<int> keys{0, 1, 3, 30, 61, 89};  // lengths 1 and 2 too
  const eval::CubicCurves curves = eval::cubic_curves(c, keys);
  const eval::KeyValues stored(c, Interpolation::Cubic);
  const motion::ChannelMatrix r = eval::reconstruct(c, keys, Interpolation::Cubic);
  for (std::size_t k = 0; k < keys.size(); ++k)
    EXPECT_EQ(curves.channel_values.row(static_cast<Eigen::Index>(k)), stored.values.row(keys[k]));
  // The root's positions are channel curves: the Hermite of the stored tangents is the rebuild.
  for (std::size_t k = 0; k + 1 < keys.size(); ++k)
    for (int t = keys[k]; t <= keys[k + 1]; ++t) {
      const eval::HermiteBasis h = eval::hermite_basis(static_cast<double>(t - keys[k]) / (keys[k + 1] - keys[k]));
      const auto i = static_cast<Eigen::Index>(k);
      for (int col = 0; col < 3; ++col)
        EXPECT_NEAR(eval::hermite(h, curves.channel_values(i, col), curves.channel_out(i, col),
                                  curves.channel_values(i + 1, col), curves.channel_in(i, col)),
                    r(t, col), 1e-9)
            << t << " " << col;
    }
  for (Eigen::Index col = 0; col < c.values.cols(); ++col) {
    EXPECT_DOUBLE_EQ(curves.channel_out(0, col), curves.channel_values(1, col) - curves.channel_values(0, col))
        << "a one-frame segment is the chord";
    EXPECT_FALSE(std::isnan(curves.channel_in(1, col)));
  }
}

TEST(CubicRebuild, NeverNaNAndKeysExact) {
  const motion::Clip c = cmu_like_clip(120, 5);
  const std::vector<int> keys{0, 1, 3, 6, 40, 41, 119};
  const motion::ChannelMatrix r = eval::reconstruct(c, keys, Interpolation::Cubic);
  EXPECT_TRUE(r.allFinite());
  const eval::KeyValues stored(c, Interpolation::Cubic);
  for (int k : keys) EXPECT_EQ(r.row(k), stored.values.row(k));
  std::vector<int> all;
  for (int t = 0; t < 120; ++t) all.push_back(t);
  EXPECT_EQ(eval::reconstruct(c, all, Interpolation::Cubic), stored.values);
}

TEST(Hermite, WeightPolynomialsAreTheWeights) {
  eval::TangentWeights w;
  for (int n : {2, 3, 5, 40, 999}) {
    w.set_length(n);
    for (int i = 1; i < n; ++i) {
      double p0 = 0.0, p1 = 0.0, power = 1.0;
      for (std::size_t k = 0; k < 3; ++k) {
        power *= i;
        p0 += w.poly0()[k] * power;
        p1 += w.poly1()[k] * power;
      }
      EXPECT_NEAR(p0, w.w0()[i - 1], 1e-9 * (1.0 + std::abs(w.w0()[i - 1]))) << n << " " << i;
      EXPECT_NEAR(p1, w.w1()[i - 1], 1e-9 * (1.0 + std::abs(w.w1()[i - 1]))) << n << " " << i;
    }
  }
}

TEST(Hermite, WeightsNotKeptGiveTheSameTangentsAndPolynomials) {
  // estimate_segment's cache keeps no weights, only what the tangents and the polynomials read:
  // those must be the kept weights' bits, and asking for the weights afterwards must make them.
  for (int n : {1, 2, 3, 7, 40, 333}) {
    eval::TangentWeights kept, lean;
    kept.set_length(n);
    lean.set_length(n, false);
    EXPECT_EQ(lean.length(), n);
    EXPECT_EQ(lean.poly0(), kept.poly0()) << n;
    EXPECT_EQ(lean.poly1(), kept.poly1()) << n;
    for (const auto& [p0, p1, y0, y1] : {std::array<double, 4>{0.3, -1.7, 2.25, -0.5}, {-12.0, 40.0, 7.0, 3.5}}) {
      double km0 = 0.0, km1 = 0.0, lm0 = 1.0, lm1 = 1.0;
      kept.tangents(p0, p1, y0, y1, km0, km1);
      lean.tangents(p0, p1, y0, y1, lm0, lm1);
      EXPECT_EQ(lm0, km0) << n;
      EXPECT_EQ(lm1, km1) << n;
    }
    lean.set_length(n);  // now with the weights
    for (int i = 1; i < n; ++i) {
      EXPECT_EQ(lean.w0()[i - 1], kept.w0()[i - 1]) << n << " " << i;
      EXPECT_EQ(lean.w1()[i - 1], kept.w1()[i - 1]) << n << " " << i;
    }
  }
}

TEST(CubicRebuild, EstimatedSegmentsEqualTheFitUpToRounding) {
  // The checker's quick rejection: moments carried from one segment to the next, as budget's
  // gallop, bisection and look-ahead move them, against the fit summed afresh.
  const motion::Clip c = cmu_like_clip(600, 9);
  eval::Interpolator fresh(c, Interpolation::Cubic);
  eval::Interpolator carried(c, Interpolation::Cubic);
  std::mt19937 rng(3);
  std::vector<double> x(static_cast<std::size_t>(c.channels())), y(x.size());
  int a = 10, b = 30;
  double worst = 0.0;
  for (int step = 0; step < 400; ++step) {
    switch (step % 4) {
      case 0: b = std::min(599, a + 2 * (b - a)); break;                // gallop
      case 1: b = a + std::max(2, (b - a) * 3 / 4); break;              // bisect
      case 2: a = std::max(0, a - static_cast<int>(rng() % 5)); break;  // look-ahead: earlier start
      default:
        if (b >= 590)
          a = static_cast<int>(rng() % 300), b = a + 2 + static_cast<int>(rng() % 50);
        else
          a = std::min(b - 2, a + static_cast<int>(rng() % 20));
    }
    fresh.set_segment(a, b);
    carried.estimate_segment(a, b);
    for (int t = a; t <= b; t += std::max(1, (b - a) / 7)) {
      fresh.frame(t, x.data());
      carried.frame(t, y.data());
      for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - y[i]));
    }
  }
  EXPECT_LT(worst, 1e-8) << "degrees or file units";
  EXPECT_GT(worst, 0.0) << "summed differently, so not the same bits (why it only rejects)";
}

namespace {

// Segments as the checker moves them while its failing chain changes now and then: every
// `chain_every` steps `chain` becomes a random joint's chain (it and its ancestors), then the
// end grows by half or the start moves up, restarting early when the end nears the clip's.
// `visit(a, b)` runs once per step.
template <class Visit>
void walk_chain_segments(const motion::Clip& c, unsigned seed, int steps, int chain_every, std::vector<char>& chain,
                         Visit visit) {
  const std::size_t joints = c.skeleton.joints.size();
  std::mt19937 rng(seed);
  int a = 10, b = 30;
  for (int step = 0; step < steps; ++step) {
    if (step % chain_every == 0) {
      std::fill(chain.begin(), chain.end(), 0);
      for (int j = static_cast<int>(rng() % joints); j >= 0; j = c.skeleton.joints[static_cast<std::size_t>(j)].parent)
        chain[static_cast<std::size_t>(j)] = 1;
    }
    if (step % 2 == 0)
      b = std::min(599, a + std::max(2, (b - a) * 3 / 2));
    else
      a = std::min(b - 2, a + static_cast<int>(rng() % 9));
    if (b >= 590) a = static_cast<int>(rng() % 300), b = a + 2 + static_cast<int>(rng() % 50);
    visit(a, b);
  }
}

}  // namespace

TEST(CubicRebuild, EstimatedChainsEqualTheFitUpToRounding) {
  // The quick rejection estimates only the failing joint's chain; the chain changes now and then,
  // and the moments must not carry over stale columns when it does.
  const motion::Clip c = cmu_like_clip(600, 11);
  const std::size_t joints = c.skeleton.joints.size();
  eval::Interpolator fresh(c, Interpolation::Cubic);
  eval::Interpolator carried(c, Interpolation::Cubic);
  std::vector<double> x(static_cast<std::size_t>(c.channels())), y(x.size());
  std::vector<char> chain(joints, 0);
  double worst = 0.0;
  int compared = 0;
  walk_chain_segments(c, 5, 400, 37, chain, [&](int a, int b) {
    fresh.set_segment(a, b);
    carried.estimate_segment(a, b, chain.data());
    for (int t = a + 1; t < b; t += std::max(1, (b - a) / 5)) {
      fresh.frame(t, x.data());
      carried.frame_of_joints(t, y.data(), chain.data());
      for (std::size_t j = 0; j < joints; ++j) {
        if (chain[j] == 0) continue;
        const motion::Joint& joint = c.skeleton.joints[j];
        for (std::size_t k = 0; k < joint.channels.size(); ++k) {
          const std::size_t i = static_cast<std::size_t>(joint.first_channel) + k;
          worst = std::max(worst, std::abs(x[i] - y[i]));
          ++compared;
        }
      }
    }
  });
  EXPECT_GT(compared, 1000);
  EXPECT_LT(worst, 1e-8) << "degrees or file units";
}

TEST(CubicRebuild, EstimatedChainsForQuaternionsGiveTheSameBits) {
  // The checker's quick rejection rebuilds its chain as quaternions: estimating only what that
  // reads (no curves of the channels a quaternion track holds) must give those values bit for
  // bit, and the estimate must still follow the fit.
  const motion::Clip c = cmu_like_clip(600, 13);
  const std::size_t joints = c.skeleton.joints.size();
  const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(c.skeleton, true);
  std::vector<char> in_quaternion(static_cast<std::size_t>(c.channels()), 0);
  for (const eval::RotationTrack& track : tracks)
    if (track.kind == eval::RotationTrack::Kind::Quaternion)
      for (const int column : track.columns) in_quaternion[static_cast<std::size_t>(column)] = 1;
  eval::Interpolator fresh(c, Interpolation::Cubic);
  eval::Interpolator every(c, Interpolation::Cubic);
  eval::Interpolator lean(c, Interpolation::Cubic);
  const auto width = static_cast<std::size_t>(fresh.rotations().cols());
  std::vector<double> x(static_cast<std::size_t>(c.channels())), y(x.size()), z(x.size());
  std::vector<double> qx(width), qy(width), qz(width);
  std::vector<char> chain(joints, 0);
  int compared = 0;
  double worst = 0.0;
  walk_chain_segments(c, 9, 300, 29, chain, [&](int a, int b) {
    fresh.set_segment(a, b);
    every.estimate_segment(a, b, chain.data());
    lean.estimate_segment(a, b, chain.data(), true);
    for (int t = a + 1; t < b; t += std::max(1, (b - a) / 5)) {
      fresh.frame(t, x.data(), qx.data());
      every.frame_of_joints(t, y.data(), qy.data(), chain.data());
      lean.frame_of_joints(t, z.data(), qz.data(), chain.data());
      for (const eval::RotationTrack& track : tracks) {
        if (chain[static_cast<std::size_t>(track.joint)] == 0 || track.kind != eval::RotationTrack::Kind::Quaternion)
          continue;
        for (int k = track.first; k < track.first + track.size(); ++k) {
          const auto i = static_cast<std::size_t>(k);
          EXPECT_EQ(qz[i], qy[i]) << "frame " << t << " component " << k;
          worst = std::max(worst, std::abs(qx[i] - qz[i]));
          ++compared;
        }
      }
      for (std::size_t j = 0; j < joints; ++j) {
        if (chain[j] == 0) continue;
        const motion::Joint& joint = c.skeleton.joints[j];
        for (std::size_t k = 0; k < joint.channels.size(); ++k) {
          const std::size_t i = static_cast<std::size_t>(joint.first_channel) + k;
          if (in_quaternion[i]) continue;
          EXPECT_EQ(z[i], y[i]) << "frame " << t << " channel " << i;
          worst = std::max(worst, std::abs(x[i] - z[i]));
          ++compared;
        }
      }
    }
  });
  EXPECT_GT(compared, 1000);
  EXPECT_LT(worst, 1e-8);
}

TEST(CubicRebuild, QuaternionFramesGiveTheTrackByTrackBits) {
  // frame(t, out, quaternions) normalises the leading quaternion tracks all at once; the chain
  // rebuild (frame_of_joints, every joint flagged) and frame(t, out, quaternions, true) go track by
  // track. Every quaternion component, every angle-free channel and every single-axis angle must
  // agree bit for bit: the checker accepts on the first and measure() reports through both.
  const motion::Clip cmu = cmu_like_clip(400, 17);
  // An ASF-like skeleton: quaternion tracks around single-axis ones and a root with positions.
  motion::ChannelMatrix v(150, 12);
  for (int t = 0; t < 150; ++t)
    v.row(t) << 3.0 * std::sin(0.05 * t), 90.0 + t, -2.0 * t, 170.0 * std::sin(0.07 * t), 35.0 * std::cos(0.11 * t),
        -20.0 + 0.5 * t, 120.0 * std::sin(0.13 * t), 10.0 * std::cos(0.3 * t), 45.0 * std::sin(0.09 * t),
        -60.0 * std::cos(0.05 * t), 80.0 * std::sin(0.21 * t), 15.0 * std::sin(0.4 * t);
  const motion::Clip asf =
      clip({joint("root", -1, {0, 0, 0},
                  {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation}),
            joint("elbow", 0, {0, 10, 0}, {CK::Xrotation}),
            joint("wrist", 1, {0, 8, 0}, {CK::Yrotation, CK::Xrotation, CK::Zrotation}),
            joint("knee", 0, {0, -9, 0}, {CK::Xrotation, CK::Zrotation}), joint("tip", 2, {0, 4, 0}, {}),
            joint("toe", 3, {0, -4, 0}, {})},
           v, 1.0);
  for (const motion::Clip* c : {&cmu, &asf}) {
    const std::size_t joints = c->skeleton.joints.size();
    const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(c->skeleton, true);
    eval::Interpolator interpolator(*c, Interpolation::Cubic);
    const auto width = static_cast<std::size_t>(interpolator.rotations().cols());
    const auto channels = static_cast<std::size_t>(c->channels());
    std::vector<double> x(channels), y(channels), z(channels), qx(width), qy(width), qz(width);
    const std::vector<char> all(joints, 1);
    const std::vector<int> quaternion_first = interpolator.quaternion_joints(joints);
    std::vector<char> from_track(channels, 0);  // quaternion channels: only an estimate in x and y
    for (const eval::RotationTrack& track : tracks)
      if (track.kind == eval::RotationTrack::Kind::Quaternion)
        for (const int column : track.columns) from_track[static_cast<std::size_t>(column)] = 1;
    int compared = 0;
    for (int a = 0, length = 2; a + length < c->frames(); a += length, length = length % 37 + 3) {
      interpolator.set_segment(a, a + length);
      for (int t = a + 1; t < a + length; ++t) {
        interpolator.frame(t, x.data(), qx.data());
        interpolator.frame_of_joints(t, y.data(), qy.data(), all.data());
        interpolator.frame(t, z.data(), qz.data(), true);
        for (const eval::RotationTrack& track : tracks) {
          if (track.kind != eval::RotationTrack::Kind::Quaternion) {
            EXPECT_EQ(x[static_cast<std::size_t>(track.columns[0])], y[static_cast<std::size_t>(track.columns[0])]);
            continue;
          }
          for (int k = track.first; k < track.first + 4; ++k) {
            const auto i = static_cast<std::size_t>(k);
            EXPECT_EQ(qx[i], qy[i]) << "frame " << t << " component " << k;
            EXPECT_EQ(qx[i], qz[i]) << "frame " << t << " component " << k;
            ++compared;
          }
        }
        for (std::size_t i = 0; i < channels; ++i)
          if (!from_track[i]) {
            EXPECT_EQ(x[i], z[i]) << "frame " << t << " channel " << i;
          }
      }
    }
    EXPECT_GT(compared, 4 * c->frames());
    EXPECT_GE(std::count_if(quaternion_first.begin(), quaternion_first.end(), [](int f) { return f >= 0; }), 2);
  }
}

TEST(CubicRebuild, RotationTangentsAreTheScalarFitOfEachComponent) {
  // The fit takes a quaternion track's four components as one vector: each must be the scalar
  // least-squares fit of that component alone, to the bit, and the second key on the first's side.
  const motion::Clip c = cmu_like_clip(300, 23);
  eval::Interpolator interpolator(c, Interpolation::Cubic);
  const motion::ChannelMatrix& r = interpolator.rotations();
  const std::vector<eval::RotationTrack>& tracks = interpolator.tracks();
  int compared = 0;
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{0, 1}, {3, 5}, {10, 47}, {47, 299}, {100, 180}}) {
    interpolator.set_segment(a, b);
    const eval::Interpolator::CubicSegment segment = interpolator.cubic_segment();
    eval::TangentWeights w;
    w.set_length(b - a);
    for (const eval::RotationTrack& track : tracks) {
      double dot = 0.0;
      for (int i = 0; i < track.size(); ++i) dot += r(a, track.first + i) * r(b, track.first + i);
      for (int k = track.first; k < track.first + track.size(); ++k) {
        double y0 = 0.0, y1 = 0.0;
        for (int t = a + 1; t < b; ++t) {
          y0 += w.w0()[t - a - 1] * r(t, k);
          y1 += w.w1()[t - a - 1] * r(t, k);
        }
        const double p1 = (dot < 0.0 ? -1.0 : 1.0) * r(b, k);
        double m0 = 0.0, m1 = 0.0;
        w.tangents(r(a, k), p1, y0, y1, m0, m1);
        const auto i = static_cast<std::size_t>(k);
        EXPECT_EQ(segment.rotation_p0[i], r(a, k));
        EXPECT_EQ(segment.rotation_p1[i], p1);
        EXPECT_EQ(segment.rotation_m0[i], m0) << a << "-" << b << " component " << k;
        EXPECT_EQ(segment.rotation_m1[i], m1) << a << "-" << b << " component " << k;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 400);
}

TEST(CubicRebuild, BlocksOfFramesGiveTheFrameByFrameBits) {
  // reconstruct() converts a block of frames' quaternions to angles at a time unless the caller
  // keeps them all: both, and frame(t, out) one frame at a time, must agree to the bit, with
  // segments across the blocks' edges, a one-frame segment and a long one.
  const motion::Clip c = cmu_like_clip(700, 29);
  const std::vector<int> keys{0, 1, 40, 250, 258, 259, 511, 513, 699};
  motion::ChannelMatrix q;
  const motion::ChannelMatrix blocked = eval::reconstruct(c, keys, Interpolation::Cubic);
  const motion::ChannelMatrix whole = eval::reconstruct(c, keys, Interpolation::Cubic, nullptr, &q);
  EXPECT_EQ(blocked, whole);
  eval::Interpolator interpolator(c, Interpolation::Cubic);
  std::vector<double> row(static_cast<std::size_t>(c.channels()));
  for (std::size_t k = 1; k < keys.size(); ++k) {
    interpolator.set_segment(keys[k - 1], keys[k]);
    for (int t = keys[k - 1] + 1; t < keys[k]; ++t) {
      interpolator.frame(t, row.data());
      for (Eigen::Index col = 0; col < c.values.cols(); ++col)
        ASSERT_EQ(blocked(t, col), row[static_cast<std::size_t>(col)]) << "frame " << t << " channel " << col;
    }
  }
  // A clip of one frame: its one key.
  const motion::Clip one = cmu_like_clip(1, 2);
  EXPECT_EQ(eval::reconstruct(one, {0}, Interpolation::Cubic), eval::KeyValues(one, Interpolation::Cubic).values);
}
