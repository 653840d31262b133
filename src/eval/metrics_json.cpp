#include "eval/metrics_json.hpp"

#include <cmath>
#include <type_traits>

namespace mocapkf::eval {

namespace {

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
  nlohmann::json j = nlohmann::json::object();
  Metrics::fields(m, [&](auto field) {
    if (field.json.empty()) return;
    using T = std::remove_cvref_t<decltype(field.value)>;
    if constexpr (std::is_same_v<T, double>)
      j[std::string(field.json)] = or_null(known(field.value));
    else if constexpr (std::is_same_v<T, std::optional<int>>)
      j[std::string(field.json)] = or_null(field.value);
    else
      j[std::string(field.json)] = field.value;
  });
  return j;
}

}  // namespace mocapkf::eval
