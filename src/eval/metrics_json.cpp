#include "eval/metrics_json.hpp"

#include <cmath>

namespace mocapkf::eval {

namespace {

// Each real-valued key once, with the Metrics member it shows.
struct RealKey {
  const char* key;
  double Metrics::*metric;
};

constexpr RealKey kRealKeys[] = {
    {"ratio_pct", &Metrics::ratio_pct},     {"paper_error", &Metrics::paper_error},
    {"paper_rmse", &Metrics::paper_rmse},   {"pos_mean", &Metrics::pos_mean_pct},
    {"pos_max", &Metrics::pos_max_pct},     {"pos_p99", &Metrics::pos_p99_pct},
    {"pos_mean_cm", &Metrics::pos_mean_cm}, {"pos_max_cm", &Metrics::pos_max_cm},
    {"pos_p99_cm", &Metrics::pos_p99_cm},   {"pos_mean_units", &Metrics::pos_mean},
    {"pos_max_units", &Metrics::pos_max},   {"pos_p99_units", &Metrics::pos_p99},
};

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

std::optional<double> known(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

nlohmann::json metrics_json(const Metrics& m) {
  nlohmann::json j{{"k", m.k}, {"frames_within_1cm", or_null(m.frames_within_1cm)}};
  for (const RealKey& f : kRealKeys) j[f.key] = or_null(known(m.*f.metric));
  return j;
}

}  // namespace mocapkf::eval
