#pragma once
// The 'chord' selector's steps as plain functions, so each can be tested on a hand-made
// trajectory: key frames placed so that every joint's path is best followed by the straight
// chords between consecutive keys (docs/keyframes.md, "chord").
#include <vector>

#include <Eigen/Core>

namespace mocapkf::keyframes::chord {

// A trajectory: row t is frame t, one column per coordinate (all joints' x, y, z).
using Trajectory = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Σ_{a<t<b} |u(t) − u(a) − (u(b) − u(a))·(t − a)/(b − a)|²: how far the frames strictly inside
// [a, b] lie from the chord between rows a and b, squared and summed over every column.
// O((b − a) · columns). 0 when b − a < 2.
double segment_cost(const Trajectory& u, int a, int b);

// The costs of every segment with one end fixed, computed in one pass: with `toward` > `from`,
// out[L] = segment_cost(u, from, from + L); with `toward` < `from`, out[L] =
// segment_cost(u, from − L, from); L = 0 … |toward − from| (out[0] = out[1] = 0). With τ = |t −
// from| and y = u(t) − u(from) the chord is β·τ, β = y(end)/L, and the cost is Σ|y|² − 2 β·Σ τy +
// |β|² Σ τ²; the three sums grow by one frame per step, so the pass is O(|toward − from| ·
// columns). `sum_ty` is workspace (resized to the column count).
void costs_from(const Trajectory& u, int from, int toward, std::vector<double>& out, std::vector<double>& sum_ty);

// Local refinement: each inner key in turn moves to the frame strictly between its two
// neighbours that minimises cost(previous, m) + cost(m, next) (a move must lower that sum by more
// than a 1e-12 share; otherwise the key stays; ties go to the earlier frame). A key is looked at
// again only after it or a neighbour moved. Stops when a sweep moves nothing or after
// `max_sweeps` sweeps; returns the sweeps run. Every move lowers the total cost, so the result is
// never worse than `keys` as given. `keys` must be sorted and unique; the first and last stay.
int refine(const Trajectory& u, std::vector<int>& keys, int max_sweeps);

}  // namespace mocapkf::keyframes::chord
