#pragma once
// How good a key-frame set is: compression ratio and reconstruction errors.
#include <limits>
#include <optional>
#include <vector>

#include "eval/reconstruct.hpp"
#include "eval/segment_errors.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::eval {

struct Metrics {
  int frames = 0;
  int k = 0;
  double ratio_pct = 0.0;    // 100 · k / frames
  double paper_error = 0.0;  // eq. 2: Σ (F − F′)² / (T · C), degrees and file units as stored
  double paper_rmse = 0.0;   // √paper_error
  double pos_mean = 0.0;     // joint-position error after FK, file length units
  double pos_max = 0.0;
  double pos_mean_pct = 0.0;  // the same as % of the skeleton height
  double pos_max_pct = 0.0;
  double pos_mean_cm = std::numeric_limits<double>::quiet_NaN();  // NaN when the unit is unknown
  double pos_max_cm = std::numeric_limits<double>::quiet_NaN();
  // Of each frame's worst-joint error, over every frame (no sampling): the 99th percentile, the
  // nearest_rank(99, frames)-th smallest value (the largest when there are fewer than 100 frames),
  // and the count of frames within 1 cm (≤, as budget's tolerance), unset when the unit is unknown.
  double pos_p99 = 0.0;
  double pos_p99_pct = 0.0;
  double pos_p99_cm = std::numeric_limits<double>::quiet_NaN();
  std::optional<int> frames_within_1cm;
};

// The percentile definition every figure uses: the p-th percentile (0 < p ≤ 100) of n values is
// their ⌈p/100 · n⌉-th smallest (nearest rank; 1-based, at least 1), always one of the values.
int nearest_rank(double p, int n);

// Eq. 2 between two T × C matrices; rotation differences wrapped into (−180°, 180°] unless
// `wrap` is false (the raw reading: differences of the values as stored).
double paper_error(const motion::Clip& original, const motion::ChannelMatrix& reconstructed, bool wrap = true);

// Reconstructs the clip from `keys` and measures it against the original (whose FK positions
// the caller already has, so they are computed once per clip, not once per method; so are the
// KeyValues, `shared`, when the caller has them). The frames of segments in `known` (when made
// for `interpolation`) take their recorded errors instead of FK: the same bits either way.
Metrics measure(const motion::Clip& clip, const motion::ClipPositions& original_positions, const std::vector<int>& keys,
                Interpolation interpolation, double height, const KeyValues* shared = nullptr,
                const SegmentErrors* known = nullptr);

}  // namespace mocapkf::eval
