#include "motion/fast_trig.hpp"

namespace mocapkf::motion {

void sincos_degrees(const double* degrees, std::size_t n, double* out_sin, double* out_cos) {
  for (std::size_t i = 0; i < n; ++i) sincos_degrees(degrees[i], out_sin[i], out_cos[i]);
}

}  // namespace mocapkf::motion
