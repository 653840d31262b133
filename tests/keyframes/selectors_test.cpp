// The key-frame selectors on hand-made curves, trajectories and clips with answers worked out
// by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "features/curve.hpp"
#include "io/bvh.hpp"
#include "keyframes/amplitude.hpp"
#include "keyframes/chord.hpp"
#include "keyframes/frame_sets.hpp"
#include "keyframes/methods.hpp"
#include "keyframes/quaternion.hpp"
#include "keyframes/saliency.hpp"
#include "motion/fk.hpp"
#include "support/rigs.hpp"

using namespace mocapkf;
using namespace mocapkf::keyframes;
using mocapkf::testing::knee_bend_clip;
using mocapkf::testing::make_skeleton;

namespace {

using Frames = std::vector<int>;

// A clip of `frames` frames of one joint with no channels, at `fps`: enough for selectors that
// read only the curve.
motion::Clip blank_clip(int frames, double fps = 120.0) {
  motion::Clip clip;
  clip.skeleton = make_skeleton({{"Hips", ""}});
  clip.values = motion::ChannelMatrix::Zero(frames, clip.skeleton.channel_count());
  clip.frame_time = 1.0 / fps;
  return clip;
}

features::FeatureCurve hand_curve(const Eigen::VectorXd& smoothed, Frames candidates) {
  features::FeatureCurve c;
  c.projected = smoothed;
  c.smoothed = smoothed;
  c.candidates = std::move(candidates);
  return c;
}

bool valid_key_set(const Frames& keys, int frames) {
  if (keys.empty() || keys.front() != 0 || keys.back() != frames - 1) return false;
  return std::adjacent_find(keys.begin(), keys.end(), [](int a, int b) { return a >= b; }) == keys.end();
}

// A curve that swings harder and harder: sin(t/8) · (1 + t/50).
Eigen::VectorXd growing_wave(int frames) {
  Eigen::VectorXd c(frames);
  for (int t = 0; t < frames; ++t) c[t] = std::sin(t / 8.0) * (1.0 + t / 50.0);
  return c;
}

// Key frames of every selector on a clip, for comparisons.
Frames run(std::string_view method, const motion::Clip& clip, const motion::ClipPositions& positions,
           const features::FeatureCurve& curve, const Params& params) {
  const SelectionInput input{clip, positions, curve, 1.0};
  return keyframes::select(method, input, params);
}

}  // namespace

// ---------------------------------------------------------------- amplitude: steps

TEST(AmplitudeSteps, SplitCountsFollowThePapersExamples) {
  using amplitude::split_count;
  // σ = 1, τ = 0.5, s = 1: the paper's "0.4 → none, 10 → 10".
  EXPECT_EQ(split_count(0.4, 1.0, 0.5, 1.0, 100), 0);
  EXPECT_EQ(split_count(10.0, 1.0, 0.5, 1.0, 100), 10);
  EXPECT_EQ(split_count(0.5, 1.0, 0.5, 1.0, 100), 0);   // A ≤ τσ: nothing
  EXPECT_EQ(split_count(0.75, 1.0, 0.5, 1.0, 100), 0);  // floor(0.75) = 0
  EXPECT_EQ(split_count(2.75, 1.0, 0.5, 0.5, 100), 5);  // floor(5.5)
  EXPECT_EQ(split_count(5.0, 2.0, 0.5, 1.0, 100), 2);   // in units of σ = 2: floor(2.5)
  EXPECT_EQ(split_count(0.9, 2.0, 0.5, 1.0, 100), 0);   // 0.9 ≤ τσ = 1
  EXPECT_EQ(split_count(10.0, 1.0, 0.5, 1.0, 5), 4);    // only 4 frames lie strictly between
  EXPECT_EQ(split_count(10.0, 1.0, 0.5, 1.0, 1), 0);    // neighbours: none
  EXPECT_EQ(split_count(10.0, 0.0, 0.5, 1.0, 100), 0);  // a flat curve never splits
}

TEST(AmplitudeSteps, SplitInsertsUniformlySpacedFramesBetweenCandidates) {
  // σ = 1, τ = 0.5, s = 1. Swings: 0→10: 0.375 (none); 10→40: 3.25 (3 frames at 10 + 30·i/4 =
  // 17.5, 25, 32.5 → 18, 25, 33); 40→50: 1.5 (1 frame at 45).
  Eigen::VectorXd c = Eigen::VectorXd::Zero(51);
  c[10] = 0.375;
  c[40] = 3.625;
  c[50] = 2.125;
  Frames out;
  amplitude::split(c, {0, 10, 40, 50}, 1.0, 0.5, 1.0, out);
  EXPECT_EQ(out, (Frames{0, 10, 18, 25, 33, 40, 45, 50}));
}

TEST(AmplitudeSteps, MergeDropsCrowdedFramesAndKeepsTheLast) {
  Frames out;
  amplitude::merge({0, 3, 5, 10, 11, 20, 21}, 4, out);
  EXPECT_EQ(out, (Frames{0, 5, 10, 21}));  // 3 and 11 crowd; 21 replaces 20
  amplitude::merge({0, 2}, 5, out);
  EXPECT_EQ(out, (Frames{0, 2}));  // both ends always stay
  amplitude::merge({0, 1, 2, 3}, 1, out);
  EXPECT_EQ(out, (Frames{0, 1, 2, 3}));
  amplitude::merge({0, 4, 8, 9}, 4, out);
  EXPECT_EQ(out, (Frames{0, 4, 9}));
}

TEST(AmplitudeSteps, SigmaIsTheSampleStandardDeviation) {
  Eigen::VectorXd c(4);
  c << 1, 2, 3, 4;  // mean 2.5, Σ(x − m)² = 5, /3
  EXPECT_NEAR(amplitude::curve_sigma(c), std::sqrt(5.0 / 3.0), 1e-15);
}

// ---------------------------------------------------------------- amplitude: selector

TEST(AmplitudeSelector, SplitsAndMergesAHandMadeCurve) {
  // −1 for frames 0..49, +1 for 50..99: σ = √(100/99). Candidates 0, 50, 99 (given by hand).
  // s = 0.25: the 0→50 swing of 2 inserts floor(2 / (0.25 σ)) = floor(7.96) = 7 frames at
  // 50·i/8 → 6, 13, 19, 25, 31, 38, 44; the 50→99 swing is 0.
  Eigen::VectorXd c(100);
  for (int t = 0; t < 100; ++t) c[t] = t < 50 ? -1.0 : 1.0;
  const motion::Clip clip = blank_clip(100);
  const motion::ClipPositions positions = motion::ClipPositions::Zero(100, 3);
  const features::FeatureCurve curve = hand_curve(c, {0, 50, 99});
  Params p;
  p.of<Amplitude>().s = 0.25;
  p.of<Amplitude>().min_gap_s = 0.05;  // 6 frames at 120 fps: every gap here is ≥ 6
  EXPECT_EQ(run("amplitude", clip, positions, curve, p), (Frames{0, 6, 13, 19, 25, 31, 38, 44, 50, 99}));
  p.of<Amplitude>().min_gap_s = 0.06;  // 7 frames: 6, 19, 31, 44 crowd their predecessors
  EXPECT_EQ(run("amplitude", clip, positions, curve, p), (Frames{0, 13, 25, 38, 50, 99}));
  p.of<Amplitude>().tau = 2.5;  // 2 ≤ 2.5 σ: nothing inserted
  EXPECT_EQ(run("amplitude", clip, positions, curve, p), (Frames{0, 50, 99}));
}

TEST(AmplitudeSelector, ExactKGivesKForEveryK) {
  const int frames = 500;
  const motion::Clip clip = blank_clip(frames);
  const motion::ClipPositions positions = motion::ClipPositions::Zero(frames, 3);
  const Eigen::VectorXd c = growing_wave(frames);
  // Candidates as compute_curve makes them: the extrema of the curve plus both ends.
  features::FeatureCurve curve = hand_curve(c, {0});
  for (int t = 1; t + 1 < frames; ++t)
    if ((c[t] > c[t - 1] && c[t] > c[t + 1]) || (c[t] < c[t - 1] && c[t] < c[t + 1])) curve.candidates.push_back(t);
  curve.candidates.push_back(frames - 1);
  ASSERT_GT(curve.candidates.size(), 15u);
  Params p;
  for (int k : {2, 3, 5, 10, 17, 40, 100, 250, 499, 500, 600}) {
    p.k = k;
    const Frames keys = run("amplitude", clip, positions, curve, p);
    EXPECT_EQ(static_cast<int>(keys.size()), std::min(k, frames)) << "k " << k;
    EXPECT_TRUE(valid_key_set(keys, frames)) << "k " << k;
  }
  p.k = 1;
  EXPECT_THROW(run("amplitude", clip, positions, curve, p), std::invalid_argument);
}

