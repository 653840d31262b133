#pragma once
// The repair of budget's greedy key set: a bounded shortest path where one key counts.
#include <vector>

#include "eval/reconstruct.hpp"
#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

// Where the repair runs and how far it looks (budget_repair.cpp says why these values).
struct RepairLimits {
  // Greedy answers of at most this many keys (one key over is more than 5 %), in clips of at most
  // max_frames: the search over every frame, each start's scan stopped after give_up infeasible
  // ends in a row (about T · give_up checks on an active clip; a slow one, whose ends are feasible
  // up to twice greedy's longest segment, pays for each: up to 11× greedy's time at 3,000 frames,
  // docs/animation.md).
  int scan_keys = 20;
  int max_frames = 3000;
  int give_up = 16;
  // Greedy answers of at most this many keys (two keys over are more than 5 %): the search over
  // the frames within window frames of greedy's keys, a segment spanning at most two of greedy's.
  int window_keys = 41;
  int window = 3;
};

// The fewest keys a breadth-first search over the segments within `tolerance` (budget's
// SegmentChecker: cm when the unit is known, else % of height) finds among the candidates
// `limits` gives `greedy` (ascending, the clip's first and last frame included); `greedy` itself
// when it is outside the limits or the search finds no fewer keys. So it never returns more keys
// than `greedy`, and every segment of what it returns was checked: the tolerance holds. Its
// checks are not recorded into input.segment_errors (most are of segments it does not keep).
std::vector<int> repair_keys(const SelectionInput& input, eval::Interpolation interpolation, double tolerance,
                             const std::vector<int>& greedy, RepairLimits limits = {});

}  // namespace mocapkf::keyframes
