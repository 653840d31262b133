#pragma once
// Whether a segment [a, b], rebuilt from its two ends alone, keeps every joint within a position
// tolerance; shared by 'budget' and the exact minimum 'budget-exact' so both judge alike.
#include <vector>

#include "eval/interpolator.hpp"
#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

// Checks segments of one clip against the tolerance (cm when the unit is known, else % of
// height), through one set of workspaces, frame by frame through the same interpolator, FK and
// unit conversion as eval::measure: a tolerance accepted here is a reported pos_max.
class SegmentChecker {
 public:
  SegmentChecker(const SelectionInput& input, eval::Interpolation interpolation, double tolerance);

  // Stops at the first frame over the tolerance; tries first the frame that broke the last check.
  bool feasible(int a, int b);
  long long frames_checked() const { return frames_checked_; }

 private:
  bool within(int t);

  const SelectionInput& input_;
  eval::Interpolator interpolator_;
  motion::ForwardKinematics fk_;
  motion::FramePositions positions_;
  std::vector<double> row_;
  double tolerance_;
  bool in_cm_;
  double height_;
  int last_failure_ = -1;
  long long frames_checked_ = 0;
};

}  // namespace mocapkf::keyframes
