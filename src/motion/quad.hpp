#pragma once
// Four doubles as one GCC vector: an AVX2 register, or two SSE2 registers in the baseline clone
// (motion/target_clones.hpp). Loops written on it send every lane through the same
// instructions whatever their width, so a 4-frame block and a 64-frame one agree to the bit, and
// the compiler does not turn a short loop back into scalar code. The helpers always inline, so a
// Quad never crosses a call.
#include <cstddef>
#include <cstring>

namespace mocapkf::motion {

// GCC's note that a 32-byte vector changes the ABI without AVX does not apply: nothing here is
// ever called, only inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
using Quad = double __attribute__((vector_size(32)));
inline constexpr std::size_t kQuadLanes = 4;

[[gnu::always_inline]] inline Quad load_quad(const double* p) {
  Quad v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store_quad(double* p, const Quad& v) { std::memcpy(p, &v, sizeof v); }
[[gnu::always_inline]] inline Quad splat_quad(double x) { return Quad{x, x, x, x}; }

#pragma GCC diagnostic pop

}  // namespace mocapkf::motion