TEST(AmplitudeSelector, ExactKThinsTheClosestPairKeepingTheMoreTellingFrame) {
  // τ huge: no splits, so the 5 candidates must be thinned to 3. Closest pair 10–12: frame 10
  // lies 0.667 off the line 0→12 (5 vs 4.333), frame 12 lies 0.7 off the line 10→50 (5.2 vs
  // 4.5): 10 goes. Then 0–12 is the closest pair and 12 goes (the first frame stays).
  Eigen::VectorXd c = Eigen::VectorXd::Zero(100);
  c[10] = 5.0;
  c[12] = 5.2;
  c[50] = -5.0;
  EXPECT_EQ(amplitude::exactly_k(c, {0, 10, 12, 50, 99}, 1.0, 1e9, 1, 3), (Frames{0, 50, 99}));
  EXPECT_EQ(amplitude::exactly_k(c, {0, 10, 12, 50, 99}, 1.0, 1e9, 1, 4), (Frames{0, 12, 50, 99}));
}

TEST(AmplitudeSelector, ExactKOnAFlatCurveAddsMidpointsOfTheLongestSegments) {
  // No swing anywhere: 0–99 splits at 49, then 49–99 (longer) at 74, then 0–49 at 24.
  const Eigen::VectorXd c = Eigen::VectorXd::Zero(100);
  EXPECT_EQ(amplitude::exactly_k(c, {0, 99}, 0.0, 0.5, 1, 5), (Frames{0, 24, 49, 74, 99}));
}

TEST(AmplitudeSelector, FlippingTheCurvesSignChangesNoKeyFrame) {
  // The real curve of a hand-built clip, then the same with the principal direction negated
  // (an equally valid eigenvector): every key frame must stay where it was.
  const motion::Clip clip = knee_bend_clip(241, 70);
  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  const double height = motion::skeleton_height(clip.skeleton);
  const features::FeatureCurve curve = features::compute_curve(clip.skeleton, positions, height);
  features::FeatureCurve flipped = curve;
  flipped.direction = -curve.direction;
  flipped.projected = -curve.projected;
  flipped.smoothed = -curve.smoothed;
  Params p;
  p.of<Amplitude>().s = 0.2;
  const Frames keys = run("amplitude", clip, positions, curve, p);
  EXPECT_GT(keys.size(), curve.candidates.size());  // s = 0.2 does split
  EXPECT_EQ(run("amplitude", clip, positions, flipped, p), keys);
  for (int k : {2, 6, 13, 30}) {
    p.k = k;
    EXPECT_EQ(run("amplitude", clip, positions, flipped, p), run("amplitude", clip, positions, curve, p)) << "k " << k;
  }
}

TEST(AmplitudeSelector, RejectsUnusableParametersAndMismatchedCurves) {
  const motion::Clip clip = blank_clip(10);
  const motion::ClipPositions positions = motion::ClipPositions::Zero(10, 3);
  const features::FeatureCurve curve = hand_curve(Eigen::VectorXd::Zero(10), {0, 9});
  Params p;
  p.of<Amplitude>().s = 0;
  EXPECT_THROW(run("amplitude", clip, positions, curve, p), std::invalid_argument);
  p = {};
  p.of<Amplitude>().tau = -1;
  EXPECT_THROW(run("amplitude", clip, positions, curve, p), std::invalid_argument);
  const features::FeatureCurve short_curve = hand_curve(Eigen::VectorXd::Zero(9), {0, 8});
  EXPECT_THROW(run("amplitude", clip, positions, short_curve, {}), std::invalid_argument);
  EXPECT_EQ(run("amplitude", clip, positions, curve, {}), (Frames{0, 9}));
}

TEST(AmplitudeSelector, ReportsTheParametersItUsed) {
  EXPECT_EQ(find_method("amplitude").k, KUse::Optional);
  EXPECT_EQ(parameters_json("amplitude", {}),
            nlohmann::json::parse(R"({"tau":0.5,"s":1.0,"min_gap_s":0.05,"k":null})"));
  Params p;
  p.k = 12;
  EXPECT_EQ(parameters_json("amplitude", p)["k"], 12);
}

