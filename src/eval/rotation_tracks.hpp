#pragma once
// A joint's rotation channels as the curve slerp and cubic rebuild them on: one quaternion for a
// joint with three rotation channels about a valid Euler order, and (cubic only) one single-axis
// rotation per channel for a joint with one or two (ASF bones such as rradius or rfoot). Every
// other channel (positions, a joint whose axes are no Euler order) is a curve of its own values.
#include <array>
#include <cstdint>
#include <vector>

#include "motion/clip.hpp"
#include "motion/rotation.hpp"

namespace mocapkf::eval {

struct RotationTrack {
  enum class Kind : std::uint8_t { Quaternion, Axis };
  Kind kind = Kind::Quaternion;
  int joint = 0;
  std::array<int, 3> columns{};         // value columns: Quaternion, the three in rotation_order; Axis, columns[0]
  motion::EulerOrder order;             // Quaternion: the axes of columns[0..2]
  motion::Axis axis = motion::Axis::X;  // Axis: the channel's axis
  int first = 0;                        // its first column in the track values (rotation_track_values)
  // Quaternion: (x, y, z, w), Eigen's and glTF's order; Axis: (cos θ/2, sin θ/2), the w and axis
  // components of that rotation's quaternion.
  int size() const { return kind == Kind::Quaternion ? 4 : 2; }
};

// The skeleton's quaternion tracks, then (with_axes) the single-axis ones, in joint order within each.
std::vector<RotationTrack> rotation_tracks(const motion::Skeleton& skeleton, bool with_axes);
int track_components(const std::vector<RotationTrack>& tracks);

// T × track_components: every frame's rotations from the (unwrapped) values, each frame's on the
// previous frame's side of the sphere, so every column is continuous in time.
motion::ChannelMatrix rotation_track_values(const std::vector<RotationTrack>& tracks,
                                            const motion::ChannelMatrix& values);

// Per joint of `joints`, the first column of its Quaternion track in the track values, or −1:
// what motion::ForwardKinematics takes to run FK from those quaternions.
std::vector<int> quaternion_columns(const std::vector<RotationTrack>& tracks, std::size_t joints);

// Track `track`'s rotation at one row of values, as its components (size() of them into out).
void track_rotation(const RotationTrack& track, const double* row, double* out);

}  // namespace mocapkf::eval
