#include "analysis/record.hpp"

#include <nlohmann/json.hpp>

namespace mocapkf::analysis {

std::string params_key(const AnalysisOptions& options) {
  const keyframes::Params& p = options.params;
  nlohmann::json key;
  key["methods"] = options.methods;
  key["k"] = p.k ? nlohmann::json(*p.k) : nlohmann::json(nullptr);
  key["interp"] = std::string(eval::to_string(p.interpolation));
  key["lowess_span_fraction"] = options.curve.lowess_span_fraction;
  key["lowess_min_span"] = options.curve.lowess_min_span;
  key["keep_tpose"] = options.keep_tpose;
  nlohmann::json& settings = key["settings"] = nlohmann::json::object();
  for (const std::string& m : methods_selected(options)) settings[m] = keyframes::parameters_json(m, p);
  return key.dump();  // nlohmann::json objects keep keys sorted: the dump is canonical
}

}  // namespace mocapkf::analysis
