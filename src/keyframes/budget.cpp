// The 'budget' selector: the fewest key frames keeping every joint within a position tolerance.
//
// A segment [a, b] is feasible when, rebuilt from a and b alone (the chosen interpolation), no
// frame between them has a joint further than the tolerance from its original position (after
// FK). reach(a), the farthest feasible end from a, is found by lengths growing by half up to an
// infeasible one, a walk down from it to the first feasible one, and then probes of up to two
// lengths past the first infeasible one. From the last key k, the next key is the frame a at or
// below reach(k) with the largest reach(a): reach(k) itself first (plain greedy), then the frames
// below it, downwards while a frame's segment to one past the best reach so far is feasible.
// When every segment inside a feasible one is feasible too, plain greedy reach is the exact
// minimum; real motion is close to that, and docs/evaluation.md gives the measured gap. Every
// segment used was checked frame by frame, so the tolerance always holds (worst case: every frame
// a key).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "keyframes/budget.hpp"
#include "keyframes/budget_repair.hpp"
#include "keyframes/segment_check.hpp"

namespace mocapkf::keyframes {

void Budget::Settings::validate() const {
  if (budget && (!std::isfinite(*budget) || *budget < 0.0))
    throw std::invalid_argument("budget: the tolerance " + std::to_string(*budget) + " must be a finite value >= 0");
}

std::vector<int> Budget::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  const motion::Clip& clip = input.clip;
  const int frames = clip.frames();
  SegmentChecker checker(input, request.interpolation, *settings.budget, input.segment_errors);
  const int last = frames - 1;
  // What the checks of the current start said, by length (1 feasible, 2 not): the search asks
  // some lengths twice (the slack below, after the walk down).
  std::vector<char> known_lengths(static_cast<std::size_t>(frames), 0);
  std::vector<int> asked;
  int known_start = -1;
  auto feasible = [&](int a, int length) {
    if (a != known_start) {
      for (const int l : asked) known_lengths[static_cast<std::size_t>(l)] = 0;
      asked.clear();
      known_start = a;
    }
    char& k = known_lengths[static_cast<std::size_t>(length)];
    if (k == 0) {
      k = checker.feasible(a, a + length) ? 1 : 2;
      asked.push_back(length);
    }
    return k == 1;
  };
  // A farthest length from a once `known` is feasible: lengths growing by half from `guess` up to
  // the first infeasible one, then down from it one at a time to the first feasible one. A
  // feasible probe costs a check of all its frames, an infeasible one mostly one frame's chain
  // (the frame that broke the probe above it), so walking down from above is cheaper than
  // bisecting (where half the probes pass), and it finds the longest feasible length below the
  // first infeasible one, not just some length with an infeasible one after it.
  auto gallop = [&](int a, int known, int guess) {
    const int remaining = last - a;
    int good = known;
    int bad = good;  // no infeasible length seen
    int probe = std::clamp(guess, good + 1, std::max(good + 1, remaining));
    while (good < remaining) {
      if (!feasible(a, probe)) {
        bad = probe;
        break;
      }
      good = probe;
      probe = std::min(good + std::max(1, good / 2), remaining);
    }
    while (bad - 1 > good && !feasible(a, bad - 1)) --bad;
    return std::max(good, bad - 1);
  };
  // Feasibility is not monotone: the interpolation error of a frame changes with both ends, so a
  // segment one or two frames longer than an infeasible one is often feasible again. So the end
  // also steps over up to kSlack − 1 infeasible lengths, and gallops on from any feasible one.
  // Measured on 14 CMU clips at 1 and 0.5 (docs/evaluation.md): K over the exact minimum went
  // from at most 1.125 to at most 1.036, at no measurable cost (most probes fail at the chain test).
  constexpr int kSlack = 3;
  auto farthest = [&](int a, int known, int guess) {
    int good = gallop(a, known, guess);
    for (int step = 2; step <= kSlack && good + step <= last - a; ++step)
      if (feasible(a, good + step)) {
        good = gallop(a, good + step, good + step + 1);
        step = 1;
      }
    return a + good;
  };

  std::vector<int> keys{0};
  int key = 0;                    // the last key placed
  int reach = farthest(0, 1, 2);  // its farthest feasible end
  while (reach < last) {
    // Among the frames the key can reach, the next key is the one that reaches farthest. The
    // farthest frame itself is tried first (plain greedy); a frame below it is worth a full look
    // only if its segment to one past the best reach so far is feasible, and the look goes down
    // only as long as that holds: trying every frame the key reaches saved 0.3 % of the keys on
    // 40 CMU clips for 9 % more checking.
    int next = reach;
    int best = farthest(reach, 1, reach - key);
    for (int a = reach - 1; a > key && best < last; --a) {
      if (!checker.feasible(a, best + 1)) break;
      if (!checker.feasible(key, a)) continue;  // not reachable from the key after all
      const int end = farthest(a, best + 1 - a, best + 1 - a);
      if (end > best) {
        best = end;
        next = a;
      }
    }
    keys.push_back(next);
    key = next;
    reach = best;
  }
  keys.push_back(last);
  return repair_keys(input, request.interpolation, *settings.budget, keys);
}

}  // namespace mocapkf::keyframes
