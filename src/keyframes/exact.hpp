#pragma once
// Exact references to measure the fast selectors against (docs/evaluation.md): slow, but exact.
#include <vector>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes::exact {

// The fewest key frames keeping every joint within `tolerance` (cm when the unit is known, else
// % of height): breadth-first search over the segments [a, b] with b − a ≤ max_segment (0: any
// length) that the budget's SegmentChecker accepts, so the shortest path over every feasible
// segment. Worst case O(T² · L) FK frames; in practice each rejected segment costs 1–2 frames.
// `frames_checked` (if given) receives the FK frames the checks took.
std::vector<int> fewest_keys(const SelectionInput& input, eval::Interpolation interpolation, double tolerance,
                             int max_segment = 0, long long* frames_checked = nullptr);

// Exactly k key frames of least total joint-position error (Σ over frames and joints of the
// Euclidean distance, so also least pos_mean) among sets whose gaps are ≤ max_segment:
// the optimal DP with each segment's cost measured by interpolation and FK of its frames,
// O(T · max_segment²) FK frames. For short clips only.
std::vector<int> least_position_error_keys(const SelectionInput& input, eval::Interpolation interpolation, int k,
                                           int max_segment);

}  // namespace mocapkf::keyframes::exact
