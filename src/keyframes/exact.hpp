#pragma once
// Exact references to measure the fast selectors against (docs/evaluation.md): slow, but exact.
#include <vector>

#include <optional>

#include "keyframes/budget.hpp"
#include "keyframes/method.hpp"
#include "keyframes/segment_check.hpp"

namespace mocapkf::keyframes {

// 'budget-exact': the exact fewest key frames within the tolerance, to measure 'budget' against.
struct BudgetExact {
  static constexpr MethodInfo info{"budget-exact",
                                   "the exact fewest key frames within --budget (shortest path; slow, a bound)",
                                   KUse::None, Role::Bound, 1,
                                   // budget's bound: under budget's interpolation
                                   Budget::info.interpolation};
  struct Settings {
    std::optional<double> budget = kDefaultBudget;  // as budget's: cm when the unit is known, else % of height
    int max_segment = 0;                            // longest segment searched, frames; 0: any length
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"budget", x.budget, "budget",
              "max joint-position error, cm (if the file's unit is known) else % of height"});
      f(Field{"max_segment", x.max_segment, "", "longest segment searched, frames (0 = any)"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes

namespace mocapkf::keyframes::exact {

// The fewest key frames from candidates.front() to candidates.back() (ascending frames) through
// segments [candidates[i], candidates[j]] with i < j ≤ last_end[i] that `checker` accepts:
// breadth first, each candidate taken by the first layer that reaches it (the earliest start
// in that layer). Empty when no such path exists. Every segment of the answer was checked.
// `give_up` > 0 stops a start's scan after that many infeasible ends in a row (ends reached
// already are skipped, not counted): a bound on the work, no longer the exact shortest path.
std::vector<int> shortest_key_path(SegmentChecker& checker, const std::vector<int>& candidates,
                                   const std::vector<std::size_t>& last_end, int give_up = 0);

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