// ---------------------------------------------------------------- uniform

TEST(Uniform, EvenlySpacedWithBothEnds) {
  EXPECT_EQ(uniform_frames(101, 5), (Frames{0, 25, 50, 75, 100}));
  EXPECT_EQ(uniform_frames(10, 4), (Frames{0, 3, 6, 9}));
  EXPECT_EQ(uniform_frames(11, 4), (Frames{0, 3, 7, 10}));  // 3.33, 6.67 round to 3, 7
  EXPECT_EQ(uniform_frames(5, 5), (Frames{0, 1, 2, 3, 4}));

  const motion::Clip clip = blank_clip(11);
  const motion::ClipPositions positions = motion::ClipPositions::Zero(11, 3);
  const features::FeatureCurve curve = hand_curve(Eigen::VectorXd::Zero(11), {0, 10});
  Params p;
  p.k = 4;
  EXPECT_EQ(run("uniform", clip, positions, curve, p), (Frames{0, 3, 7, 10}));
  p.k = 20;
  EXPECT_EQ(run("uniform", clip, positions, curve, p).size(), 11u);
  p.k.reset();
  EXPECT_THROW(run("uniform", clip, positions, curve, p), std::invalid_argument);
  p.k = 1;
  EXPECT_THROW(run("uniform", clip, positions, curve, p), std::invalid_argument);
  EXPECT_EQ(find_method("uniform").k, KUse::Required);
  EXPECT_EQ(parameters_json("uniform", p), nlohmann::json::parse(R"({"k":1})"));
}

// ---------------------------------------------------------------- quaternion

namespace {

// Root (no rotation channels used: all zero) and one joint turning about Z by `angle(t)` degrees.
motion::Clip turning_clip(int frames, const std::function<double(int)>& angle) {
  motion::Clip clip;
  clip.skeleton = make_skeleton({{"Hips", ""}, {"Arm", "Hips", 10, 0, 0}, {"Arm_End", "Arm", 10, 0, 0, true}});
  clip.values = motion::ChannelMatrix::Zero(frames, clip.skeleton.channel_count());
  const int z = clip.skeleton.joints[1].first_channel;  // Zrotation comes first
  for (int t = 0; t < frames; ++t) clip.values(t, z) = angle(t);
  clip.frame_time = 1.0 / 120.0;
  return clip;
}

}  // namespace

TEST(Quaternion, PoseStepsAreTheJointAnglesTurnedEachFrame) {
  const motion::Clip clip = turning_clip(4, [](int t) { return 10.0 * t * t; });  // 0, 10, 40, 90°
  const Eigen::VectorXd q = quaternion::pose_steps(clip);
  ASSERT_EQ(q.size(), 4);
  EXPECT_EQ(q[0], 0.0);
  EXPECT_NEAR(q[1], motion::deg_to_rad(10), 1e-12);
  EXPECT_NEAR(q[2], motion::deg_to_rad(30), 1e-12);
  EXPECT_NEAR(q[3], motion::deg_to_rad(50), 1e-12);
}

TEST(Quaternion, FastFirstHalfGetsMoreKeys) {
  // 5° per frame for frames 1..40 (200°), then 1° per frame for 41..100 (60°): total 260°.
  // k = 12: targets m · 260/11 = 23.6, 47.3, 70.9, 94.5, 118.2, 141.8, 165.5, 189.1 (reached
  // at frames ceil(target / 5) = 5, 10, 15, 19, 24, 29, 34, 38), then 212.7 and 236.4 (reached
  // at 40 + ceil(target − 200) = 53 and 77).
  const motion::Clip clip = turning_clip(101, [](int t) { return t <= 40 ? 5.0 * t : 200.0 + (t - 40); });
  Params p;
  p.k = 12;
  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  const features::FeatureCurve curve = hand_curve(Eigen::VectorXd::Zero(101), {0, 100});
  const Frames keys = run("quaternion", clip, positions, curve, p);
  EXPECT_EQ(keys, (Frames{0, 5, 10, 15, 19, 24, 29, 34, 38, 53, 77, 100}));
  EXPECT_GT(std::count_if(keys.begin(), keys.end(), [](int f) { return f <= 50; }), 7);
}

