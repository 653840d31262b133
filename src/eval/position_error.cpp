#include "eval/position_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/quad.hpp"
#include "motion/target_clones.hpp"

namespace mocapkf::eval {

// Four joints at a time: the differences and their squares over the x, y, z of all four (12
// values, three quads), regrouped by axis, summed (x² + y²) + z² as one joint at a time does, and
// the roots; the sum then in joint order and the max per lane, so the bits are those of one
// joint at a time. (No errno for the roots, src/CMakeLists.txt: they vectorise.)
#pragma GCC diagnostic ignored "-Wpsabi"
MOCAPKF_AVX2_CLONES
FrameError frame_position_error(const double* reconstructed, const double* original, Eigen::Index joints) {
  using motion::load_quad;
  using motion::Quad;
  FrameError e;
  Eigen::Index j = 0;
  if (joints >= 4) {
    Quad max{0.0, 0.0, 0.0, 0.0};
    for (; j + 4 <= joints; j += 4) {
      const double* r = reconstructed + 3 * j;
      const double* o = original + 3 * j;
      Quad d0 = load_quad(r) - load_quad(o);
      Quad d1 = load_quad(r + 4) - load_quad(o + 4);
      Quad d2 = load_quad(r + 8) - load_quad(o + 8);
      d0 *= d0;
      d1 *= d1;
      d2 *= d2;
      // d0 = x0 y0 z0 x1, d1 = y1 z1 x2 y2, d2 = z2 x3 y3 z3 (squared).
      const Quad x{d0[0], d0[3], d1[2], d2[1]};
      const Quad y{d0[1], d1[0], d1[3], d2[2]};
      const Quad z{d0[2], d1[1], d2[0], d2[3]};
      const Quad squared = x + y + z;
      double root[4];
      for (int i = 0; i < 4; ++i) root[i] = std::sqrt(squared[i]);
      const Quad distance = load_quad(root);
      max = distance > max ? distance : max;
      e.sum += root[0];
      e.sum += root[1];
      e.sum += root[2];
      e.sum += root[3];
    }
    for (int i = 0; i < 4; ++i) e.max = std::max(e.max, max[i]);
  }
  for (; j < joints; ++j) {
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
