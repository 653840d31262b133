#include "eval/angles.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mocapkf::eval {

double wrap_degrees(double degrees) { return degrees - 360.0 * std::ceil((degrees - 180.0) / 360.0); }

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
  std::vector<double> turns(rotation_columns.size(), 0.0);
  for (Eigen::Index t = 1; t < out.rows(); ++t) {
    for (std::size_t i = 0; i < rotation_columns.size(); ++i) {
      const Eigen::Index c = rotation_columns[i];
      const double step = clip.values(t, c) - clip.values(t - 1, c);
      turns[i] += wrap_degrees(step) - step;
      out(t, c) = clip.values(t, c) + turns[i];
    }
  }
  return out;
}

}  // namespace mocapkf::eval
