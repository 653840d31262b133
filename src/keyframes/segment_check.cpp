#include "keyframes/segment_check.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/position_error.hpp"

namespace mocapkf::keyframes {

SegmentChecker::SegmentChecker(const SelectionInput& input, eval::Interpolation interpolation, double tolerance)
    : input_(input),
      interpolator_(input.clip, interpolation),
      fk_(input.clip.skeleton),
      positions_(3, static_cast<Eigen::Index>(input.clip.skeleton.joints.size())),
      row_(static_cast<std::size_t>(input.clip.channels())),
      tolerance_(tolerance),
      in_cm_(input.clip.skeleton.unit_to_cm > 0.0),
      height_(input.height > 0.0 ? input.height : motion::skeleton_height(input.clip.skeleton)) {
  const auto joints = static_cast<Eigen::Index>(input.clip.skeleton.joints.size());
  if (input.positions.cols() != 3 * joints)
    throw std::invalid_argument("budget: positions of " + input.clip.source + " have " +
                                std::to_string(input.positions.cols()) + " columns, expected " + std::to_string(3 * joints));
  if (!in_cm_ && !(height_ > 0.0))
    throw std::invalid_argument("budget: " + input.clip.source +
                                " has neither a known length unit nor a skeleton height to scale the tolerance");
}

bool SegmentChecker::feasible(int a, int b) {
  if (b - a < 2) return true;
  interpolator_.set_segment(a, b);
  // The frame that broke the last check is the likeliest to break this one: try it first.
  if (last_failure_ > a && last_failure_ < b && !within(last_failure_)) return false;
  for (int t = a + 1; t < b; ++t) {
    if (t == last_failure_) continue;
    if (!within(t)) {
      last_failure_ = t;
      return false;
    }
  }
  return true;
}

bool SegmentChecker::within(int t) {
  ++frames_checked_;
  interpolator_.frame(t, row_.data());
  fk_.frame(row_.data(), positions_);
  const double worst = eval::frame_position_error(positions_, input_.positions.row(t).data()).max;
  // Converted exactly as eval::measure converts pos_max, so a kept tolerance is a reported one.
  const double error = in_cm_ ? eval::length_to_cm(worst, input_.clip.skeleton) : eval::length_to_pct(worst, height_);
  return error <= tolerance_;
}

}  // namespace mocapkf::keyframes
