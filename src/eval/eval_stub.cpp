// Placeholder until src/eval lands.
#include <stdexcept>

#include "eval/metrics.hpp"

namespace mocapkf::eval {
std::string_view to_string(Interpolation i) { return i == Interpolation::Linear ? "linear" : "slerp"; }
bool parse_interpolation(std::string_view, Interpolation&) { throw std::logic_error("eval is not implemented yet"); }
motion::ChannelMatrix reconstruct(const motion::Clip&, const std::vector<int>&, Interpolation) {
  throw std::logic_error("eval::reconstruct is not implemented yet");
}
double paper_error(const motion::Clip&, const motion::ChannelMatrix&) { throw std::logic_error("eval is not implemented yet"); }
Metrics measure(const motion::Clip&, const motion::ClipPositions&, const std::vector<int>&, Interpolation, double) {
  throw std::logic_error("eval::measure is not implemented yet");
}
}  // namespace mocapkf::eval
