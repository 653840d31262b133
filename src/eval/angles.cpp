#include "eval/angles.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mocapkf::eval {

void check_channel_columns(const motion::Clip& clip) {
  if (clip.skeleton.channel_count() != clip.channels())
    throw std::invalid_argument("clip " + clip.source + ": the skeleton declares " +
                                std::to_string(clip.skeleton.channel_count()) + " channels but frames hold " +
                                std::to_string(clip.channels()) + " values");
}

motion::ChannelMatrix unwrap_rotation_channels(const motion::Clip& clip) {
  check_channel_columns(clip);
  motion::ChannelMatrix out = clip.values;
  std::vector<int> rotation_columns;
  for (const motion::Joint& joint : clip.skeleton.joints)
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (motion::is_rotation(joint.channels[c])) rotation_columns.push_back(joint.first_channel + static_cast<int>(c));

  // The offset (whole turns) is accumulated from the stored values, so it stays an exact multiple
  // of 360 and rounding never drifts along a long clip.
  // Every column at once, positions masked out, so the loop runs straight through a row and
  // vectorises (3 in 96 CMU channels are positions).
  const std::size_t columns = static_cast<std::size_t>(out.cols());
  std::vector<double> is_rotation(columns, 0.0);
  for (int c : rotation_columns) is_rotation[static_cast<std::size_t>(c)] = 1.0;
  std::vector<double> turns(columns, 0.0);
  const double* __restrict mask = is_rotation.data();
  double* __restrict turn = turns.data();
  for (Eigen::Index t = 1; t < out.rows(); ++t) {
    const double* __restrict previous = clip.values.data() + static_cast<std::size_t>(t - 1) * columns;
    const double* __restrict current = previous + columns;
    double* __restrict unwrapped = out.data() + static_cast<std::size_t>(t) * columns;
    for (std::size_t c = 0; c < columns; ++c) {
      const double step = current[c] - previous[c];
      turn[c] += mask[c] * (wrap_degrees(step) - step);
      unwrapped[c] = current[c] + turn[c];
    }
  }
  return out;
}

}  // namespace mocapkf::eval
