#include "motion/clip.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mocapkf::motion {

std::string_view to_string(Format format) {
  switch (format) {
    case Format::Bvh: return "bvh";
    case Format::AsfAmc: return "asf/amc";
    case Format::Unknown: break;
  }
  return "unknown";
}

Clip select_frames(const Clip& clip, const std::vector<int>& frames) {
  Clip out;
  out.skeleton = clip.skeleton;
  out.frame_time = clip.frame_time;
  out.format = clip.format;
  out.source = clip.source;
  out.values.resize(static_cast<Eigen::Index>(frames.size()), clip.values.cols());
  for (std::size_t i = 0; i < frames.size(); ++i) out.values.row(static_cast<Eigen::Index>(i)) = clip.values.row(frames[i]);
  return out;
}

bool has_inserted_tpose(const Clip& clip) {
  const int frames = clip.frames();
  if (frames < 3) return false;
  // Only rotation channels that move during the clip tell a rest pose from a real one (finger and
  // eye channels are zero throughout in many conversions).
  // The range of every channel over frames 1…T−1, in one pass along the rows (the values are row
  // major: a pass per column would stride through the whole clip once per channel).
  const Eigen::Index columns = clip.values.cols();
  std::vector<double> lo(clip.values.row(1).begin(), clip.values.row(1).end());
  std::vector<double> hi = lo;
  for (int t = 2; t < frames; ++t) {
    const double* row = clip.values.row(t).data();
    for (Eigen::Index c = 0; c < columns; ++c) {
      lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], row[c]);
      hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], row[c]);
    }
  }
  int moving = 0;
  int rest0 = 0;  // moving channels near zero in frame 0
  int rest1 = 0;  // ... and in frame 1
  constexpr double kNearZeroDeg = 0.5;
  for (const Joint& j : clip.skeleton.joints) {
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      if (!is_rotation(j.channels[c])) continue;
      const auto column = static_cast<std::size_t>(j.first_channel) + c;
      if (hi[column] - lo[column] < 1e-6) continue;
      ++moving;
      rest0 += std::abs(clip.values(0, static_cast<Eigen::Index>(column))) < kNearZeroDeg;
      rest1 += std::abs(clip.values(1, static_cast<Eigen::Index>(column))) < kNearZeroDeg;
    }
  }
  // cgspeed MB conversions leave a few legs/arms at ±17°/±5° in their T-pose, so "all zero" would
  // miss them; 85% of the moving channels at rest, while frame 1 is a real pose, does not.
  if (moving < 3) return false;
  return rest0 >= 0.85 * moving && rest1 < 0.5 * moving;
}

}  // namespace mocapkf::motion