TEST(Quaternion, CollisionsMoveToTheNearestFreeFrame) {
  // All the turning happens between frames 49 and 50: every target is first reached at 50.
  const Eigen::VectorXd steps = [] {
    Eigen::VectorXd s = Eigen::VectorXd::Zero(101);
    s[50] = 1.0;
    return s;
  }();
  EXPECT_EQ(quaternion::arc_length_frames(steps, 5), (Frames{0, 49, 50, 51, 100}));
  EXPECT_EQ(quaternion::arc_length_frames(steps, 7), (Frames{0, 48, 49, 50, 51, 52, 100}));
  // No motion at all: uniform.
  EXPECT_EQ(quaternion::arc_length_frames(Eigen::VectorXd::Zero(101), 5), (Frames{0, 25, 50, 75, 100}));
  // Every frame wanted.
  EXPECT_EQ(quaternion::arc_length_frames(steps, 101).size(), 101u);
}

// ---------------------------------------------------------------- saliency

namespace {

// One point moving at unit speed along x, turning a right angle at frame `corner` to move
// along y: a sharp corner.
motion::ClipPositions corner_trajectory(int frames, int corner) {
  motion::ClipPositions p = motion::ClipPositions::Zero(frames, 3);
  for (int t = 0; t < frames; ++t) {
    p(t, 0) = std::min(t, corner);
    p(t, 1) = std::max(0, t - corner);
  }
  return p;
}

}  // namespace

TEST(Saliency, ASharpCornerIsTheMostSalientFrame) {
  const motion::ClipPositions p = corner_trajectory(101, 50);
  const Eigen::VectorXd s = saliency::curve_saliency(p, {3, 6, 12, 24});
  Eigen::Index best;
  s.maxCoeff(&best);
  EXPECT_EQ(best, 50);
  // On a straight stretch out of the corner's reach nothing is salient, up to the clip's ends
  // (point reflection keeps them straight). With σ = 3 the widest window (2σ = 6: boxes of
  // half widths 5, 5, 6) reaches 16 frames: from frame 34 it sees up to the corner itself, which
  // is still on the line; from 35 it sees frame 51, off the line.
  const Eigen::VectorXd fine = saliency::curve_saliency(p, {3});
  EXPECT_NEAR(fine[2], 0.0, 1e-9);
  EXPECT_NEAR(fine[34], 0.0, 1e-9);
  EXPECT_GT(fine[35], 1e-6);
  EXPECT_NEAR(fine[98], 0.0, 1e-9);
  EXPECT_NEAR(fine[50], 1.0, 1e-12);  // normalised to its maximum

  const motion::Clip clip = blank_clip(101);
  Params params;
  params.k = 3;
  const features::FeatureCurve curve = hand_curve(Eigen::VectorXd::Zero(101), {0, 100});
  EXPECT_EQ(run("saliency", clip, p, curve, params), (Frames{0, 50, 100}));
}

TEST(Saliency, DoesNotDependOnWhatTheHeapHeldBefore) {
  // The box filters used to leave their first rows unset, and the next pass's running sum read
  // them: saliency then depended on leftover heap contents (a batch of clips gave other key
  // frames than each clip alone). Freed blocks of the filters' sizes, filled with NaN, are what
  // malloc hands out next; the result must not change and must stay finite.
  const motion::ClipPositions p = corner_trajectory(301, 150);
  const std::vector<double> sigmas{3, 6, 12};
  const Eigen::VectorXd clean = saliency::curve_saliency(p, sigmas);
  ASSERT_TRUE(clean.allFinite());
  for (int round = 0; round < 3; ++round) {
    {
      std::vector<Eigen::MatrixXd> poison;
      for (int rows = 301; rows <= 301 + 2 * 60; ++rows)
        poison.emplace_back(Eigen::MatrixXd::Constant(rows, 4, std::numeric_limits<double>::quiet_NaN()));
    }
    const Eigen::VectorXd again = saliency::curve_saliency(p, sigmas);
    ASSERT_TRUE(again.allFinite()) << "round " << round;
    EXPECT_EQ(again, clean) << "round " << round;
  }
}

