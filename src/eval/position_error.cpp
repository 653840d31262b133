#include "eval/position_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapkf::eval {

FrameError frame_position_error(const double* reconstructed, const double* original, Eigen::Index joints) {
  FrameError e;
  for (Eigen::Index j = 0; j < joints; ++j) {
    const double dx = reconstructed[3 * j] - original[3 * j];
    const double dy = reconstructed[3 * j + 1] - original[3 * j + 1];
    const double dz = reconstructed[3 * j + 2] - original[3 * j + 2];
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
