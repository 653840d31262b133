#pragma once
// Forward kinematics: world positions of every joint and end site.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "motion/clip.hpp"
#include "motion/skeleton.hpp"

namespace mocapkf::motion {

// Positions of one frame: column j is joint j (end sites included), file length units.
using FramePositions = Eigen::Matrix3Xd;
// Positions of a whole clip: row t is frame t; columns 3j, 3j+1, 3j+2 are joint j's x, y, z.
using ClipPositions = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The local rotation of joint `joint` for one frame's channel values (degrees in the file),
// including the ASF axis conjugation.
Eigen::Matrix3d local_rotation(const Joint& joint, const double* frame_values);
Eigen::Quaterniond local_quaternion(const Joint& joint, const double* frame_values);

class ForwardKinematics {
 public:
  explicit ForwardKinematics(const Skeleton& skeleton);
  // Also taking some joints' local rotations as unit quaternions instead of their channels'
  // angles (the overloads of clip() and lanes() with quaternion rows): per joint, the first of its
  // (x, y, z, w) components in a row of `width` values, or −1. A rotation order is R_a0 · R_a1 ·
  // R_a2 of the joint's rotation channels (motion/rotation.hpp), the bone axis applied around it
  // as for angles. Rebuilds that make quaternions (eval's cubic) so skip Euler angles and back.
  ForwardKinematics(const Skeleton& skeleton, const std::vector<int>& quaternion_first, std::size_t width);

  // One frame; `frame_values` points at C channel values. Allocates nothing.
  void frame(const double* frame_values, Eigen::Ref<FramePositions> positions);
  // Every frame of `values` (T × C) into `positions` (resized to T × 3J). Frames go through in
  // blocks, each joint's rotations and positions stored per component across the block's frames,
  // so the inner loops run over frames and vectorise; same results as frame() to rounding.
  void clip(const ChannelMatrix& values, ClipPositions& positions);
  // The same with the quaternion joints' rotations from `quaternions` (T × width, row t for frame t).
  void clip(const ChannelMatrix& values, const ChannelMatrix& quaternions, ClipPositions& positions);

  // The position of one joint: FK down its chain only (O(depth)), same arithmetic as frame().
  Eigen::Vector3d joint_position(const double* frame_values, int joint);
  // The same with the quaternion joints' rotations from `quaternion_row` (one row of width), to rounding.
  Eigen::Vector3d joint_position(const double* frame_values, const double* quaternion_row, int joint);

  // kLanes frames at once through the same blocked arithmetic as clip(), so a frame gets the very
  // bits clip() gives it: `rows` holds kLanes rows of C values, `out` receives kLanes rows of 3J.
  static constexpr int kLanes = 4;
  void lanes(const double* rows, double* out);
  // The same with the quaternion joints' rotations from `quaternion_rows` (kLanes rows of width):
  // a lane gets the bits clip() with quaternions gives its frame.
  void lanes(const double* rows, const double* quaternion_rows, double* out);

  int joint_count() const { return static_cast<int>(skeleton_->joints.size()); }

 private:
  // Everything about a joint that does not change between frames, resolved once.
  struct JointPlan {
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::array<int, 3> position_column{-1, -1, -1};  // per axis; -1 keeps the offset
    bool translates = false;                         // some position_column ≥ 0
    int rotations = 0;
    std::array<int, 3> rotation_column{};  // in composition order
    std::array<Axis, 3> rotation_axis{};
    bool has_axis = false;  // ASF bone axis C present
    bool leaf = false;      // no child: its rotation is never needed
    Eigen::Matrix3d axis = Eigen::Matrix3d::Identity();
    int quaternion = -1;  // first quaternion component in a row of quaternions; -1: from the angles
  };

  // Per joint 9 rotation and 3 position components; per rotation slot (joint, r) the angles,
  // their sines and cosines; each `width` frames wide, stored per component across the frames.
  struct BlockWorkspace {
    std::vector<double> rotation, position, angle, sin, cos;
    void resize(std::size_t joints, std::size_t slots, std::size_t width);
  };

  // `n` ≤ Width frames (rows of `columns` values from `rows`) into `out` (rows of 3J values).
  // `quaternions` (rows of quaternion_width_ values, one per frame) or nullptr: every joint from its angles.
  template <std::size_t Width>
  void block(const double* rows, std::size_t columns, const double* quaternions, int n, BlockWorkspace& ws,
             double* out);
  void clip_block(const double* rows, std::size_t columns, const double* quaternions, int n, double* out);
  void lanes_block(const double* rows, std::size_t columns, const double* quaternions, double* out);
  void clip_rows(const ChannelMatrix& values, const double* quaternions, ClipPositions& positions);

  static constexpr std::size_t kMaxBlockWorkspaceBytes = 32u << 20;  // clip()'s workspace at most
  static constexpr int kBlock = 64;  // frames per block of clip(): 32–64 measured fastest, the workspace stays in L2

  const Skeleton* skeleton_;
  std::size_t channels_;  // values per frame
  std::vector<JointPlan> plan_;
  std::vector<Eigen::Matrix3d> global_;   // workspace of frame(): world rotation of each joint
  std::vector<int> chain_;                // workspace of joint_position(): the joint and its ancestors
  std::vector<int> slot_of_joint_;        // first rotation slot of each joint
  std::vector<int> slot_column_;          // channel column of each rotation slot
  std::vector<char> slot_quaternion_;     // per rotation slot: its joint's rotation may come as a quaternion
  std::vector<std::size_t> every_slot_;   // 0 … slots − 1: the angles FK from angles reads
  std::vector<std::size_t> angle_slots_;  // the slots not given as quaternions: the angles FK with quaternions reads
  std::size_t quaternion_width_ = 0;      // values per row of quaternions
  BlockWorkspace clip_workspace_;         // kBlock frames wide, sized on first use
  BlockWorkspace lanes_workspace_;        // kLanes frames wide
};

ClipPositions forward_kinematics(const Clip& clip);

// Rest pose: offsets only, no rotations and no position channels.
FramePositions rest_positions(const Skeleton& skeleton);

// Vertical (Y) extent of the rest pose: head top to lowest foot for the Y-up skeletons of
// mocap files. 0 for a degenerate skeleton.
double skeleton_height(const Skeleton& skeleton);

}  // namespace mocapkf::motion
