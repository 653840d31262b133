#pragma once
// The exact K-key dynamic program behind 'optimal', for any additive segment cost.
#include <functional>
#include <vector>

namespace mocapkf::keyframes {

// Exactly k keys (0 and frames − 1 included, gaps ≤ max_segment) of least total segment cost.
// `costs_from(a, cost)` fills cost[L] for L = 1 … cost.size() − 1 with the cost of segment
// [a, a + L]; it is called once per start frame, in increasing a. The caller checks that
// (k − 1) · max_segment ≥ frames − 1 and 2 ≤ k ≤ frames.
std::vector<int> least_cost_keys(int frames, int k, int max_segment,
                                 const std::function<void(int, std::vector<double>&)>& costs_from);

}  // namespace mocapkf::keyframes
