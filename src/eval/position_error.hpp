#pragma once
// Joint-position error of one frame, and the units errors are reported in.
#include "motion/fk.hpp"
#include "motion/skeleton.hpp"

namespace mocapkf::eval {

struct FrameError {
  double sum = 0.0;  // Σ over joints (end sites included) of the Euclidean distance
  double max = 0.0;  // the largest of those distances
};

// Both point at `joints` positions stored x, y, z of each joint in turn (a ClipPositions row, or
// a FramePositions' data).
FrameError frame_position_error(const double* reconstructed, const double* original, Eigen::Index joints);
inline FrameError frame_position_error(const motion::FramePositions& reconstructed, const double* original) {
  return frame_position_error(reconstructed.data(), original, reconstructed.cols());
}

// A length in file units as % of the skeleton height (NaN when height ≤ 0), and in cm (NaN when
// the unit is unknown). measure() and the budget selector both convert through these, so a
// tolerance check and a reported error agree to the last bit.
double length_to_pct(double length, double height);
double length_to_cm(double length, const motion::Skeleton& skeleton);

}  // namespace mocapkf::eval
