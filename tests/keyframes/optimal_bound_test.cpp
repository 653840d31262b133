// 'optimal' is the bound it is labelled: no method finds K keys of lower eq. 2 error, on the
// real clips of tests/data at several K, and a stretch longer than any fixed longest segment
// (which once cut the optimum off) gets one segment.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "analysis/analyse.hpp"
#include "eval/metrics.hpp"
#include "features/curve.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"
#include "keyframes/methods.hpp"
#include "motion/fk.hpp"
#include "support/eval_clips.hpp"
#include "support/prepared_clip.hpp"

using namespace mocapkf;
using mocapkf::testing::clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

// A clip and everything every method needs (amplitude and saliency read the feature curve).
struct Prepared : mocapkf::testing::PreparedClip {
  explicit Prepared(motion::Clip c) : PreparedClip(std::move(c), true) {}
  double eq2(const std::vector<int>& keys) const { return measure(keys).paper_error; }
};

keyframes::Params with_k(int k, int max_segment = 0) {
  keyframes::Params params;
  params.k = k;
  params.of<keyframes::Optimal>().max_segment = max_segment;
  return params;
}

Prepared real(const std::string& relative) {
  const std::string path = std::string(MOCAPKF_TEST_DATA) + "/" + relative;
  if (relative.ends_with(".amc")) return Prepared(io::load_clip(path));
  int first = 0;
  return Prepared(analysis::analysed_frames(io::read_bvh(path), false, first));
}

}  // namespace

TEST(OptimalBound, NoMethodBeatsItOnEq2OverTheRealClips) {
  for (const char* file : {"cmu_mb/05_06.bvh", "cmu_daz/09_06.bvh", "cmu_daz/02_03.bvh", "cmu_asfnames/16_01.bvh",
                           "cmu_asfamc/09_06-run.amc", "other/bandai2_run_normal_001.bvh"}) {
    const Prepared p = real(file);
    const int frames = p.clip.frames();
    const int amplitude_k = static_cast<int>(keyframes::select("amplitude", p.input(), {}).size());
    ASSERT_GE(amplitude_k, 3) << file;
    // Every method at amplitude's K, half and twice it; the budgets at the K they choose.
    std::vector<std::pair<std::string, int>> runs;
    for (const keyframes::MethodInfo& info : keyframes::method_infos()) {
      const std::string id(info.id);
      if (id == "optimal") continue;
      if (info.k == keyframes::KUse::None) {
        if (id == "budget-exact" && frames > 600) continue;  // O(T²) segment checks: short clips only
        runs.emplace_back(id, 0);
        continue;
      }
      for (int k : {amplitude_k, std::max(3, amplitude_k / 2), std::min(frames, 2 * amplitude_k)})
        runs.emplace_back(id, k);
    }
    for (const auto& [id, k] : runs) {
      const std::vector<int> keys = keyframes::select(id, p.input(), k > 0 ? with_k(k) : keyframes::Params{});
      const int count = static_cast<int>(keys.size());
      if (count < 3 || count >= frames) continue;
      const std::vector<int> best = keyframes::select("optimal", p.input(), with_k(count));
      ASSERT_EQ(static_cast<int>(best.size()), count);
      const double method = p.eq2(keys), optimal = p.eq2(best);
      EXPECT_LE(optimal, method * (1 + 1e-9) + 1e-15) << file << " " << id << " K " << count;
    }
  }
}

// 150 frames of straight motion, then 50 of random turns: with 13 keys the optimum bridges the
// straight part with one segment of 150 frames, longer than max(4 T / K, 64) = 64, the fixed
// longest segment the DP used to consider.
TEST(OptimalBound, ALongStraightStretchGetsOneSegment) {
  const int frames = 200;
  motion::ChannelMatrix v(frames, 3);
  unsigned state = 7;
  auto noise = [&state] {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 16) % 1000) / 1000.0 - 0.5;
  };
  for (int t = 0; t < frames; ++t) {
    const bool straight = t <= 150;
    v(t, 0) = 0.5 * t;                                     // Xposition: uniform motion throughout
    v(t, 1) = straight ? 0.2 * t : 30.0 + 40.0 * noise();  // Zrotation
    v(t, 2) = straight ? -0.1 * t : 20.0 * noise();        // Xrotation
  }
  const Prepared p(clip(
      {joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Zrotation, CK::Xrotation}), joint("tip", 0, {0, 10, 0}, {})}, v,
      1.0));
  const int k = 13;
  const std::vector<int> keys = keyframes::select("optimal", p.input(), with_k(k));
  const std::vector<int> unlimited = keyframes::select("optimal", p.input(), with_k(k, frames - 1));
  const std::vector<int> old_limit = keyframes::select("optimal", p.input(), with_k(k, 64));
  ASSERT_EQ(keys.size(), static_cast<std::size_t>(k));
  EXPECT_EQ(keys[0], 0);
  EXPECT_EQ(keys[1], 150);  // the straight part costs nothing as one segment
  EXPECT_NEAR(p.eq2(keys), p.eq2(unlimited), 1e-12 * p.eq2(unlimited));
  EXPECT_LT(p.eq2(keys), 0.95 * p.eq2(old_limit));  // the old limit spent two keys on the straight part
  const std::vector<int> near = keyframes::select("nearopt", p.input(), with_k(k));
  EXPECT_LE(p.eq2(keys), p.eq2(near) * (1 + 1e-9));
}
