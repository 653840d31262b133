#include "motion/fast_trig.hpp"

namespace mocapkf::motion {

// Compiled twice, for AVX2 and for the x86-64 baseline, and picked at load time: 4 angles per
// instruction where the CPU allows, the same results either way (no FMA contraction).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void sincos_degrees(const double* degrees, std::size_t n, double* out_sin, double* out_cos) {
  for (std::size_t i = 0; i < n; ++i) sincos_degrees(degrees[i], out_sin[i], out_cos[i]);
}

}  // namespace mocapkf::motion
