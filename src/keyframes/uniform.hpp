#pragma once
// Uniform sampling: the baseline every method is compared with.
#include <vector>

#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

struct Uniform {
  static constexpr MethodInfo info{"uniform", "K frames evenly spaced in time (the baseline)", KUse::Required,
                                   Role::Baseline};
  struct Settings {
    template <class S, class F>
    static constexpr void fields(S&, F&&) {}
    void validate() const {}
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes
