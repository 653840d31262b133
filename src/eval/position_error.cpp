#include "eval/position_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapkf::eval {

FrameError frame_position_error(const motion::FramePositions& reconstructed, const double* original) {
  FrameError e;
  for (Eigen::Index j = 0; j < reconstructed.cols(); ++j) {
    const double dx = reconstructed(0, j) - original[3 * j];
    const double dy = reconstructed(1, j) - original[3 * j + 1];
    const double dz = reconstructed(2, j) - original[3 * j + 2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    e.sum += d;
    e.max = std::max(e.max, d);
  }
  return e;
}

double length_to_pct(double length, double height) {
  return height > 0.0 ? length / height * 100.0 : std::numeric_limits<double>::quiet_NaN();
}

double length_to_cm(double length, const motion::Skeleton& skeleton) {
  return skeleton.unit_to_cm > 0.0 ? length * skeleton.unit_to_cm : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mocapkf::eval
