#pragma once
// One frame rebuilt from the two key frames around it; shared by reconstruct(), measure() and the
// budget selector so all three see bit-identical values.
#include <array>
#include <vector>

#include <Eigen/Geometry>

#include "eval/reconstruct.hpp"
#include "motion/clip.hpp"

namespace mocapkf::eval {

class Interpolator {
 public:
  // Unwraps the clip's rotation channels once (O(T · C)) into its own copy (Raw: copies them as stored).
  Interpolator(const motion::Clip& clip, Interpolation interpolation);

  // Selects the key frames a < b whose frames in between come next (slerp: their quaternions).
  void set_segment(int a, int b);
  // Frame t (a ≤ t ≤ b) of the current segment into `out` (C values). Allocates nothing.
  void frame(int t, double* out) const;

  // The clip's values with rotation channels unwrapped along time (Raw: as stored): what a key frame holds.
  const motion::ChannelMatrix& unwrapped() const { return unwrapped_; }

 private:
  // A joint with exactly three rotation channels about valid Euler axes: slerped.
  struct SlerpJoint {
    std::array<int, 3> columns{};  // value columns in rotation_order
    motion::EulerOrder order;
  };

  motion::ChannelMatrix unwrapped_;
  std::vector<SlerpJoint> slerp_joints_;
  int a_ = 0;
  int b_ = 0;
  // Per slerp joint, the current segment's key rotations (qb_ on qa_'s side of the sphere, so the
  // arc is the shorter one) and the arc's angle and sine: per frame only two sines remain.
  std::vector<Eigen::Quaterniond> qa_, qb_;
  std::vector<double> arc_, arc_sin_;
};

}  // namespace mocapkf::eval
