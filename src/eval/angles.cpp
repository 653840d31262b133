#include "eval/angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mocapkf::eval {

Eigen::Vector3d quaternion_to_euler_fast(const double* xyzw, motion::EulerOrder order) {
  // Normalised again and the rotation matrix's entries by Eigen's toRotationMatrix formulas, as
  // motion::quaternion_to_euler does (the middle angle's asin or acos is ill-conditioned near
  // ±1, so those bits matter), then matrix_to_euler's steps.
  const Eigen::Vector4d unit = Eigen::Map<const Eigen::Vector4d>(xyzw).normalized();
  const double x = unit[0], y = unit[1], z = unit[2], w = unit[3];
  const double tx = 2.0 * x, ty = 2.0 * y, tz = 2.0 * z;
  const double twx = tx * w, twy = ty * w, twz = tz * w;
  const double txx = tx * x, txy = ty * x, txz = tz * x;
  const double tyy = ty * y, tyz = tz * y, tzz = tz * z;
  const double m[3][3] = {{1.0 - (tyy + tzz), txy - twz, txz + twy},
                          {txy + twz, 1.0 - (txx + tzz), tyz - twx},
                          {txz - twy, tyz + twx, 1.0 - (txx + tyy)}};
  const int i = static_cast<int>(order.axes[0]);
  const int j = static_cast<int>(order.axes[1]);
  const int k2 = static_cast<int>(order.axes[2]);
  const double e = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;  // the parity of (i, j, k)
  Eigen::Vector3d out;
  if (k2 != i) {
    const int k = k2;
    const double sb = std::clamp(e * m[i][k], -1.0, 1.0);
    out[1] = std::asin(sb);
    if (std::abs(sb) < 1.0 - 1e-12) {
      out[0] = atan2_fast(-e * m[j][k], m[k][k]);
      out[2] = atan2_fast(-e * m[i][j], m[i][i]);
    } else {
      out[0] = atan2_fast(e * m[k][j], m[j][j]);
      out[2] = 0.0;
    }
  } else {
    const int k = 3 - i - j;
    const double cb = std::clamp(m[i][i], -1.0, 1.0);
    out[1] = std::acos(cb);
    if (std::abs(cb) < 1.0 - 1e-12) {
      out[0] = atan2_fast(m[j][i], -e * m[k][i]);
      out[2] = atan2_fast(m[i][j], e * m[i][k]);
    } else {
      out[0] = atan2_fast(e * m[k][j], m[j][j]);
      out[2] = 0.0;
    }
  }
  return out;
}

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
