#pragma once
// Quaternion-distance key frames: uniform steps in pose-space arc length, as plain functions.
#include <vector>

#include <Eigen/Core>

#include "keyframes/method.hpp"
#include "motion/clip.hpp"

namespace mocapkf::keyframes {

struct Quaternion {
  static constexpr MethodInfo info{"quaternion", "K frames evenly spaced along the cumulative joint-rotation distance",
                                   KUse::Required, Role::Baseline};
  struct Settings {
    template <class S, class F>
    static constexpr void fields(S&, F&&) {}
    void validate() const {}
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes

namespace mocapkf::keyframes::quaternion {

// q(t) = Σ_j angle(q_j(t), q_j(t − 1)) in radians over every joint with rotation channels (the
// root included), q(0) = 0. One entry per frame. No allocation per frame.
Eigen::VectorXd pose_steps(const motion::Clip& clip);

// Exactly k frames (2 ≤ k ≤ steps.size()) from the per-frame steps: 0, the last frame, and for
// m = 1..k−2 the first frame where the cumulative distance reaches m · total / (k − 1). Frames
// that collide move to the nearest free frame (the later one on ties). A total of 0 gives
// uniform spacing. Sorted.
std::vector<int> arc_length_frames(const Eigen::VectorXd& steps, int k);

}  // namespace mocapkf::keyframes::quaternion
