#pragma once
// Joint roles: which joint of a skeleton plays "left hip", "head top" ... for the nine distances.
// The names per naming scheme are data (roles.tsv, embedded); this module only matches them.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion/skeleton.hpp"

namespace mocapkf::features {

enum class Role : std::uint8_t {
  Hips,
  LeftUpLeg,
  LeftFoot,
  RightUpLeg,
  RightFoot,
  LeftArm,
  LeftHand,
  RightArm,
  RightHand,
  Head,
  HeadTop,
  Spine1
};
constexpr int kRoleCount = 12;

std::string_view to_string(Role role);                  // "LeftUpLeg"
std::optional<Role> parse_role(std::string_view name);  // exact spelling of to_string

struct RoleEntry {
  Role role;
  std::string scheme;  // e.g. "cmu_mb"
  std::string joint;   // joint name as the table spells it
};

struct RoleTable {
  std::vector<RoleEntry> entries;    // table order; earlier rows win within a role and scheme
  std::vector<std::string> schemes;  // in order of first appearance (ties go to the earlier)
};

// Parses the TSV (role, scheme, joint; '#' comments and blank lines ignored). Throws
// std::invalid_argument "<source>:<line>: <what>" for a malformed row or an unknown role.
RoleTable parse_role_table(std::string_view text, std::string_view source);
// The embedded src/features/roles.tsv, parsed once.
const RoleTable& default_role_table();

// A joint name reduced for matching: anything up to the last ':' dropped, lower case.
std::string normalise_joint_name(std::string_view name);

struct RoleBinding {
  std::array<int, kRoleCount> joints{};  // index into Skeleton::joints per role
  std::string scheme;                    // the scheme that named the most roles ("" if none)
  // "Role=joint" for each role no table name matched and that a stand-in joint fills.
  std::vector<std::string> approximated;

  int operator[](Role role) const { return joints[static_cast<std::size_t>(role)]; }
};

// Binds every role. The scheme naming the most roles wins (ties: table order). A role it does
// not name falls back to the nearest joint on the same chain:
//   Hips      → the root joint;
//   HeadTop   → an end site directly under Head (exact, not an approximation), else Head;
//   Head      → the nearest non-end-site ancestor of HeadTop, else the deepest joint under
//               Spine1 away from the arms, else Spine1;
//   Spine1    → the common ancestor of the two arms if it lies on the Hips–Head chain, else the
//               middle joint strictly between Hips and Head, else Head's parent;
//   UpLeg/Arm → two joints above the foot/hand (not above Hips/Spine1);
//   Foot/Hand → two joints below the upper leg/arm along the first child;
//   a limb with neither end named → both ends at its anchor (Hips for legs, Spine1 for arms).
// Throws std::invalid_argument for a skeleton with no joints.
RoleBinding bind_roles(const motion::Skeleton& skeleton, const RoleTable& table = default_role_table());

}  // namespace mocapkf::features
