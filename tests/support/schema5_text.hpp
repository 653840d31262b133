#pragma once
// clip_assets values as the schema-5 build wrote them (JSON text), for the migration tests.
#include <cstdio>
#include <string>
#include <vector>

namespace mocapkf::testing {

// "[1,2,3]".
template <typename T>
std::string schema5_list(const std::vector<T>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    out += std::to_string(values[i]);
  }
  out += ']';
  return out;
}

// The curve: JSON numbers with 4 decimals.
inline std::string schema5_curve(const std::vector<float>& curve) {
  std::string out = "[";
  for (std::size_t i = 0; i < curve.size(); ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%s%.4f", i ? "," : "", static_cast<double>(curve[i]));
    out += buffer;
  }
  out += ']';
  return out;
}

}  // namespace mocapkf::testing
