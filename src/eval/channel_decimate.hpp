#pragma once
// The per-channel curve simplifier that animation packages ship (Blender's F-curve Decimate in
// its error-margin mode, Maya's Simplify Curve), as a baseline for whole-pose key frames: every
// channel keeps its own keys. Between two keys of a channel the curve is a cubic Hermite whose two
// tangents are fitted by least squares to that channel's frames in between (the curve model of
// `--interp cubic`, per component). Keys are removed greedily, as Blender does: always the key
// whose removal gives the merged segment the least worst-frame error, the merged segment refitted
// to the original frames, until no removal stays within the tolerance. Evaluation only: not a
// key-frame method of the index (its keys are per channel, not per pose).
#include <vector>

namespace mocapkf::eval::channel_decimate {

// One channel's greedy removal run to the end (two keys left), so that the keys at any tolerance
// come from it without running it again: at tolerance e the run stops at the first removal
// whose error exceeds e, so the keys are the frames not among the first removals(e) ones.
struct Reduction {
  int frames = 0;
  std::vector<int> removed;   // inner frames in the order the run removes them
  std::vector<double> error;  // [i]: the merged segment's worst |error| when removed[i] went
};

// `values`: the channel's `frames` values, `stride` apart (a column of a row-major matrix).
Reduction reduce(const double* values, int frames, int stride);

// The number of removals the run makes at `tolerance` (the first removal over it stops it).
int removals(const Reduction& reduction, double tolerance);

// The channel's keys (sorted; 0 and frames − 1 always) at `tolerance`.
std::vector<int> keys(const Reduction& reduction, double tolerance);

// The channel rebuilt from its own `keys` (sorted, first 0, last frames − 1): key frames keep
// their values, the frames between are the fitted Hermite of their segment. `out` takes
// `frames` values, `stride` apart (the same layout as `values`).
void rebuild(const double* values, int frames, int stride, const std::vector<int>& keys, double* out);

// The fitted Hermite of one segment [a, b] of a channel: value at frame t (a ≤ t ≤ b). Tangents
// per segment (the curve's slope times b − a) from the 2 × 2 least-squares normal equations over
// the frames strictly between a and b; a segment with fewer than two inner frames fits its one
// frame (or none) with the least change from the straight line (the chord's slope at both ends).
struct Segment {
  int a = 0, b = 0;
  double p0 = 0, p1 = 0, m0 = 0, m1 = 0;
  double at(int t) const;
};
Segment fit(const double* values, int stride, int a, int b);

}  // namespace mocapkf::eval::channel_decimate
