#pragma once
// The joint names a written BVH carries. A BVH name is one word (Blender splits at spaces), so
// spaces, control characters and braces become '_'; two joints that then share a name (`Left Arm`
// and `Left_Arm`) would make a file no reader accepts, so the later ones get a numeric suffix.
#include <string>
#include <vector>

#include "motion/skeleton.hpp"

namespace mocapkf::io {

// The written name of every joint, by joint index ("" for End Sites, which have none). Unique and
// deterministic: joints whose name is already a valid, unused BVH word keep it; the others, in
// joint order, get the name with '_' for the characters a BVH word cannot hold ("joint<index>"
// when empty), then "_2", "_3", ... until unused.
std::vector<std::string> bvh_joint_names(const motion::Skeleton& skeleton);

// A joint whose written name differs from its own.
struct RenamedJoint {
  int joint = 0;
  std::string name;     // as in the clip
  std::string written;  // as in the written BVH
};

// Every joint bvh_joint_names() renames, in joint order.
std::vector<RenamedJoint> bvh_renamed_joints(const motion::Skeleton& skeleton);

}  // namespace mocapkf::io