TEST(Saliency, BoxWidthsMatchTheGaussiansVariance) {
  // σ = 3: √(4·9 + 1) = 6.08 → widths 5 or 7; two 5s and a 7 give variance (24 + 24 + 48)/12 = 8,
  // the closer of 8 and 10 to 9 (a tie, resolved to the narrower).
  EXPECT_EQ(saliency::box_half_widths(3.0), (std::array<int, 3>{2, 2, 3}));
  EXPECT_EQ(saliency::box_half_widths(0.5), (std::array<int, 3>{0, 0, 0}));  // 0 beats 2/3 for 1/4
  for (double sigma : {0.75, 1.0, 1.5, 3.0, 6.0, 12.0, 24.0, 48.0, 100.0}) {
    const auto h = saliency::box_half_widths(sigma);
    double variance = 0;
    for (int x : h) variance += ((2.0 * x + 1) * (2.0 * x + 1) - 1) / 12.0;
    const int wl = 2 * h[0] + 1;
    // One pass moving from wl to wl + 2 changes the variance by (wl + 1)/3: the best choice is
    // within half of that.
    EXPECT_LE(std::abs(variance - sigma * sigma), (wl + 1) / 6.0 + 1e-12) << "sigma " << sigma;
  }
}

TEST(Saliency, TwoCornersAreBothFound) {
  // x for 0..30, y for 30..70, x again after 70.
  motion::ClipPositions p = motion::ClipPositions::Zero(101, 3);
  for (int t = 0; t < 101; ++t) {
    p(t, 0) = std::min(t, 30) + std::max(0, t - 70);
    p(t, 1) = std::clamp(t - 30, 0, 40);
  }
  const motion::Clip clip = blank_clip(101);
  Params params;
  params.k = 4;
  const features::FeatureCurve curve = hand_curve(Eigen::VectorXd::Zero(101), {0, 100});
  EXPECT_EQ(run("saliency", clip, p, curve, params), (Frames{0, 30, 70, 100}));
}

TEST(Saliency, PickingSuppressesNeighboursWithinTheGap) {
  Eigen::VectorXd s(10);
  s << 0, 1, 5, 4.9, 0, 0, 3, 0, 0, 0;
  // Local maxima: 2 (5) and 6 (3). Frame 3 (4.9) is more salient than 6 but no maximum.
  EXPECT_EQ(saliency::pick_salient(s, 4, 2), (Frames{0, 2, 6, 9}));
  EXPECT_EQ(saliency::pick_salient(s, 4, 1), (Frames{0, 2, 6, 9}));
  // Maxima exhausted: the most salient other frames the gap allows (3, then 1 is 1 from 0 and 2).
  EXPECT_EQ(saliency::pick_salient(s, 5, 1), (Frames{0, 2, 3, 6, 9}));
  EXPECT_EQ(saliency::pick_salient(s, 5, 2), (Frames{0, 2, 4, 6, 9}));
  // A gap of 5 blocks everything after the ends: fill with the most salient frames.
  EXPECT_EQ(saliency::pick_salient(s, 5, 5), (Frames{0, 2, 3, 6, 9}));
  EXPECT_EQ(saliency::pick_salient(s, 10, 5).size(), 10u);
}

TEST(Saliency, ReportsItsScales) {
  Params p;
  p.k = 7;
  EXPECT_EQ(parameters_json("saliency", p),
            nlohmann::json::parse(R"({"k":7,"sigmas_s":[0.025,0.05,0.1,0.2],"min_gap_s":0.05})"));
}

// ---------------------------------------------------------------- chord

namespace {

// A reproducible random walk: `frames` × `columns`, steps uniform in [−1, 1].
Trajectory random_walk(int frames, int columns, unsigned seed) {
  Trajectory u(frames, columns);
  unsigned state = seed;
  auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;
  };
  for (int c = 0; c < columns; ++c) u(0, c) = 0.0;
  for (int t = 1; t < frames; ++t)
    for (int c = 0; c < columns; ++c) u(t, c) = u(t - 1, c) + next();
  return u;
}

double total_cost(const Trajectory& u, const Frames& keys) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) sum += segment_cost(u, keys[i], keys[i + 1]);
  return sum;
}

}  // namespace

