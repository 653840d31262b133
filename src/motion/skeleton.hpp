#pragma once
// A skeleton as motion files describe it: joints in file (depth-first) order, parents before
// children, each with a rest offset and the channels it animates, in file order.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "motion/rotation.hpp"

namespace mocapkf::motion {

enum class ChannelKind : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

constexpr bool is_rotation(ChannelKind c) { return c >= ChannelKind::Xrotation; }
constexpr Axis axis_of(ChannelKind c) { return static_cast<Axis>(static_cast<int>(c) % 3); }
std::string_view to_string(ChannelKind c);                             // "Xposition"
std::optional<ChannelKind> parse_channel_kind(std::string_view name);  // BVH spelling

struct Joint {
  std::string name;
  int parent = -1;  // index into Skeleton::joints; -1 for the root
  // Rest translation from the parent joint, in the parent's frame. A position channel replaces
  // the matching component (the BVH convention that Blender and the Bandai-Namco data follow).
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<ChannelKind> channels;  // file order
  int first_channel = 0;              // column of channels[0] in Clip::values
  // Order in which the rotation channels compose, as indices into `channels`: local rotation =
  // R(channels[rotation_order[0]]) · R(channels[rotation_order[1]]) · ... BVH: file order.
  // ASF: the bone's rotation order, whatever order the AMC lists the values in.
  std::vector<std::uint8_t> rotation_order;
  // ASF bone axis C: local rotation = C · R · C⁻¹ (identity for BVH).
  Eigen::Quaterniond axis = Eigen::Quaterniond::Identity();
  bool end_site = false;  // a leaf tip with no channels (BVH End Site, ASF bone end)

  int rotation_channel_count() const;
  int position_channel_count() const;
};

enum class LengthUnit : std::uint8_t { Unknown, Centimetre, Metre, Inch, AsfInchOver045 };

struct Skeleton {
  std::vector<Joint> joints;  // parents before children; includes end sites
  LengthUnit unit = LengthUnit::Unknown;
  double unit_to_cm = 0.0;  // file length unit in cm, 0 when unknown

  int channel_count() const;
  int joint_count() const;  // joints that are not end sites
  int end_site_count() const;
  // Index of the joint (or end site) of that exact name, or -1.
  int find(std::string_view name) const;
  std::vector<int> children(int joint) const;
  // Recomputes first_channel of every joint from the channel lists, in joint order.
  void assign_channel_columns();
};

std::string_view to_string(LengthUnit unit);

}  // namespace mocapkf::motion
