#pragma once
// What the report programs (quality_eval, cubic_eval) share: a named clip prepared for the
// selectors, the CPU clock they time with, and the quantile their summary lines state.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "../../tests/support/prepared_clip.hpp"

namespace mocapkf::bench {

// A clip with its positions, height and (when asked for) feature curve, under the name its
// report rows give it.
struct NamedClip : testing::PreparedClip {
  std::string name;
  NamedClip(std::string n, motion::Clip c, bool with_curve)
      : testing::PreparedClip(std::move(c), with_curve), name(std::move(n)) {}
};

// CPU time of this (single-threaded) process: on a shared, loaded machine wall time says little.
inline double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The q-quantile (0 ≤ q ≤ 1) of `v`, interpolated linearly between the nearest ranks; NaN when
// `v` is empty.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace mocapkf::bench
