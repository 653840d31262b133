#pragma once
// 'optimal': exactly K key frames of least total linear-interpolation error (eq. 2 numerator,
// rotation errors wrapped as eq. 2 wraps them); under --interp cubic, of least Hermite cost
// (hermite_cost.hpp). docs/evaluation.md, "optimal".
#include <functional>
#include <vector>

#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

struct Optimal {
  static constexpr MethodInfo info{"optimal",
                                   "exactly K key frames of least eq. 2 error (dynamic programming; the bound)",
                                   KUse::Required, Role::Bound};
  struct Settings {
    int max_segment = 0;  // longest segment the DP considers, frames; 0: any an optimum can use (exact)
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"max_segment", x.max_segment, "max-segment", "longest segment considered, frames (0 = any: exact)"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

// The exact K-key dynamic program behind 'optimal', for any additive segment cost: exactly k
// keys (0 and frames − 1 included, gaps ≤ max_segment) of least total segment cost.
// `costs_from(a, cost)` fills cost[L] for L = 1 … cost.size() − 1 with the cost of segment
// [a, a + L]; it is called once per start frame, in increasing a. The caller checks that
// (k − 1) · max_segment ≥ frames − 1 and 2 ≤ k ≤ frames.
std::vector<int> least_cost_keys(int frames, int k, int max_segment,
                                 const std::function<void(int, std::vector<double>&)>& costs_from);

}  // namespace mocapkf::keyframes
