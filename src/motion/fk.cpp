#include "motion/fk.hpp"

#include "motion/fast_trig.hpp"

namespace mocapkf::motion {

namespace {

// r ← r · R_axis(angle), touching only the two columns the rotation mixes (12 flops instead of a
// 3 × 3 product): the heart of FK's speed.
inline void rotate_columns(Eigen::Matrix3d& r, Axis axis, double degrees) {
  double s, c;
  sincos_degrees(degrees, s, c);
  const int i = (static_cast<int>(axis) + 1) % 3;  // X mixes columns Y, Z; Y mixes Z, X; Z mixes X, Y
  const int j = (static_cast<int>(axis) + 2) % 3;
  const Eigen::Vector3d a = r.col(i);
  const Eigen::Vector3d b = r.col(j);
  r.col(i) = c * a + s * b;
  r.col(j) = c * b - s * a;
}

bool has_bone_axis(const Joint& joint) {
  return !joint.axis.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs(), 1e-15);
}

}  // namespace

Eigen::Matrix3d local_rotation(const Joint& joint, const double* frame_values) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (std::uint8_t index : joint.rotation_order)
    rotate_columns(r, axis_of(joint.channels[index]), frame_values[joint.first_channel + index]);
  if (has_bone_axis(joint)) {
    const Eigen::Matrix3d c = joint.axis.toRotationMatrix();
    r = c * r * c.transpose();
  }
  return r;
}

Eigen::Quaterniond local_quaternion(const Joint& joint, const double* frame_values) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::uint8_t index : joint.rotation_order) {
    const double degrees = frame_values[joint.first_channel + index];
    q = q * axis_quaternion(axis_of(joint.channels[index]), deg_to_rad(degrees));
  }
  return joint.axis * q * joint.axis.conjugate();
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton)
    : skeleton_(&skeleton), plan_(skeleton.joints.size()), global_(skeleton.joints.size(), Eigen::Matrix3d::Identity()) {
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    JointPlan& p = plan_[j];
    p.parent = joint.parent;
    p.offset = joint.offset;
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (!is_rotation(joint.channels[c]))
        p.position_column[static_cast<int>(axis_of(joint.channels[c]))] = joint.first_channel + static_cast<int>(c);
    for (std::uint8_t index : joint.rotation_order) {
      if (p.rotations == 3) break;  // a BVH joint lists at most 3 rotations; more would be a reader bug
      p.rotation_column[static_cast<std::size_t>(p.rotations)] = joint.first_channel + index;
      p.rotation_axis[static_cast<std::size_t>(p.rotations)] = axis_of(joint.channels[index]);
      ++p.rotations;
    }
    p.has_axis = has_bone_axis(joint);
    p.axis = joint.axis.toRotationMatrix();
  }
}

void ForwardKinematics::frame(const double* frame_values, Eigen::Ref<FramePositions> positions) {
  for (std::size_t j = 0; j < plan_.size(); ++j) {
    const JointPlan& p = plan_[j];
    Eigen::Vector3d translation = p.offset;
    for (int axis = 0; axis < 3; ++axis)
      if (p.position_column[static_cast<std::size_t>(axis)] >= 0)
        translation[axis] = frame_values[p.position_column[static_cast<std::size_t>(axis)]];

    // World rotation = parent's · C · R1 · R2 · R3 · Cᵀ, built in place column by column.
    Eigen::Matrix3d& g = global_[j];
    if (p.parent < 0) {
      positions.col(static_cast<Eigen::Index>(j)) = translation;
      g = p.has_axis ? p.axis : Eigen::Matrix3d::Identity();
    } else {
      const Eigen::Matrix3d& parent = global_[static_cast<std::size_t>(p.parent)];
      positions.col(static_cast<Eigen::Index>(j)) = positions.col(p.parent) + parent * translation;
      g = p.has_axis ? Eigen::Matrix3d(parent * p.axis) : parent;
    }
    for (int r = 0; r < p.rotations; ++r)
      rotate_columns(g, p.rotation_axis[static_cast<std::size_t>(r)], frame_values[p.rotation_column[static_cast<std::size_t>(r)]]);
    if (p.has_axis) g = g * p.axis.transpose();
  }
}

void ForwardKinematics::clip(const ChannelMatrix& values, ClipPositions& positions) {
  const Eigen::Index joints = joint_count();
  positions.resize(values.rows(), 3 * joints);
  for (Eigen::Index t = 0; t < values.rows(); ++t) {
    Eigen::Map<FramePositions> row(positions.row(t).data(), 3, joints);
    frame(values.row(t).data(), row);
  }
}

ClipPositions forward_kinematics(const Clip& clip) {
  ForwardKinematics fk(clip.skeleton);
  ClipPositions positions;
  fk.clip(clip.values, positions);
  return positions;
}

FramePositions rest_positions(const Skeleton& skeleton) {
  FramePositions positions(3, static_cast<Eigen::Index>(skeleton.joints.size()));
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    positions.col(static_cast<Eigen::Index>(j)) =
        joint.parent < 0 ? joint.offset : Eigen::Vector3d(positions.col(joint.parent) + joint.offset);
  }
  return positions;
}

double skeleton_height(const Skeleton& skeleton) {
  if (skeleton.joints.empty()) return 0.0;
  const FramePositions rest = rest_positions(skeleton);
  return rest.row(1).maxCoeff() - rest.row(1).minCoeff();
}

}  // namespace mocapkf::motion
