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
  for (std::size_t i = 0; i < frames.size(); ++i)
    out.values.row(static_cast<Eigen::Index>(i)) = clip.values.row(frames[i]);
  return out;
}

InsertedPose detect_inserted_pose(const Clip& clip) {
  const int frames = clip.frames();
  if (frames < 4) return {};
  // Only rotation channels that move during the clip tell a rest pose from a real one (finger and
  // eye channels are zero throughout in many conversions). Ranges over frames 1…T−1, in one pass
  // along the rows (row major: a pass per column would stride through the clip once per channel).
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
  std::vector<Eigen::Index> moving;
  for (const Joint& j : clip.skeleton.joints)
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      const auto column = static_cast<std::size_t>(j.first_channel) + c;
      if (is_rotation(j.channels[c]) && hi[column] - lo[column] >= 1e-6)
        moving.push_back(static_cast<Eigen::Index>(column));
    }
  if (moving.size() < 3) return {};
  const double count = static_cast<double>(moving.size());

  // Per frame: the share of moving channels within 0.5° of rest (0), and the mean |step| to the
  // next frame. An inserted rest pose is much nearer rest than the clip's typical frame, and the
  // clip leaves it much faster than it moves anywhere else.
  constexpr double kNearRestDeg = 0.5;
  std::vector<double> share(static_cast<std::size_t>(frames)), step(static_cast<std::size_t>(frames - 1));
  for (int t = 0; t < frames; ++t) {
    const double* row = clip.values.row(t).data();
    const double* next = t + 1 < frames ? clip.values.row(t + 1).data() : nullptr;
    int rest = 0;
    double moved = 0.0;
    for (const Eigen::Index c : moving) {
      rest += std::abs(row[c]) < kNearRestDeg;
      if (next) moved += std::abs(next[c] - row[c]);
    }
    share[static_cast<std::size_t>(t)] = rest / count;
    if (next) step[static_cast<std::size_t>(t)] = moved / count;
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double typical_share = median(share);
  // At least 0.01° per frame, so a clip that hardly moves does not make every step "fast".
  const double typical_step = std::max(median(step), 0.01);
  // cgspeed MB leaves a few legs/arms at ±17°/±5° in its T-pose and DAZ's frame 0 is already a
  // few degrees into its blend (78–86 % at rest), so "all zero" would miss them.
  const bool rest_like = share[0] >= 0.6 && share[0] >= typical_share + 0.4;
  // A clip that really starts in a rest pose and holds it (or leaves it at its own pace) leaves
  // it slowly: no inserted pose.
  const bool leaves_fast = step[0] >= 3.0 * typical_step;
  if (!rest_like || !leaves_fast) return {};
  // The blend-in: frames reached while the pose still converges from rest, i.e. while the step to
  // the next frame stays above twice the typical one (DAZ: frames 1–4; MB jumps straight to the
  // motion: none). At most 0.5 s.
  const int longest = std::max(1, static_cast<int>(std::lround(0.5 * clip.fps())));
  int first = 1;
  while (first < frames - 2 && first <= longest && step[static_cast<std::size_t>(first)] > 2.0 * typical_step) ++first;
  if (first > longest) first = 1;  // never settled: not a blend, keep the frames
  return {1, first - 1};
}

bool has_inserted_tpose(const Clip& clip) { return detect_inserted_pose(clip).tpose_frames > 0; }

}  // namespace mocapkf::motion
