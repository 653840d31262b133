#include "eval/rotation_tracks.hpp"

#include <cmath>

namespace mocapkf::eval {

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

motion::ChannelMatrix rotation_track_values(const std::vector<RotationTrack>& tracks,
                                            const motion::ChannelMatrix& values) {
  motion::ChannelMatrix out(values.rows(), track_components(tracks));
  for (Eigen::Index t = 0; t < values.rows(); ++t) {
    double* row = out.row(t).data();
    for (const RotationTrack& track : tracks) {
      double* q = row + track.first;
      track_rotation(track, values.row(t).data(), q);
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
