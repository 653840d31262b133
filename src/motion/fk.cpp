#include "motion/fk.hpp"

namespace mocapkf::motion {

Eigen::Matrix3d local_rotation(const Joint& joint, const double* frame_values) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (std::uint8_t index : joint.rotation_order) {
    const double degrees = frame_values[joint.first_channel + index];
    r = r * axis_rotation(axis_of(joint.channels[index]), deg_to_rad(degrees));
  }
  if (!joint.axis.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs())) {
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
    : skeleton_(&skeleton), global_(skeleton.joints.size(), Eigen::Matrix3d::Identity()) {}

void ForwardKinematics::frame(const double* frame_values, Eigen::Ref<FramePositions> positions) {
  const auto& joints = skeleton_->joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    Eigen::Vector3d translation = joint.offset;
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      if (!is_rotation(joint.channels[c]))
        translation[static_cast<int>(axis_of(joint.channels[c]))] = frame_values[joint.first_channel + static_cast<int>(c)];
    }
    const Eigen::Matrix3d local = local_rotation(joint, frame_values);
    if (joint.parent < 0) {
      global_[j] = local;
      positions.col(static_cast<Eigen::Index>(j)) = translation;
    } else {
      const auto p = static_cast<std::size_t>(joint.parent);
      positions.col(static_cast<Eigen::Index>(j)) = positions.col(joint.parent) + global_[p] * translation;
      global_[j] = global_[p] * local;
    }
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
