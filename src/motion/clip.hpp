#pragma once
// A motion clip: a skeleton and T frames of C channel values, as stored in the file.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/skeleton.hpp"

namespace mocapkf::motion {

// T × C, one frame per row (the order files store them), degrees and file length units.
using ChannelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class Format : std::uint8_t { Unknown, Bvh, AsfAmc };
std::string_view to_string(Format format);  // "bvh", "asf/amc"

struct Clip {
  Skeleton skeleton;
  ChannelMatrix values;
  double frame_time = 1.0 / 120.0;  // seconds
  Format format = Format::Unknown;
  std::string source;                 // file the clip was read from (for messages)
  std::vector<std::string> warnings;  // non-fatal oddities found while reading

  int frames() const { return static_cast<int>(values.rows()); }
  int channels() const { return static_cast<int>(values.cols()); }
  double fps() const { return frame_time > 0 ? 1.0 / frame_time : 0.0; }
  double duration_s() const { return frames() * frame_time; }
};

// A copy of the clip restricted to the listed frames (in that order).
Clip select_frames(const Clip& clip, const std::vector<int>& frames);

// A rest pose that a conversion put in front of the motion, and the frames that blend out of it.
struct InsertedPose {
  int tpose_frames = 0;  // 1 when frame 0 is an inserted rest (T-)pose
  int blend_frames = 0;  // frames after it that still converge from rest toward the motion
  int skipped() const { return tpose_frames + blend_frames; }
};

// The cgspeed CMU conversions (MB, DAZ, ASF-named) and retargets such as iClone's put a rest pose
// in as frame 0, then jump (MB) or blend over a few frames (DAZ: frames 1–4) into the motion.
// Frame 0 counts as inserted when far more of its moving rotation channels are within 0.5° of
// rest (0) than in the clip's typical frame (≥ 60 %, and 40 points above the median frame), and
// the clip leaves it at least 3× faster than its median frame-to-frame step. A clip that starts
// in a rest pose and holds it, or moves off it at its own pace, fails the second test and keeps
// every frame. The blend-in is the frames after it whose step to the next frame stays above
// twice the median (at most 0.5 s). docs/keyframes.md gives the data; docs/method.md, "What goes in".
InsertedPose detect_inserted_pose(const Clip& clip);
bool has_inserted_tpose(const Clip& clip);  // detect_inserted_pose(clip).tpose_frames > 0

}  // namespace mocapkf::motion
