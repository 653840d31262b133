#pragma once
// The 'chord' selector's steps as plain functions, so each can be tested on a hand-made
// trajectory: key frames placed so that every joint's path is best followed by the straight
// chords between consecutive keys (docs/keyframes.md, "chord").
#include <vector>

#include "keyframes/method.hpp"
#include "keyframes/segment_cost.hpp"

namespace mocapkf::keyframes {

struct Chord {
  static constexpr MethodInfo info{"chord", "uniform keys moved to where straight chords follow the joint paths best",
                                   KUse::Required, Role::Ours};
  struct Settings {
    int max_sweeps = 50;  // local moves stop when a sweep moves no key, or after this many sweeps
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"max_sweeps", x.max_sweeps, "", "sweeps of local moves at most"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes

namespace mocapkf::keyframes::chord {

// Local refinement: each inner key in turn moves to the frame strictly between its two
// neighbours that minimises cost(previous, m) + cost(m, next) (a move must lower that sum by more
// than a 1e-12 share; otherwise the key stays; ties go to the earlier frame). A key is looked at
// again only after it or a neighbour moved. Stops when a sweep moves nothing or after
// `max_sweeps` sweeps; returns the sweeps run. Every move lowers the total cost, so the result is
// never worse than `keys` as given. `keys` must be sorted and unique; the first and last stay.
int refine(const Trajectory& u, std::vector<int>& keys, int max_sweeps);

}  // namespace mocapkf::keyframes::chord
