#pragma once
// 'budget': the fewest key frames keeping every joint within a position tolerance.
#include <optional>
#include <vector>

#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

// 1 cm (or 1 % of the skeleton height where the unit is unknown): below what a viewer notices
// on a full-body pose, so every indexed clip has a "fewest keys that look right" answer.
inline constexpr double kDefaultBudget = 1.0;

struct Budget {
  // Revision 2: the reach steps over up to two infeasible lengths (budget.cpp); 3: answers of few
  // keys repaired by a bounded shortest path (budget_repair.hpp); 4: the reach found by a walk
  // down from the first infeasible length, a shorter look-ahead. Cubic by default (its
  // interpolation is in the params key on its own).
  static constexpr MethodInfo info{
      "budget",   "the fewest key frames keeping every joint within --budget (greedy reach; cubic)",
      KUse::None, Role::Ours,
      4,          eval::Interpolation::Cubic};
  struct Settings {
    std::optional<double> budget =
        kDefaultBudget;  // max joint-position error: cm when the unit is known, else % of height
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"budget", x.budget, "budget",
              "max joint-position error, cm (if the file's unit is known) else % of height"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes
