#pragma once
// The bodies of the fuzz targets, shared with the normal suite, which replays every crasher
// ever found through them (tests/io/fuzz_crashers_test.cpp). Read limits are small, so the
// fuzzer explores instead of allocating. A reader or the analysis may fail only with the
// exceptions they document (runtime_error: ParseError and refused clips; invalid_argument:
// a selector refusing its input); anything else — a crash, a sanitizer report, bad_alloc,
// out_of_range — escapes and is a finding.
#include <stdexcept>
#include <string_view>

#include "analysis/analyse.hpp"
#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/limits.hpp"
#include "keyframes/selector.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::fuzz {

inline io::ReadLimits limits() {
  io::ReadLimits l;
  l.max_file_bytes = 1 << 20;
  l.max_joints = 200;
  l.max_channels = 600;
  l.max_joint_frames = 1 << 18;
  return l;
}

inline void run_fk(const motion::Clip& clip) {
  motion::ClipPositions positions;
  motion::ForwardKinematics(clip.skeleton).clip(clip.values, positions);
}

template <typename F>
void expect_only_clean_failures(F&& f) {
  try {
    f();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
}

// The BVH reader, then FK of whatever it accepted.
inline void bvh(std::string_view text) {
  expect_only_clean_failures([&] { run_fk(io::parse_bvh(text, "fuzz.bvh", limits())); });
}

// The ASF reader, then FK of its rest pose (one zero frame).
inline void asf(std::string_view text) {
  expect_only_clean_failures([&] {
    motion::Clip clip;
    clip.skeleton = io::parse_asf(text, "fuzz.asf", limits());
    clip.values = motion::ChannelMatrix::Zero(1, clip.skeleton.channel_count());
    run_fk(clip);
  });
}

// The AMC reader against a fixed skeleton, then FK of the frames it accepted.
inline void amc(std::string_view text, const motion::Skeleton& skeleton) {
  expect_only_clean_failures([&] { run_fk(io::parse_amc(text, "fuzz.amc", skeleton, limits())); });
}

// The whole per-clip analysis of `mocapkf index` — features, every selector, reconstruction,
// metrics — on small clips that parse: every code path on odd data, not throughput.
inline void analysis(std::string_view text) {
  expect_only_clean_failures([&] {
    const motion::Clip clip = io::parse_bvh(text, "fuzz.bvh", limits());
    if (clip.frames() > 400 || clip.skeleton.joints.size() > 80) return;
    analysis::AnalysisOptions options;
    options.methods = keyframes::selector_names();
    options.params.budget = 2.0;
    analysis::analyse_clip(clip, options);
  });
}

}  // namespace mocapkf::fuzz
