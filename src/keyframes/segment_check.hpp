#pragma once
// Whether a segment [a, b], rebuilt from its two ends alone, keeps every joint within a position
// tolerance; shared by 'budget' and the exact minimum 'budget-exact' so both judge alike.
#include <vector>

#include "eval/interpolator.hpp"
#include "eval/segment_errors.hpp"
#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

// Checks segments of one clip against the tolerance (cm when the unit is known, else % of
// height), through one set of workspaces, frame by frame through the same interpolator, FK and
// unit conversion as eval::measure: a tolerance accepted here is a reported pos_max.
class SegmentChecker {
 public:
  // `record_into`, when given (and made for `interpolation`), receives the per-frame errors of
  // every segment found feasible, for measure() to reuse.
  SegmentChecker(const SelectionInput& input, eval::Interpolation interpolation, double tolerance,
                 eval::SegmentErrors* record_into = nullptr);

  // Stops at the first block of frames with one over the tolerance; the frame that broke the last
  // check comes first, then frames spread ever more finely over the segment, the likeliest to break.
  bool feasible(int a, int b);
  long long frames_checked() const { return frames_checked_; }

 private:
  // The first `count` ≤ kLanes entries of `frames_` from `from` on, through one lanes() pass.
  bool within(std::size_t from, int count);
  // A length in file units in the tolerance's unit, converted as eval::measure converts pos_max.
  double in_unit(double length) const;

  static constexpr int kLanes = motion::ForwardKinematics::kLanes;
  const SelectionInput& input_;
  eval::Interpolation interpolation_;
  eval::Interpolator interpolator_;
  motion::ForwardKinematics fk_;
  std::vector<double> rows_;         // kLanes frames of channel values
  std::vector<double> quaternions_;  // cubic: their quaternion tracks, kLanes rows (FK takes them as they are)
  std::vector<double> positions_;    // their joint positions, kLanes rows of 3J
  std::vector<int> frames_;          // the current segment's frames in checking order
  std::vector<char> queued_;         // per frame of the clip: already in frames_
  std::vector<double> row_;          // one frame's values for the quick rejection
  eval::SegmentErrors* record_into_;
  std::vector<eval::FrameError> errors_;  // per frame of the clip: its error in the current check
  double tolerance_;
  bool in_cm_;
  double height_;
  int last_failure_ = -1;
  int last_failure_joint_ = 0;  // the joint furthest off at last_failure_
  std::vector<char> chain_;     // per joint: on last_failure_joint_'s chain (it or an ancestor)
  long long frames_checked_ = 0;
};

}  // namespace mocapkf::keyframes
