// analysis::analyse_clip, the use case every command shares: T-pose handling, the methods asked
// for and the K they share, the curve kept or not, and its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "analysis/analyse.hpp"
#include "eval/metrics.hpp"
#include "io/bvh.hpp"
#include "motion/fk.hpp"
#include "support/rigs.hpp"

namespace {

using namespace mocapkf;
using mocapkf::testing::knee_bend_clip;

const std::string kData = MOCAPKF_TEST_DATA;

// The cgspeed DAZ conversion of CMU 09_06: 142 frames, the first an inserted T-pose (the AMC of
// the same trial has 141; tests/data/README.md), then 4 frames that blend out of it, so the
// analysis covers file frames 5..141 (137 frames).
motion::Clip daz_run() { return io::read_bvh(kData + "/cmu_daz/09_06.bvh"); }

TEST(Analyse, LeavesTheInsertedTPoseOutUnlessAskedToKeepIt) {
  const motion::Clip clip = daz_run();
  analysis::AnalysisOptions options;
  const analysis::ClipAnalysis a = analysis::analyse_clip(clip, options);
  EXPECT_EQ(a.file_frames, 142);
  EXPECT_EQ(a.first_frame, 5);
  EXPECT_EQ(a.blend_frames, 4);
  EXPECT_EQ(a.frames, 137);
  ASSERT_EQ(a.methods.size(), 4u);  // the defaults: amplitude, uniform, nearopt, budget
  for (const auto& m : a.methods) {
    EXPECT_EQ(m.metrics.frames, 137) << m.method;
    EXPECT_EQ(m.keyframes.front(), 0) << m.method;
    EXPECT_EQ(m.keyframes.back(), 136) << m.method;
  }
  options.keep_tpose = true;
  const analysis::ClipAnalysis kept = analysis::analyse_clip(clip, options);
  EXPECT_EQ(kept.first_frame, 0);
  EXPECT_EQ(kept.frames, 142);
  EXPECT_EQ(kept.methods[0].keyframes.back(), 141);
}

TEST(Analyse, MethodsThatNeedKRunAtAmplitudesK) {
  const analysis::ClipAnalysis a = analysis::analyse_clip(daz_run(), {});
  ASSERT_EQ(a.methods.size(), 4u);
  EXPECT_EQ(a.methods[0].method, "amplitude");
  EXPECT_EQ(a.methods[1].method, "uniform");
  EXPECT_EQ(a.methods[2].method, "nearopt");
  EXPECT_EQ(a.methods[3].method, "budget");
  EXPECT_EQ(a.methods[3].params["budget"], 1.0);  // 1 % of the height: this DAZ file has no unit
  EXPECT_LE(a.methods[3].metrics.pos_max_pct, 1.0);
  const int k = a.methods[0].metrics.k;
  EXPECT_EQ(a.methods[2].metrics.k, k);
  EXPECT_EQ(static_cast<int>(a.methods[0].keyframes.size()), k);
  EXPECT_EQ(a.methods[1].metrics.k, k);
  // Uniform: round(136 · i / (k − 1)).
  std::vector<int> uniform;
  for (int i = 0; i < k; ++i) uniform.push_back(static_cast<int>(std::lround(136.0 * i / (k - 1))));
  EXPECT_EQ(a.methods[1].keyframes, uniform);
  for (const auto& m : a.methods) {
    if (m.method != "budget") {
      EXPECT_DOUBLE_EQ(m.metrics.ratio_pct, 100.0 * k / 137) << m.method;
    }
    EXPECT_DOUBLE_EQ(m.metrics.paper_rmse, std::sqrt(m.metrics.paper_error)) << m.method;
    EXPECT_GT(m.metrics.pos_mean_pct, 0.0) << m.method;
    EXPECT_GE(m.metrics.pos_max_pct, m.metrics.pos_mean_pct) << m.method;
  }
}

// Budget keeps the keys an animation package plays back (cubic curves) unless --interp names one
// interpolation for all; the paper's comparison stays linear. Each row says which it used, and
// the stored figures are the ones of that rebuild.
TEST(Analyse, BudgetRunsUnderCubicByDefaultAndAnExplicitInterpolationAppliesToAll) {
  const motion::Clip clip = daz_run();
  const analysis::ClipAnalysis a = analysis::analyse_clip(clip, {});
  ASSERT_EQ(a.methods.size(), 4u);
  for (const auto& m : a.methods) EXPECT_EQ(m.params["interp"], m.method == "budget" ? "cubic" : "linear") << m.method;
  const analysis::MethodResult& cubic = a.methods[3];
  EXPECT_LE(cubic.metrics.pos_max_pct, 1.0);
  const motion::Clip analysed = [&] {
    int first = 0;
    return analysis::analysed_frames(clip, false, first);
  }();
  const eval::Metrics remeasured = eval::measure(analysed, motion::forward_kinematics(analysed), cubic.keyframes,
                                                 eval::Interpolation::Cubic, a.height);
  EXPECT_EQ(remeasured.pos_max_pct, cubic.metrics.pos_max_pct);
  EXPECT_EQ(remeasured.pos_mean_pct, cubic.metrics.pos_mean_pct);

  analysis::AnalysisOptions linear;
  linear.params.interpolation = eval::Interpolation::Linear;
  const analysis::ClipAnalysis b = analysis::analyse_clip(clip, linear);
  for (const auto& m : b.methods) EXPECT_EQ(m.params["interp"], "linear") << m.method;
  EXPECT_LE(b.methods[3].metrics.pos_max_pct, 1.0);
  // Curves need far fewer keys than straight lines for the same tolerance.
  EXPECT_LT(2 * cubic.keyframes.size(), b.methods[3].keyframes.size());
  // The same methods and settings, rebuilt otherwise: another params key, so an index re-analyses.
  EXPECT_NE(analysis::params_key({}), analysis::params_key(linear));
  const nlohmann::json key = nlohmann::json::parse(analysis::params_key({}));
  EXPECT_EQ(key["settings"]["budget"]["interp"], "cubic");
  EXPECT_EQ(key["interp"], "linear");
  EXPECT_FALSE(key["settings"]["nearopt"].contains("interp"));
  // An all-linear run keeps the key it had before methods had interpolations of their own.
  const nlohmann::json linear_key = nlohmann::json::parse(analysis::params_key(linear));
  EXPECT_EQ(linear_key["interp"], "linear");
  EXPECT_FALSE(linear_key["settings"]["budget"].contains("interp"));
}

TEST(Analyse, AGivenKIsUsedByEveryMethod) {
  analysis::AnalysisOptions options;
  options.methods = {"uniform", "quaternion", "amplitude"};
  options.params.k = 5;
  const analysis::ClipAnalysis a = analysis::analyse_clip(daz_run(), options);
  ASSERT_EQ(a.methods.size(), 3u);
  EXPECT_EQ(a.methods[0].keyframes, (std::vector<int>{0, 34, 68, 102, 136}));  // 136 · i / 4
  for (const auto& m : a.methods) {
    EXPECT_EQ(m.metrics.k, 5) << m.method;
    EXPECT_EQ(m.keyframes.size(), 5u) << m.method;
    EXPECT_DOUBLE_EQ(m.metrics.ratio_pct, 500.0 / 137) << m.method;
  }
}

TEST(Analyse, KeepsTheWholeCurveOnlyWhenAsked) {
  // The knee bends fully at t = 20, 60, 100 and is straight at 0, 40, 80, 120: the candidates
  // (features_test derives them) are kept either way, the 9 × T distances only with keep_curve.
  const motion::Clip clip = knee_bend_clip(121, 40);
  analysis::AnalysisOptions options;
  const analysis::ClipAnalysis summary = analysis::analyse_clip(clip, options);
  EXPECT_EQ(summary.first_frame, 0);
  EXPECT_EQ(summary.curve.candidates, (std::vector<int>{0, 20, 40, 60, 80, 100, 120}));
  EXPECT_EQ(summary.curve.distances.size(), 0);
  options.keep_curve = true;
  const analysis::ClipAnalysis full = analysis::analyse_clip(clip, options);
  EXPECT_EQ(full.curve.distances.rows(), 9);
  EXPECT_EQ(full.curve.distances.cols(), 121);
  EXPECT_EQ(full.curve.smoothed.size(), 121);
  EXPECT_EQ(full.curve.candidates, summary.curve.candidates);
  EXPECT_GT(full.explained_variance, 0.99);
  // Every candidate is a key frame of the amplitude method.
  const std::vector<int>& keys = full.methods[0].keyframes;
  for (int c : full.curve.candidates)
    EXPECT_NE(std::find(keys.begin(), keys.end(), c), keys.end()) << "candidate " << c;
}

TEST(Analyse, RejectsAnUnknownMethodAndAClipTooShortToAnalyse) {
  analysis::AnalysisOptions options;
  options.methods = {"amplitude", "no-such-method"};
  EXPECT_THROW(analysis::analyse_clip(daz_run(), options), std::invalid_argument);
  // other/testA.bvh has a single frame.
  EXPECT_THROW(analysis::analyse_clip(io::read_bvh(kData + "/other/testA.bvh"), {}), std::runtime_error);
}

// The params key of the default options and of non-default curve options, as written before the
// curve options had a field table: an index written then must not re-analyse its clips.
TEST(ParamsKey, StaysByteIdenticalForTheDefaultsAndForChangedCurveOptions) {
  analysis::AnalysisOptions options;
  EXPECT_EQ(analysis::params_key(options),
            R"({"interp":"linear","k":null,"keep_tpose":false,"lowess_min_span":5,"lowess_span_fraction":0.05,)"
            R"("methods":["amplitude","uniform","nearopt","budget"],"revisions":{"budget":4},)"
            R"("settings":{"amplitude":{"k":null,"min_gap_s":0.05,"s":1.0,"tau":0.5},)"
            R"("budget":{"budget":1.0,"interp":"cubic"},"nearopt":{"k":null,"position_cost":false},)"
            R"("uniform":{"k":null}}})");
  options.curve.lowess_span_fraction = 0.125;
  options.curve.lowess_min_span = 9;
  options.keep_tpose = true;
  options.methods = {"uniform", "optimal"};
  options.params.k = 12;
  EXPECT_EQ(analysis::params_key(options),
            R"({"interp":"linear","k":12,"keep_tpose":true,"lowess_min_span":9,"lowess_span_fraction":0.125,)"
            R"("methods":["uniform","optimal"],"settings":{"optimal":{"k":12,"max_segment":0},"uniform":{"k":12}}})");
}

// Every option the table lists reaches the key under its own name, and changing it changes the
// key (that the table lists every member of CurveOptions is checked when it compiles).
TEST(ParamsKey, HoldsEveryKeyedOptionUnderItsName) {
  const analysis::AnalysisOptions defaults;
  const nlohmann::json key = nlohmann::json::parse(analysis::params_key(defaults));
  std::vector<std::string> listed;
  analysis::AnalysisOptions::keyed_fields(defaults, [&](auto field) {
    const std::string name(field.key);
    listed.push_back(name);
    ASSERT_TRUE(key.contains(name)) << name;
    EXPECT_EQ(key[name], nlohmann::json(field.value)) << name;
    analysis::AnalysisOptions changed = defaults;
    analysis::AnalysisOptions::keyed_fields(changed, [&](auto other) {
      if (other.key != field.key) return;
      using T = std::remove_cvref_t<decltype(other.value)>;
      if constexpr (std::is_same_v<T, bool>)
        other.value = !other.value;
      else
        other.value = static_cast<T>(other.value * 2);
    });
    EXPECT_NE(nlohmann::json::parse(analysis::params_key(changed))[name], key[name]) << name;
  });
  EXPECT_EQ(listed, (std::vector<std::string>{"lowess_span_fraction", "lowess_min_span", "keep_tpose"}));
}

}  // namespace
