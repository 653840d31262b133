#include "eval/metrics_json.hpp"

#include <cmath>

namespace mocapkf::eval {

namespace {

std::optional<double> finite(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

MetricValues metric_values(const Metrics& m) {
  MetricValues v;
  v.k = m.k;
  v.ratio_pct = finite(m.ratio_pct);
  v.paper_error = finite(m.paper_error);
  v.paper_rmse = finite(m.paper_rmse);
  v.pos_mean_pct = finite(m.pos_mean_pct);
  v.pos_max_pct = finite(m.pos_max_pct);
  v.pos_p99_pct = finite(m.pos_p99_pct);
  v.pos_mean_cm = finite(m.pos_mean_cm);
  v.pos_max_cm = finite(m.pos_max_cm);
  v.pos_p99_cm = finite(m.pos_p99_cm);
  v.pos_mean = finite(m.pos_mean);
  v.pos_max = finite(m.pos_max);
  v.pos_p99 = finite(m.pos_p99);
  if (m.frames_within_1cm) v.frames_within_1cm = *m.frames_within_1cm;
  return v;
}

nlohmann::json metrics_json(const MetricValues& v) {
  return {{"k", v.k},
          {"ratio_pct", or_null(v.ratio_pct)},
          {"paper_error", or_null(v.paper_error)},
          {"paper_rmse", or_null(v.paper_rmse)},
          {"pos_mean", or_null(v.pos_mean_pct)},
          {"pos_max", or_null(v.pos_max_pct)},
          {"pos_p99", or_null(v.pos_p99_pct)},
          {"pos_mean_cm", or_null(v.pos_mean_cm)},
          {"pos_max_cm", or_null(v.pos_max_cm)},
          {"pos_p99_cm", or_null(v.pos_p99_cm)},
          {"pos_mean_units", or_null(v.pos_mean)},
          {"pos_max_units", or_null(v.pos_max)},
          {"pos_p99_units", or_null(v.pos_p99)},
          {"frames_within_1cm", or_null(v.frames_within_1cm)}};
}

}  // namespace mocapkf::eval
