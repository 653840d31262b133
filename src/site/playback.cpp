#include "site/playback.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/analyse.hpp"
#include "eval/reconstruct.hpp"
#include "io/load.hpp"
#include "motion/fk.hpp"

namespace mocapkf::site {

namespace {

// Positions of `values`' rows t = 0, step, 2·step, ... in the assets' units (height / 1000, the
// horizontal origin at the first frame's root), appended to `out`.
void sample_positions(const motion::Skeleton& skeleton, const motion::ChannelMatrix& values, int step, double unit,
                      double ox, double oz, std::vector<std::int16_t>& out) {
  motion::ForwardKinematics fk(skeleton);
  motion::FramePositions p(3, static_cast<Eigen::Index>(skeleton.joints.size()));
  auto q = [](double v) { return static_cast<std::int16_t>(std::clamp(std::round(v), -32767.0, 32767.0)); };
  for (Eigen::Index t = 0; t < values.rows(); t += step) {
    fk.frame(values.row(t).data(), p);
    for (Eigen::Index j = 0; j < p.cols(); ++j) {
      out.push_back(q((p(0, j) - ox) / unit));
      out.push_back(q(p(1, j) / unit));
      out.push_back(q((p(2, j) - oz) / unit));
    }
  }
}

}  // namespace

std::string playback_js(const ClipPage& page, double max_fps, const report::Camera& camera) {
  using nlohmann::json;
  const db::ClipDetail& d = page.detail;
  io::LoadOptions load;
  if (!page.asf.empty()) load.asf = page.asf;
  const motion::Clip file = io::load_clip(page.source, load);
  int first_frame = 0;
  const motion::Clip clip = analysis::analysed_frames(file, d.first_frame == 0, first_frame);
  if (first_frame != d.first_frame || clip.frames() != d.analysed_frames)
    throw std::runtime_error(page.source.string() + ": has " + std::to_string(clip.frames()) +
                             " frames to analyse, the index has " + std::to_string(d.analysed_frames));
  const double fps = clip.fps() > 0 ? clip.fps() : 1.0;
  const int step = std::max(1, static_cast<int>(std::ceil(fps / std::max(1.0, max_fps) - 1e-9)));
  const double height = motion::skeleton_height(clip.skeleton);
  const double unit = height > 0 ? height / analysis::kPoseUnitsPerHeight : 1.0;
  motion::FramePositions root(3, static_cast<Eigen::Index>(clip.skeleton.joints.size()));
  motion::ForwardKinematics(clip.skeleton).frame(clip.values.row(0).data(), root);
  const double ox = root(0, 0), oz = root(2, 0);

  json play;
  play["slug"] = page.slug;
  play["fps"] = fps / step;
  play["step"] = step;
  play["first_frame"] = first_frame;
  play["frames"] = (clip.frames() + step - 1) / step;
  play["units_per_height"] = analysis::kPoseUnitsPerHeight;
  play["cm_per_height"] = page.cm_per_unit > 0 ? page.cm_per_unit * height : 0.0;
  play["parents"] = report::parents_of(clip.skeleton);
  play["camera"] = {camera.ax, camera.az};
  std::vector<std::int16_t> positions;
  sample_positions(clip.skeleton, clip.values, step, unit, ox, oz, positions);
  play["original"] = analysis::encode_int16(positions);
  json rebuilt = json::object(), keys = json::object();
  for (const db::MethodStats& m : d.clip.methods) {
    eval::Interpolation interp = eval::Interpolation::Linear;
    if (m.params.is_object() && m.params.contains("interp") && m.params["interp"].is_string())
      eval::parse_interpolation(m.params["interp"].get<std::string>(), interp);
    positions.clear();
    sample_positions(clip.skeleton, eval::reconstruct(clip, m.frames, interp), step, unit, ox, oz, positions);
    rebuilt[m.method] = analysis::encode_int16(positions);
    keys[m.method] = m.frames;
  }
  play["rebuilt"] = rebuilt;
  play["keys"] = keys;  // analysed frames; sample i shows analysed frame i·step
  return "window.MKF_PLAY = " + play.dump() + ";\n";
}

}  // namespace mocapkf::site
