#pragma once
// The one mapping from a method's metrics to JSON keys, one unit per key, used by every command
// that prints metrics: extract and compare (a fresh eval::Metrics), query and show (index rows).
//   k, ratio_pct                                  key frames, and 100 · k / frames
//   paper_error, paper_rmse                       eq. 2 and its root (degrees and file units as stored)
//   pos_mean, pos_max, pos_p99                    joint-position error, % of the skeleton height
//   pos_mean_cm, pos_max_cm, pos_p99_cm           the same in cm (null when the length unit is unknown)
//   pos_mean_units, pos_max_units, pos_p99_units  the same in the file's length units
//   frames_within_1cm                             frames whose worst joint is within 1 cm (null: unit unknown)
// A value that is not known (NaN, or an index row older than its column) is null.
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "eval/metrics.hpp"

namespace mocapkf::eval {

struct MetricValues {
  int k = 0;
  std::optional<double> ratio_pct;
  std::optional<double> paper_error;
  std::optional<double> paper_rmse;
  std::optional<double> pos_mean_pct;
  std::optional<double> pos_max_pct;
  std::optional<double> pos_p99_pct;
  std::optional<double> pos_mean_cm;
  std::optional<double> pos_max_cm;
  std::optional<double> pos_p99_cm;
  std::optional<double> pos_mean;  // file length units
  std::optional<double> pos_max;
  std::optional<double> pos_p99;
  std::optional<std::int64_t> frames_within_1cm;
};

// `m`'s values; NaN and infinities (JSON has neither) are unset.
MetricValues metric_values(const Metrics& m);

// The keys above.
nlohmann::json metrics_json(const MetricValues& values);

}  // namespace mocapkf::eval
