#include "eval/metrics_json.hpp"

#include <cmath>

namespace mocapkf::eval {

namespace {

// Each real-valued key once: where its value is in Metrics and in MetricValues.
struct RealKey {
  const char* key;
  double Metrics::*metric;
  std::optional<double> MetricValues::*value;
};

constexpr RealKey kRealKeys[] = {
    {"ratio_pct", &Metrics::ratio_pct, &MetricValues::ratio_pct},
    {"paper_error", &Metrics::paper_error, &MetricValues::paper_error},
    {"paper_rmse", &Metrics::paper_rmse, &MetricValues::paper_rmse},
    {"pos_mean", &Metrics::pos_mean_pct, &MetricValues::pos_mean_pct},
    {"pos_max", &Metrics::pos_max_pct, &MetricValues::pos_max_pct},
    {"pos_p99", &Metrics::pos_p99_pct, &MetricValues::pos_p99_pct},
    {"pos_mean_cm", &Metrics::pos_mean_cm, &MetricValues::pos_mean_cm},
    {"pos_max_cm", &Metrics::pos_max_cm, &MetricValues::pos_max_cm},
    {"pos_p99_cm", &Metrics::pos_p99_cm, &MetricValues::pos_p99_cm},
    {"pos_mean_units", &Metrics::pos_mean, &MetricValues::pos_mean},
    {"pos_max_units", &Metrics::pos_max, &MetricValues::pos_max},
    {"pos_p99_units", &Metrics::pos_p99, &MetricValues::pos_p99},
};

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

MetricValues metric_values(const Metrics& m) {
  MetricValues v;
  v.k = m.k;
  for (const RealKey& f : kRealKeys)
    if (std::isfinite(m.*f.metric)) v.*f.value = m.*f.metric;
  if (m.frames_within_1cm) v.frames_within_1cm = *m.frames_within_1cm;
  return v;
}

nlohmann::json metrics_json(const MetricValues& v) {
  nlohmann::json j{{"k", v.k}, {"frames_within_1cm", or_null(v.frames_within_1cm)}};
  for (const RealKey& f : kRealKeys) j[f.key] = or_null(v.*f.value);
  return j;
}

}  // namespace mocapkf::eval
