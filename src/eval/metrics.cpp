#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "eval/keys.hpp"
#include "eval/position_error.hpp"

namespace mocapkf::eval {

double paper_error(const motion::Clip& original, const motion::ChannelMatrix& reconstructed) {
  const motion::ChannelMatrix& values = original.values;
  if (reconstructed.rows() != values.rows() || reconstructed.cols() != values.cols())
    throw std::invalid_argument("paper_error: reconstruction is " + std::to_string(reconstructed.rows()) + " × " +
                                std::to_string(reconstructed.cols()) + ", the clip " + original.source + " is " +
                                std::to_string(values.rows()) + " × " + std::to_string(values.cols()));
  check_channel_columns(original);
  if (values.size() == 0) return 0.0;
  std::vector<bool> rotation(static_cast<std::size_t>(values.cols()), false);
  for (const motion::Joint& joint : original.skeleton.joints)
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      rotation[static_cast<std::size_t>(joint.first_channel) + c] = motion::is_rotation(joint.channels[c]);

  double sum = 0.0;
  for (Eigen::Index t = 0; t < values.rows(); ++t) {
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      double d = reconstructed(t, c) - values(t, c);
      if (rotation[static_cast<std::size_t>(c)]) d = wrap_degrees(d);
      sum += d * d;
    }
  }
  return sum / static_cast<double>(values.size());
}

Metrics measure(const motion::Clip& clip, const motion::ClipPositions& original_positions, const std::vector<int>& keys,
                Interpolation interpolation, double height) {
  const int frames = clip.frames();
  check_keys(keys, frames);
  const auto joints = static_cast<Eigen::Index>(clip.skeleton.joints.size());
  if (original_positions.rows() != frames || original_positions.cols() != 3 * joints)
    throw std::invalid_argument("measure: original positions are " + std::to_string(original_positions.rows()) + " × " +
                                std::to_string(original_positions.cols()) + ", expected " + std::to_string(frames) +
                                " × " + std::to_string(3 * joints) + " for " + clip.source);

  Metrics m;
  m.frames = frames;
  m.k = static_cast<int>(keys.size());
  m.ratio_pct = 100.0 * m.k / frames;

  const motion::ChannelMatrix rebuilt = reconstruct(clip, keys, interpolation);
  m.paper_error = paper_error(clip, rebuilt);
  m.paper_rmse = std::sqrt(m.paper_error);

  // A key frame is the stored frame up to whole turns, so its position error is zero: FK runs only
  // on the frames between keys, through one workspace.
  motion::ForwardKinematics fk(clip.skeleton);
  motion::FramePositions positions(3, joints);
  double sum = 0.0;
  double max = 0.0;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    for (int t = keys[i - 1] + 1; t < keys[i]; ++t) {
      fk.frame(rebuilt.row(t).data(), positions);
      const FrameError e = frame_position_error(positions, original_positions.row(t).data());
      sum += e.sum;
      max = std::max(max, e.max);
    }
  }
  m.pos_mean = joints > 0 ? sum / (static_cast<double>(frames) * static_cast<double>(joints)) : 0.0;
  m.pos_max = max;
  m.pos_mean_pct = length_to_pct(m.pos_mean, height);
  m.pos_max_pct = length_to_pct(m.pos_max, height);
  m.pos_mean_cm = length_to_cm(m.pos_mean, clip.skeleton);
  m.pos_max_cm = length_to_cm(m.pos_max, clip.skeleton);
  return m;
}

}  // namespace mocapkf::eval
