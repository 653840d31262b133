#pragma once
// Writing a whole synthetic library in parallel (see synth/synth.hpp for one clip).
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "motion/clip.hpp"

namespace mocapkf::batch {

struct SynthOptions {
  int clips = 100;
  std::int64_t frames_total = 0;  // 0: lengths as drawn (≈ 1,680 frames per clip on average)
  std::uint64_t seed = 1;
  int threads = 0;                // 0: all cores
  int decimals = 4;               // digits after the point in the BVH, as in the CMU files
  bool insert_tpose = true;       // frame 0 a T-pose, as in the cgspeed CMU conversions
};

struct SynthSummary {
  int clips = 0;
  std::int64_t frames = 0;
  std::int64_t bytes = 0;
  double seconds = 0.0;
};

// Writes clip i as `out/<subject>/<name>.bvh` where names[i] is a CMU-style trial name "NN_MM"
// (subject = the part before '_'); names must hold at least options.clips entries. `progress`
// (optional) gets the number of clips written so far, from worker threads, serialised.
SynthSummary write_synthetic_library(const std::filesystem::path& out, const std::vector<motion::Clip>& sources,
                                     const std::vector<std::string>& names, const SynthOptions& options,
                                     const std::function<void(int done, int total)>& progress = {});

// CMU-like trial names for n clips: subjects 01.., trials 01..; `known` (e.g. the CMU index's
// trial list) is used first, in order, so descriptions and motion types apply.
std::vector<std::string> synthetic_trial_names(int n, const std::vector<std::string>& known);

}  // namespace mocapkf::batch
