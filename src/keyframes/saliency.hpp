#pragma once
// Curve saliency (Bulut & Capin 2007) over the joint-position trajectory, as plain functions.
#include <vector>

#include <Eigen/Core>

#include "motion/fk.hpp"

namespace mocapkf::keyframes::saliency {

// Per-frame saliency of the trajectory whose point at frame t is row t of `positions` (all
// joints' x, y, z). For each scale σ (frames): G_σ(t) is the Gaussian-weighted mean of the
// points t − r .. t + r (r = ceil(3σ), weights exp(−k²/2σ²) normalised to sum 1), with the
// trajectory extended past each end by point reflection (p(−k) = 2p(0) − p(k)), so a straight
// stretch stays straight up to the ends; the scale's saliency is |G_σ(t) − G_2σ(t)|, divided by
// its maximum over the clip (scales with maximum 0 add nothing). The result is the sum over
// scales. σ below 0.5 frames is raised to 0.5. O(T · 3J · Σ r), no allocation per frame.
Eigen::VectorXd curve_saliency(const motion::ClipPositions& positions, const std::vector<double>& sigmas_frames);

// Exactly k frames (2 ≤ k ≤ saliency.size()): the first and last frame, then the most salient
// frames in decreasing order (ties: the earlier frame) that are at least `min_gap` frames from
// every frame already chosen; if that runs out before k, the most salient remaining frames
// regardless of the gap. Sorted.
std::vector<int> pick_salient(const Eigen::VectorXd& saliency, int k, int min_gap);

}  // namespace mocapkf::keyframes::saliency
