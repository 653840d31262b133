#include "keyframes/segment_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/position_error.hpp"

namespace mocapkf::keyframes {

SegmentChecker::SegmentChecker(const SelectionInput& input, eval::Interpolation interpolation, double tolerance,
                               eval::SegmentErrors* record_into)
    : input_(input),
      interpolation_(interpolation),
      interpolator_(input.clip, interpolation, input.key_values),
      fk_(input.clip.skeleton, interpolator_.quaternion_joints(input.clip.skeleton.joints.size()),
          static_cast<std::size_t>(interpolator_.rotations().cols())),
      rows_(static_cast<std::size_t>(kLanes * input.clip.channels()), 0.0),
      quaternions_(static_cast<std::size_t>(kLanes * interpolator_.rotations().cols()), 0.0),
      positions_(static_cast<std::size_t>(kLanes * 3) * input.clip.skeleton.joints.size()),
      queued_(static_cast<std::size_t>(input.clip.frames()), 0),
      row_(static_cast<std::size_t>(input.clip.channels())),
      record_into_(record_into != nullptr && record_into->interpolation() == interpolation ? record_into : nullptr),
      errors_(record_into_ != nullptr ? static_cast<std::size_t>(input.clip.frames()) : 0),
      tolerance_(tolerance),
      in_cm_(input.clip.skeleton.unit_to_cm > 0.0),
      height_(input.height > 0.0 ? input.height : motion::skeleton_height(input.clip.skeleton)),
      chain_(input.clip.skeleton.joints.size(), 0) {
  const auto joints = static_cast<Eigen::Index>(input.clip.skeleton.joints.size());
  if (input.positions.cols() != 3 * joints)
    throw std::invalid_argument("budget: positions of " + input.clip.source + " have " +
                                std::to_string(input.positions.cols()) + " columns, expected " +
                                std::to_string(3 * joints));
  if (!in_cm_ && !(height_ > 0.0))
    throw std::invalid_argument("budget: " + input.clip.source +
                                " has neither a known length unit nor a skeleton height to scale the tolerance");
}

bool SegmentChecker::feasible(int a, int b) {
  if (b - a < 2) return true;
  const bool cubic = interpolation_ == eval::Interpolation::Cubic;
  // Cubic's fit is O(b − a) per segment: the quick rejection below runs on tangents carried over
  // from the last check (estimate_segment, equal up to rounding), hence its wider margin, and
  // only of the failing joint's chain, all it reads.
  if (cubic && last_failure_ > a && last_failure_ < b)
    interpolator_.estimate_segment(a, b, chain_.data(), true);
  else
    interpolator_.set_segment(a, b);
  // Most checks fail, and at the frame and joint that broke the last one: FK of that joint's
  // chain alone rejects them at a fraction of a frame's cost. It only rejects, and only beyond a
  // margin far above rounding, so what passes is judged by the blocked FK that measure() uses.
  if (last_failure_ > a && last_failure_ < b) {
    // Cubic: from the quaternions, as within() judges (rounding aside, which the margin covers).
    interpolator_.frame_of_joints(last_failure_, row_.data(), quaternions_.data(), chain_.data());
    const Eigen::Vector3d x =
        fk_.joint_position(row_.data(), cubic ? quaternions_.data() : nullptr, last_failure_joint_);
    const double* original = input_.positions.row(last_failure_).data() + 3 * last_failure_joint_;
    const double d = eval::frame_position_error(x.data(), original, 1).max;
    if (in_unit(d) > tolerance_ + (cubic ? 1e-6 : 1e-9) * (1.0 + tolerance_)) return false;
    if (cubic) interpolator_.set_segment(a, b);
  }
  // Checking order: the frame that broke the last check, then the segment's middle, its quarters,
  // eighths and so on down to every frame (an interpolation error peaks away from the keys, and
  // a frame next to a checked one seldom breaks where it did not): a rejected check stops sooner
  // than in time order.
  frames_.clear();
  auto queue = [&](int t) {
    if (t <= a || t >= b || queued_[static_cast<std::size_t>(t)]) return;
    queued_[static_cast<std::size_t>(t)] = 1;
    frames_.push_back(t);
  };
  queue(last_failure_);
  const int length = b - a;
  for (long long parts = 2; parts < 2LL * length; parts *= 2)
    for (long long k = 1; k < parts; k += 2) queue(a + static_cast<int>((k * length) / parts));
  for (int t = a + 1; t < b; ++t) queue(t);
  for (const int t : frames_) queued_[static_cast<std::size_t>(t)] = 0;
  for (std::size_t from = 0; from < frames_.size(); from += kLanes)
    if (!within(from, static_cast<int>(std::min<std::size_t>(kLanes, frames_.size() - from)))) return false;
  // Every frame between a and b was just checked, so errors_ holds all of them.
  if (record_into_ != nullptr) record_into_->record(a, b, errors_.data() + a + 1);
  return true;
}

double SegmentChecker::in_unit(double length) const {
  return in_cm_ ? eval::length_to_cm(length, input_.clip.skeleton) : eval::length_to_pct(length, height_);
}

bool SegmentChecker::within(std::size_t from, int count) {
  frames_checked_ += count;
  const std::size_t channels = static_cast<std::size_t>(input_.clip.channels());
  const std::size_t joints = input_.clip.skeleton.joints.size();
  // Lanes past `count` keep whatever they held: finite values, computed and ignored. Cubic: FK
  // from the rebuilt quaternions, as measure() does.
  if (interpolation_ == eval::Interpolation::Cubic) {
    const auto width = static_cast<std::size_t>(interpolator_.rotations().cols());
    for (int i = 0; i < count; ++i)
      interpolator_.frame(frames_[from + static_cast<std::size_t>(i)],
                          rows_.data() + static_cast<std::size_t>(i) * channels,
                          quaternions_.data() + static_cast<std::size_t>(i) * width);
    fk_.lanes(rows_.data(), quaternions_.data(), positions_.data());
  } else {
    for (int i = 0; i < count; ++i)
      interpolator_.frame(frames_[from + static_cast<std::size_t>(i)],
                          rows_.data() + static_cast<std::size_t>(i) * channels);
    fk_.lanes(rows_.data(), positions_.data());
  }
  for (int i = 0; i < count; ++i) {
    const int t = frames_[from + static_cast<std::size_t>(i)];
    const double* rebuilt = positions_.data() + static_cast<std::size_t>(i) * 3 * joints;
    const double* original = input_.positions.row(t).data();
    const eval::FrameError error = eval::frame_position_error(rebuilt, original, static_cast<Eigen::Index>(joints));
    if (record_into_ != nullptr) errors_[static_cast<std::size_t>(t)] = error;
    const double worst = error.max;
    // Converted exactly as eval::measure converts pos_max, so a kept tolerance is a reported one.
    if (!(in_unit(worst) <= tolerance_)) {
      last_failure_ = t;
      double furthest = -1.0;
      for (std::size_t j = 0; j < joints; ++j) {
        const double d = eval::frame_position_error(rebuilt + 3 * j, original + 3 * j, 1).max;
        if (d > furthest) {
          furthest = d;
          last_failure_joint_ = static_cast<int>(j);
        }
      }
      std::fill(chain_.begin(), chain_.end(), 0);
      for (int j = last_failure_joint_; j >= 0; j = input_.clip.skeleton.joints[static_cast<std::size_t>(j)].parent)
        chain_[static_cast<std::size_t>(j)] = 1;
      return false;
    }
  }
  return true;
}

}  // namespace mocapkf::keyframes
