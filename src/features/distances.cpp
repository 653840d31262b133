#include "features/distances.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mocapkf::features {

const std::array<std::pair<Role, Role>, kDistanceCount>& distance_roles() {
  static const std::array<std::pair<Role, Role>, kDistanceCount> pairs{{
      {Role::LeftUpLeg, Role::LeftFoot},    // d1 left leg bending
      {Role::RightUpLeg, Role::RightFoot},  // d2 right leg bending
      {Role::LeftFoot, Role::RightFoot},    // d3 feet apart
      {Role::LeftArm, Role::LeftHand},      // d4 left arm bending
      {Role::RightArm, Role::RightHand},    // d5 right arm bending
      {Role::Head, Role::Hips},             // d6 bending down
      {Role::HeadTop, Role::Spine1},        // d7 head nod/shake
      {Role::LeftHand, Role::LeftUpLeg},    // d8 left arm swing
      {Role::RightHand, Role::RightUpLeg},  // d9 right arm swing
  }};
  return pairs;
}

Eigen::MatrixXd joint_distances(const motion::ClipPositions& positions, const RoleBinding& binding, double height) {
  if (!(height > 0.0)) throw std::invalid_argument("skeleton height must be positive, got " + std::to_string(height));
  const Eigen::Index frames = positions.rows();
  Eigen::Index columns[kDistanceCount][2];
  for (int k = 0; k < kDistanceCount; ++k) {
    const auto [a, b] = distance_roles()[static_cast<std::size_t>(k)];
    columns[k][0] = 3 * static_cast<Eigen::Index>(binding[a]);
    columns[k][1] = 3 * static_cast<Eigen::Index>(binding[b]);
    for (Eigen::Index c : columns[k])
      if (c < 0 || c + 3 > positions.cols())
        throw std::invalid_argument("joint positions have " + std::to_string(positions.cols()) +
                                    " columns; role binding needs column " + std::to_string(c + 2));
  }
  Eigen::MatrixXd d(kDistanceCount, frames);
  const double inverse_height = 1.0 / height;
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double* row = positions.row(t).data();
    for (int k = 0; k < kDistanceCount; ++k) {
      const double* p = row + columns[k][0];
      const double* q = row + columns[k][1];
      const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
      d(k, t) = std::sqrt(dx * dx + dy * dy + dz * dz) * inverse_height;
    }
  }
  return d;
}

}  // namespace mocapkf::features
