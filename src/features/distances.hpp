#pragma once
// The paper's nine joint distances per frame (docs/method.md, step 1).
#include <array>
#include <utility>

#include <Eigen/Core>

#include "features/roles.hpp"
#include "motion/fk.hpp"

namespace mocapkf::features {

constexpr int kDistanceCount = 9;

// d1..d9 as role pairs: leg bends, feet apart, arm bends, bending down, head nod, arm swings.
const std::array<std::pair<Role, Role>, kDistanceCount>& distance_roles();

// 9 × T: row k is |p_a(t) − p_b(t)| / height for the k-th role pair. `positions` has 3 columns
// per skeleton joint (end sites included). Throws std::invalid_argument for a non-positive
// height or positions whose width does not match the binding's joints.
Eigen::MatrixXd joint_distances(const motion::ClipPositions& positions, const RoleBinding& binding, double height);

}  // namespace mocapkf::features
