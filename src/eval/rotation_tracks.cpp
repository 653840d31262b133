#include "eval/rotation_tracks.hpp"

#include <algorithm>
#include <cmath>

#include "motion/fast_trig.hpp"
#include "motion/target_clones.hpp"

namespace mocapkf::eval {

namespace {

// Half angles (degrees) up to this go through motion::sincos_degrees, well inside its stated range.
constexpr double kFastHalfAngleLimit = 1e5;

// The rotation about `axis` whose half angle has sine `s` and cosine `c`.
Eigen::Quaterniond axis_half_quaternion(motion::Axis axis, double s, double c) {
  Eigen::Quaterniond q(c, 0.0, 0.0, 0.0);
  q.vec()[static_cast<int>(axis)] = s;
  return q;
}

}  // namespace

std::vector<RotationTrack> rotation_tracks(const motion::Skeleton& skeleton, bool with_axes) {
  std::vector<RotationTrack> tracks;
  std::vector<RotationTrack> axes;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const motion::Joint& joint = skeleton.joints[j];
    const int rotations = joint.rotation_channel_count();
    if (rotations == 3 && joint.rotation_order.size() == 3) {
      RotationTrack s;
      s.joint = static_cast<int>(j);
      bool valid = true;
      for (std::size_t i = 0; i < 3 && valid; ++i) {
        const std::uint8_t index = joint.rotation_order[i];
        valid = index < joint.channels.size() && motion::is_rotation(joint.channels[index]);
        if (!valid) break;
        s.columns[i] = joint.first_channel + index;
        s.order.axes[i] = motion::axis_of(joint.channels[index]);
      }
      // Two equal neighbouring axes (X X Y) are no Euler order: such a joint stays per channel.
      if (valid && s.order.axes[0] != s.order.axes[1] && s.order.axes[1] != s.order.axes[2]) tracks.push_back(s);
    } else if (with_axes && (rotations == 1 || rotations == 2)) {
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        if (!motion::is_rotation(joint.channels[c])) continue;
        RotationTrack s;
        s.kind = RotationTrack::Kind::Axis;
        s.joint = static_cast<int>(j);
        s.columns[0] = joint.first_channel + static_cast<int>(c);
        s.axis = motion::axis_of(joint.channels[c]);
        axes.push_back(s);
      }
    }
  }
  tracks.insert(tracks.end(), axes.begin(), axes.end());
  int first = 0;
  for (RotationTrack& track : tracks) {
    track.first = first;
    first += track.size();
  }
  return tracks;
}

int track_components(const std::vector<RotationTrack>& tracks) {
  return tracks.empty() ? 0 : tracks.back().first + tracks.back().size();
}

std::vector<int> quaternion_columns(const std::vector<RotationTrack>& tracks, std::size_t joints) {
  std::vector<int> first(joints, -1);
  for (const RotationTrack& track : tracks)
    if (track.kind == RotationTrack::Kind::Quaternion && static_cast<std::size_t>(track.joint) < joints)
      first[static_cast<std::size_t>(track.joint)] = track.first;
  return first;
}

void track_rotation(const RotationTrack& track, const double* row, double* out) {
  if (track.kind == RotationTrack::Kind::Axis) {
    const double half = 0.5 * motion::deg_to_rad(row[track.columns[0]]);
    out[0] = std::cos(half);
    out[1] = std::sin(half);
    return;
  }
  Eigen::Vector3d radians;
  for (int i = 0; i < 3; ++i) radians[i] = motion::deg_to_rad(row[track.columns[static_cast<std::size_t>(i)]]);
  const Eigen::Quaterniond q = motion::euler_to_quaternion(radians, track.order);
  for (int i = 0; i < 4; ++i) out[i] = q.coeffs()[i];
}

MOCAPKF_AVX2_CLONES
motion::ChannelMatrix rotation_track_values(const std::vector<RotationTrack>& tracks,
                                            const motion::ChannelMatrix& values) {
  motion::ChannelMatrix out(values.rows(), track_components(tracks));
  // A frame's half angles of every track, then their sines and cosines in one branch-free loop
  // (motion::sincos_degrees, as FK takes them): libm's sincos, one call per angle, was most of
  // this function's time, which is a cubic analysis's fixed cost per frame.
  std::vector<int> columns;  // per half angle, its value column, track by track
  for (const RotationTrack& track : tracks)
    for (int i = 0; i < (track.kind == RotationTrack::Kind::Axis ? 1 : 3); ++i)
      columns.push_back(track.columns[static_cast<std::size_t>(i)]);
  const std::size_t angles = columns.size();
  std::vector<double> half(angles), sin(angles), cos(angles);
  for (Eigen::Index t = 0; t < values.rows(); ++t) {
    const double* values_row = values.row(t).data();
    double largest = 0.0;
    for (std::size_t i = 0; i < angles; ++i) {
      half[i] = 0.5 * values_row[columns[i]];
      largest = std::max(largest, std::abs(half[i]));
    }
    if (largest < kFastHalfAngleLimit) {
      for (std::size_t i = 0; i < angles; ++i) motion::sincos_degrees(half[i], sin[i], cos[i]);
    } else {  // beyond the fast reduction's range (or not finite): libm's
      for (std::size_t i = 0; i < angles; ++i) {
        const double radians = motion::deg_to_rad(half[i]);
        sin[i] = std::sin(radians);
        cos[i] = std::cos(radians);
      }
    }
    double* row = out.row(t).data();
    std::size_t angle = 0;
    for (const RotationTrack& track : tracks) {
      double* q = row + track.first;
      if (track.kind == RotationTrack::Kind::Axis) {
        q[0] = cos[angle];
        q[1] = sin[angle];
        ++angle;
      } else {
        const Eigen::Quaterniond r = axis_half_quaternion(track.order.axes[0], sin[angle], cos[angle]) *
                                     axis_half_quaternion(track.order.axes[1], sin[angle + 1], cos[angle + 1]) *
                                     axis_half_quaternion(track.order.axes[2], sin[angle + 2], cos[angle + 2]);
        for (int i = 0; i < 4; ++i) q[i] = r.coeffs()[i];
        angle += 3;
      }
      if (t == 0) continue;
      const double* previous = q - out.cols();
      double dot = 0.0;
      for (int i = 0; i < track.size(); ++i) dot += q[i] * previous[i];
      if (dot < 0.0)
        for (int i = 0; i < track.size(); ++i) q[i] = -q[i];
    }
  }
  return out;
}

}  // namespace mocapkf::eval