TEST(Chord, SegmentCostIsTheSquaredDistanceFromTheChord) {
  // Column 0: t² for t = 0..4; column 1: 3t (straight, costs nothing). Chord 0 → 4 of t² is 4t:
  // off by 1 − 4, 4 − 8, 9 − 12 → 9 + 16 + 9 = 34. Chord 0 → 2: 1 − 2 → 1.
  Trajectory u(5, 2);
  for (int t = 0; t < 5; ++t) u.row(t) << t * t, 3.0 * t;
  EXPECT_DOUBLE_EQ(segment_cost(u, 0, 4), 34.0);
  EXPECT_DOUBLE_EQ(segment_cost(u, 0, 2), 1.0);
  EXPECT_DOUBLE_EQ(segment_cost(u, 2, 3), 0.0);  // nothing strictly inside
  std::vector<double> out, work;
  costs_from(u, 0, 4, out, work);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_NEAR(out[4], 34.0, 1e-12);
  EXPECT_NEAR(out[2], 1.0, 1e-12);
  // Backwards from 4: [2, 4] is 4, 9, 16 with chord midpoint 10 → 1; [1, 4]: chord 1 + 5τ gives
  // 6, 11 against 4, 9 → 4 + 4 = 8.
  costs_from(u, 4, 0, out, work);
  EXPECT_NEAR(out[2], 1.0, 1e-12);
  EXPECT_NEAR(out[3], 8.0, 1e-12);
  EXPECT_NEAR(out[4], 34.0, 1e-12);
}

TEST(Chord, OnePassCostsEqualTheDirectSums) {
  const Trajectory u = random_walk(60, 7, 11);
  std::vector<double> out, work;
  costs_from(u, 12, 50, out, work);
  ASSERT_EQ(out.size(), 39u);
  for (int len = 0; len <= 38; ++len)
    EXPECT_NEAR(out[static_cast<std::size_t>(len)], segment_cost(u, 12, 12 + len), 1e-9) << "len " << len;
  costs_from(u, 50, 12, out, work);
  for (int len = 0; len <= 38; ++len)
    EXPECT_NEAR(out[static_cast<std::size_t>(len)], segment_cost(u, 50 - len, 50), 1e-9) << "len " << len;
}

TEST(Chord, RefinementFindsTheCornersOfAPolyline) {
  // x grows for frames 0..30, then y for 30..70, then x again: corners at 30 and 70. Uniform
  // keys 0, 33, 67, 100 move to the corners, where every chord lies on the path (cost 0); the
  // second sweep moves nothing.
  Trajectory u(101, 2);
  for (int t = 0; t <= 100; ++t) u.row(t) << std::min(t, 30) + std::max(0, t - 70), std::clamp(t - 30, 0, 40);
  Frames keys = uniform_frames(101, 4);
  ASSERT_EQ(keys, (Frames{0, 33, 67, 100}));
  EXPECT_EQ(chord::refine(u, keys, 50), 2);
  EXPECT_EQ(keys, (Frames{0, 30, 70, 100}));
  EXPECT_EQ(total_cost(u, keys), 0.0);
  Frames unmoved = uniform_frames(101, 4);
  EXPECT_EQ(chord::refine(u, unmoved, 0), 0);  // no sweep allowed: nothing moves
  EXPECT_EQ(unmoved, (Frames{0, 33, 67, 100}));
}

TEST(Chord, OneInnerKeyLandsOnTheBruteForceMinimum) {
  const Trajectory u = random_walk(80, 5, 3);
  int best = 1;
  for (int m = 2; m < 79; ++m)
    if (segment_cost(u, 0, m) + segment_cost(u, m, 79) < segment_cost(u, 0, best) + segment_cost(u, best, 79)) best = m;
  Frames keys{0, 40, 79};
  chord::refine(u, keys, 50);
  EXPECT_EQ(keys, (Frames{0, best, 79}));
}

TEST(Chord, RefinementNeverRaisesTheCostAndStopsAtAFixedPoint) {
  const Trajectory u = random_walk(500, 9, 5);
  Frames keys = uniform_frames(500, 20);
  const double before = total_cost(u, keys);
  const int sweeps = chord::refine(u, keys, 100);
  EXPECT_GE(sweeps, 2);
  EXPECT_LT(sweeps, 100);
  EXPECT_TRUE(valid_key_set(keys, 500));
  EXPECT_EQ(keys.size(), 20u);
  EXPECT_LT(total_cost(u, keys), before);
  // At the fixed point no key can improve alone: one sweep, nothing moves.
  const Frames fixed = keys;
  EXPECT_EQ(chord::refine(u, keys, 100), 1);
  EXPECT_EQ(keys, fixed);
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const int p = keys[i - 1], q = keys[i + 1];
    const double here = segment_cost(u, p, keys[i]) + segment_cost(u, keys[i], q);
    for (int m = p + 1; m < q; ++m)
      EXPECT_GE(segment_cost(u, p, m) + segment_cost(u, m, q), here * (1 - 1e-9)) << "key " << i;
  }
}

