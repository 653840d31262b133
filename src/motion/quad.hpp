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

// The 4 × 4 transpose of quads r0 … r3 (rows) into o0 … o3 (columns): moves, no arithmetic.
[[gnu::always_inline]] inline void transpose_quads(const Quad& r0, const Quad& r1, const Quad& r2, const Quad& r3,
                                                   Quad& o0, Quad& o1, Quad& o2, Quad& o3) {
  // __builtin_shufflevector: GCC 12 and clang both have it (GCC's __builtin_shuffle is GCC's alone).
  const Quad t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);
  const Quad t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
  const Quad t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);
  const Quad t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
  o0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  o1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  o2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  o3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

#pragma GCC diagnostic pop

}  // namespace mocapkf::motion
