#pragma once
// The one mapping from a method's metrics to JSON keys, one unit per key, used by every command
// that prints metrics: extract and compare (a fresh eval::Metrics), query and show (an index
// row's, db::MethodStats::metrics).
//   k, ratio_pct                                  key frames, and 100 · k / frames
//   paper_error, paper_rmse                       eq. 2 and its root (degrees and file units as stored)
//   pos_mean, pos_max, pos_p99                    joint-position error, % of the skeleton height
//   pos_mean_cm, pos_max_cm, pos_p99_cm           the same in cm (null when the length unit is unknown)
//   pos_mean_units, pos_max_units, pos_p99_units  the same in the file's length units
//   frames_within_1cm                             frames whose worst joint is within 1 cm (null: unit unknown)
// A value that is not known (NaN: an unknown unit, or an index row older than its column) is null.
#include <optional>

#include <nlohmann/json.hpp>

#include "eval/metrics.hpp"

namespace mocapkf::eval {

// `value` when it is finite; unset for NaN (not known) and infinities (JSON has neither).
std::optional<double> known(double value);

// The keys above.
nlohmann::json metrics_json(const Metrics& m);

}  // namespace mocapkf::eval