TEST(Chord, SelectorRefinesUniformKeysOnTheJointPositions) {
  // One point on the polyline above, as the clip's positions: the selector's keys are the corners.
  motion::ClipPositions p = motion::ClipPositions::Zero(101, 3);
  for (int t = 0; t <= 100; ++t) {
    p(t, 0) = std::min(t, 30) + std::max(0, t - 70);
    p(t, 1) = std::clamp(t - 30, 0, 40);
  }
  const motion::Clip clip = blank_clip(101);
  const features::FeatureCurve curve = hand_curve(Eigen::VectorXd::Zero(101), {0, 100});
  Params params;
  params.k = 4;
  EXPECT_EQ(run("chord", clip, p, curve, params), (Frames{0, 30, 70, 100}));
  params.of<Chord>().max_sweeps = 0;  // uniform, untouched
  EXPECT_EQ(run("chord", clip, p, curve, params), (Frames{0, 33, 67, 100}));
  params.of<Chord>().max_sweeps = -1;
  EXPECT_THROW(run("chord", clip, p, curve, params), std::invalid_argument);
  params = {};
  EXPECT_THROW(run("chord", clip, p, curve, params), std::invalid_argument);  // needs K
  params.k = 200;
  EXPECT_EQ(run("chord", clip, p, curve, params).size(), 101u);
  EXPECT_EQ(find_method("chord").k, KUse::Required);
  params.k = 7;
  EXPECT_EQ(parameters_json("chord", params), nlohmann::json::parse(R"({"k":7,"max_sweeps":50})"));
}

// ---------------------------------------------------------------- every selector

TEST(Selectors, EveryOneGivesAValidSetOnAHandBuiltClip) {
  const motion::Clip clip = knee_bend_clip(300, 60);
  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  const features::FeatureCurve curve =
      features::compute_curve(clip.skeleton, positions, motion::skeleton_height(clip.skeleton));
  Params p;
  p.k = 15;
  for (const char* method : {"amplitude", "uniform", "saliency", "quaternion", "chord"}) {
    const Frames keys = run(method, clip, positions, curve, p);
    EXPECT_EQ(keys.size(), 15u) << method;
    EXPECT_TRUE(valid_key_set(keys, 300)) << method;
  }
}

// ---------------------------------------------------------------- real fixtures (tests/data)

TEST(RealFixtures, EverySelectorOnACmuClip) {
  const motion::Clip clip = io::read_bvh(std::string(MOCAPKF_TEST_DATA) + "/cmu_mb/05_06.bvh");
  ASSERT_EQ(clip.frames(), 885);
  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  const double height = motion::skeleton_height(clip.skeleton);
  const features::FeatureCurve curve = features::compute_curve(clip.skeleton, positions, height);

  // The paper's method with its own K.
  const Frames own = run("amplitude", clip, positions, curve, {});
  EXPECT_TRUE(valid_key_set(own, 885));
  // Nothing closer than min_gap = round(0.05 · 120) = 6 frames.
  for (std::size_t i = 1; i < own.size(); ++i) EXPECT_GE(own[i] - own[i - 1], 6) << "after " << own[i - 1];

  Params p;
  for (int k : {2, 10, 37, 90}) {
    p.k = k;
    for (const char* method : {"amplitude", "uniform", "saliency", "quaternion", "chord"}) {
      const Frames keys = run(method, clip, positions, curve, p);
      EXPECT_EQ(static_cast<int>(keys.size()), k) << method << " k " << k;
      EXPECT_TRUE(valid_key_set(keys, 885)) << method << " k " << k;
    }
  }

  // The principal direction's sign changes nothing.
  features::FeatureCurve flipped = curve;
  flipped.direction = -curve.direction;
  flipped.projected = -curve.projected;
  flipped.smoothed = -curve.smoothed;
  EXPECT_EQ(run("amplitude", clip, positions, flipped, {}), own);
  p.k = 37;
  EXPECT_EQ(run("amplitude", clip, positions, flipped, p), run("amplitude", clip, positions, curve, p));
}
