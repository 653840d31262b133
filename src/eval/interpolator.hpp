#pragma once
// One frame rebuilt from the two key frames around it; shared by reconstruct(), measure() and the
// budget selector so all three see bit-identical values.
#include <array>
#include <vector>

#include <Eigen/Geometry>

#include "eval/reconstruct.hpp"
#include "motion/clip.hpp"

namespace mocapkf::eval {

// The values key frames hold and every other frame is rebuilt from: the clip's rotation channels
// unwrapped along time (Raw: the values as stored). O(T · C) to make, so an analysis makes it once
// per clip and hands it to every method that rebuilds the clip (SelectionInput::key_values).
struct KeyValues {
  KeyValues(const motion::Clip& clip, Interpolation interpolation);
  Interpolation interpolation;
  motion::ChannelMatrix values;
};

class Interpolator {
 public:
  // Rebuilds from `shared` when it is given and holds this clip's values for this interpolation;
  // otherwise makes its own KeyValues (O(T · C)).
  Interpolator(const motion::Clip& clip, Interpolation interpolation, const KeyValues* shared = nullptr);
  // It may point at its own copy: not copyable, not movable.
  Interpolator(const Interpolator&) = delete;
  Interpolator& operator=(const Interpolator&) = delete;

  // Selects the key frames a < b whose frames in between come next (slerp: their quaternions).
  void set_segment(int a, int b);
  // Frame t (a ≤ t ≤ b) of the current segment into `out` (C values). Allocates nothing.
  void frame(int t, double* out) const;

  // The clip's values with rotation channels unwrapped along time (Raw: as stored): what a key frame holds.
  const motion::ChannelMatrix& unwrapped() const { return *values_; }

 private:
  // A joint with exactly three rotation channels about valid Euler axes: slerped.
  struct SlerpJoint {
    std::array<int, 3> columns{};  // value columns in rotation_order
    motion::EulerOrder order;
  };

  const motion::ChannelMatrix* values_;  // owned_ or the shared KeyValues (decided first)
  motion::ChannelMatrix owned_;          // empty when the values are shared
  std::vector<SlerpJoint> slerp_joints_;
  int a_ = 0;
  int b_ = 0;
  // Per slerp joint, the current segment's key rotations (qb_ on qa_'s side of the sphere, so the
  // arc is the shorter one) and the arc's angle and sine: per frame only two sines remain.
  std::vector<Eigen::Quaterniond> qa_, qb_;
  std::vector<double> arc_, arc_sin_;
};

}  // namespace mocapkf::eval
