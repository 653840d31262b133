#pragma once
// Synthetic motion that looks like a mocap library: new clips made from real ones by time
// warping, blending, re-offsetting and small noise, with CMU-like clip lengths.
#include <cstdint>
#include <vector>

#include "motion/clip.hpp"

namespace mocapkf::synth {

struct ClipRecipe {
  int frames = 0;
  std::uint64_t seed = 0;
};

// Clip lengths drawn like CMU's: log-normal (median ≈ 1,270 frames, σ = 0.75 in log space, so
// a long tail of several thousand), clamped to [min_frames, max_frames]; when frames_total > 0
// every length is rescaled so they sum to about frames_total. Deterministic for a seed.
std::vector<ClipRecipe> plan_library(int clips, std::int64_t frames_total, std::uint64_t seed,
                                     int min_frames = 200, int max_frames = 12000);

// A new clip of `frames` frames from `sources` (all sharing one skeleton; inserted T-poses
// removed beforehand): a warped replay of one source (speed 0.7–1.4× with a slow sinusoidal
// wobble, played back and forth so it can be longer than the source), blended with a second
// (weight up to 0.3), with a root offset and ~0.05° of noise. Frame 0 is a T-pose like the
// cgspeed conversions' when `insert_tpose`. Throws std::invalid_argument for no sources or
// mismatched skeletons.
motion::Clip synthesize_clip(const std::vector<motion::Clip>& sources, const ClipRecipe& recipe, bool insert_tpose);

}  // namespace mocapkf::synth
