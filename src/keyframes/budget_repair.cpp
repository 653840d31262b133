// Greedy reach is not the exact minimum because a segment's feasibility is not monotone in its
// end (under cubic least of all: the tangents are refitted for every end): from one start,
// segments of 7 frames and of 15 can be feasible and every length between them not, and the
// key greedy places short of such a gap can cost a key later. Where K is small that one key is
// more than the 5 % the budget promises; the exact shortest path finds it, at O(T²) checks.
// Scanning each start's ends only up to a run of infeasible ones bounds that at about T · give_up
// checks where long segments fail (not on slow clips, whose long ends are feasible):
// on 6 short CMU clips at 1 and 0.5 (12 cases, greedy over the minimum in 8), give_up 16 found
// the exact minimum in all 12 (8 in 11, 4 in 5) at 5–10× greedy's CPU time, so it runs only
// where one key counts. Where two do, the search near greedy's keys (2–3× greedy's time; alone
// it found 6 of the 12) is enough.
#include "keyframes/budget_repair.hpp"

#include <algorithm>

#include "keyframes/exact.hpp"
#include "keyframes/segment_check.hpp"

namespace mocapkf::keyframes {

namespace {

// Every frame a candidate, a segment at most twice greedy's longest (and a gap) long.
void every_frame(const std::vector<int>& greedy, int give_up, std::vector<int>& candidates,
                 std::vector<std::size_t>& last_end) {
  const int frames = greedy.back() + 1;
  int longest = 0;
  for (std::size_t i = 1; i < greedy.size(); ++i) longest = std::max(longest, greedy[i] - greedy[i - 1]);
  for (int t = 0; t < frames; ++t) {
    candidates.push_back(t);
    last_end.push_back(static_cast<std::size_t>(std::min(frames - 1, t + 2 * longest + give_up)));
  }
}

// The frames within w of a greedy key; a candidate c is in the windows of the keys g_i with
// g_i − w ≤ c, and from the last of them, i, its segments end at most in g_{i+2}'s window. So
// greedy's own segments are among them.
void near_greedy(const std::vector<int>& greedy, int w, std::vector<int>& candidates,
                 std::vector<std::size_t>& last_end) {
  const int last = greedy.back();
  for (const int g : greedy)
    for (int t = std::max(0, g - w); t <= std::min(last, g + w); ++t)
      if (candidates.empty() || t > candidates.back()) candidates.push_back(t);
  std::size_t i = 0, end = 0;
  for (const int c : candidates) {
    while (i + 1 < greedy.size() && greedy[i + 1] - w <= c) ++i;
    const int limit = std::min(last, greedy[std::min(greedy.size() - 1, i + 2)] + w);
    while (end + 1 < candidates.size() && candidates[end + 1] <= limit) ++end;
    last_end.push_back(end);
  }
}

}  // namespace

std::vector<int> repair_keys(const SelectionInput& input, eval::Interpolation interpolation, double tolerance,
                             const std::vector<int>& greedy, RepairLimits limits) {
  const int keys_in = static_cast<int>(greedy.size());
  if (keys_in < 3) return greedy;  // nothing to drop
  const int frames = greedy.back() + 1;
  std::vector<int> candidates;
  std::vector<std::size_t> last_end;
  int give_up = 0;  // the search near greedy's keys scans every end it has
  if (keys_in <= limits.scan_keys && frames <= limits.max_frames) {
    every_frame(greedy, limits.give_up, candidates, last_end);
    give_up = limits.give_up;
  } else if (keys_in <= limits.window_keys) {
    near_greedy(greedy, limits.window, candidates, last_end);
  } else {
    return greedy;
  }
  SegmentChecker checker(input, interpolation, tolerance);
  const std::vector<int> keys = exact::shortest_key_path(checker, candidates, last_end, give_up);
  // Ties keep greedy's own set: the repair changes keys only where it saves one.
  return !keys.empty() && keys.size() < greedy.size() ? keys : greedy;
}

}  // namespace mocapkf::keyframes
