#pragma once
// What a motion file may declare, so that no input costs unbounded time or memory. The defaults
// hold every real library we know of with a wide margin (CMU: at most 38 joints, 62 channels,
// 24 MB per file; docs/reliability.md has the measurements) and keep one clip's peak memory
// under 300 MB; the CLI raises them (--max-file-mb, --max-joints, ...) for unusual libraries.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mocapkf::io {

struct ReadLimits {
  std::uint64_t max_file_bytes = std::uint64_t{64} << 20;  // a larger file is refused before it is read
  int max_joints = 1000;                                   // joints including end sites (BVH) / bones (ASF)
  int max_channels = 3000;                                 // columns of the motion matrix
  std::size_t max_name_bytes = 256;                        // one joint or bone name
  // Frames × joints (the FK positions of the whole clip, 24 bytes each): 8 M is 192 MB.
  std::int64_t max_joint_frames = std::int64_t{8} << 20;
};

// Frame times outside [kMinFrameTime, kMaxFrameTime] seconds are refused by the readers: every
// time-based parameter (Gaussian scales, merge gaps) becomes a frame count through them, and
// 1e-12 s frames would turn 0.1 s into 1e11 frames. 10 kHz is five times the fastest optical
// capture; a frame every 1000 s is a slide show.
inline constexpr double kMinFrameTime = 1e-4;
inline constexpr double kMaxFrameTime = 1000.0;

// Throws ParseError(TooLarge) naming `file_name` and the limit when frames × joints exceeds
// limits.max_joint_frames: a clip of few channels and many End Sites is small on disk but costs
// 24 bytes per joint and frame once its positions are computed.
void check_joint_frames(std::size_t joints, std::int64_t frames, const ReadLimits& limits, std::string_view file_name);

}  // namespace mocapkf::io
