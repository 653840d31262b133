// Uniform sampling: the baseline every method is compared with.
#include "keyframes/frame_sets.hpp"
#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

namespace {

class UniformSelector final : public Selector {
 public:
  std::string_view name() const override { return "uniform"; }
  bool requires_k() const override { return true; }
  std::vector<int> select(const SelectionInput& input, const SelectorParams& params) const override {
    const int frames = checked_frame_count(input, name());
    const int k = required_k(params, name());
    return k >= frames ? all_frames(frames) : uniform_frames(frames, k);
  }
  nlohmann::json parameters(const SelectorParams& params) const override {
    return {{"k", params.k ? nlohmann::json(*params.k) : nlohmann::json(nullptr)}};
  }
};

}  // namespace

std::unique_ptr<Selector> make_uniform_selector() { return std::make_unique<UniformSelector>(); }

}  // namespace mocapkf::keyframes
