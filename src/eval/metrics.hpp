#pragma once
// How good a key-frame set is: compression ratio and reconstruction errors.
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "eval/reconstruct.hpp"
#include "eval/segment_errors.hpp"
#include "meta/member_count.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::eval {

// The unit of a metric, as every output states it.
enum class MetricUnit {
  Count,            // key frames, frames
  Percent,          // of the frames
  Eq2,              // eq. 2: squared degrees and file units as stored, per channel and frame
  Eq2Root,          // √eq. 2: degrees and file units
  FileUnits,        // the file's length unit
  PercentOfHeight,  // % of the skeleton height
  Centimetres,      // cm (not known when the file's unit is not)
};

// One member of Metrics, as Metrics::fields lists it: where it is stored and shown, in what unit.
template <class T>
struct MetricField {
  std::string_view member;  // the C++ member
  T& value;
  std::string_view column;  // keyframes column; empty: not stored (frames is the clip's analysed_frames)
  std::string_view json;    // metrics_json key; empty: not shown
  MetricUnit unit;
};
template <class T>
MetricField(std::string_view, T&, std::string_view, std::string_view, MetricUnit) -> MetricField<T>;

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

  // The one table of what each member is: its index column, its JSON key and its unit. The
  // writer, the readers and metrics_json go through it; a member missing here does not compile.
  // Note the names: JSON `pos_mean` is % of height (column pos_mean_pct), and the column
  // `pos_mean` is file units (JSON pos_mean_units).
  template <class M, class F>
  static constexpr void fields(M& m, F&& f) {
    using enum MetricUnit;
    f(MetricField{"frames", m.frames, "", "", Count});
    f(MetricField{"k", m.k, "k", "k", Count});
    f(MetricField{"ratio_pct", m.ratio_pct, "ratio_pct", "ratio_pct", Percent});
    f(MetricField{"paper_error", m.paper_error, "paper_error", "paper_error", Eq2});
    f(MetricField{"paper_rmse", m.paper_rmse, "paper_rmse", "paper_rmse", Eq2Root});
    f(MetricField{"pos_mean", m.pos_mean, "pos_mean", "pos_mean_units", FileUnits});
    f(MetricField{"pos_max", m.pos_max, "pos_max", "pos_max_units", FileUnits});
    f(MetricField{"pos_mean_pct", m.pos_mean_pct, "pos_mean_pct", "pos_mean", PercentOfHeight});
    f(MetricField{"pos_max_pct", m.pos_max_pct, "pos_max_pct", "pos_max", PercentOfHeight});
    f(MetricField{"pos_mean_cm", m.pos_mean_cm, "pos_mean_cm", "pos_mean_cm", Centimetres});
    f(MetricField{"pos_max_cm", m.pos_max_cm, "pos_max_cm", "pos_max_cm", Centimetres});
    f(MetricField{"pos_p99", m.pos_p99, "pos_p99", "pos_p99_units", FileUnits});
    f(MetricField{"pos_p99_pct", m.pos_p99_pct, "pos_p99_pct", "pos_p99", PercentOfHeight});
    f(MetricField{"pos_p99_cm", m.pos_p99_cm, "pos_p99_cm", "pos_p99_cm", Centimetres});
    f(MetricField{"frames_within_1cm", m.frames_within_1cm, "frames_within_1cm", "frames_within_1cm", Count});
  }
};
static_assert(meta::lists_every_member<Metrics>(), "Metrics::fields must list every member of Metrics");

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
