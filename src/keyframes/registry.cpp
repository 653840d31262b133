#include <stdexcept>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

const std::vector<std::string>& selector_names() {
  static const std::vector<std::string> names{"amplitude", "uniform", "saliency", "quaternion", "chord", "optimal", "nearopt", "budget", "budget-exact"};
  return names;
}

std::unique_ptr<Selector> make_selector(std::string_view name) {
  if (name == "amplitude") return make_amplitude_selector();
  if (name == "uniform") return make_uniform_selector();
  if (name == "saliency") return make_saliency_selector();
  if (name == "quaternion") return make_quaternion_selector();
  if (name == "chord") return make_chord_selector();
  if (name == "optimal") return make_optimal_selector();
  if (name == "nearopt") return make_nearopt_selector();
  if (name == "budget") return make_budget_selector();
  if (name == "budget-exact") return make_budget_exact_selector();
  std::string known;
  for (const auto& n : selector_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown key-frame method '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace mocapkf::keyframes
