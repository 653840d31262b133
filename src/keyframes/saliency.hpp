#pragma once
// Curve saliency (Bulut & Capin 2007) over the joint-position trajectory, as plain functions.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "keyframes/method.hpp"
#include "motion/fk.hpp"

namespace mocapkf::keyframes {

struct Saliency {
  static constexpr MethodInfo info{"saliency",
                                   "curve saliency (Bulut & Capin): where the joint paths bend, across scales",
                                   KUse::Required, Role::Baseline};
  struct Settings {
    std::vector<double> sigmas_s{0.025, 0.05, 0.1, 0.2};  // Gaussian scales, seconds
    double min_gap_s = 0.05;                              // seconds kept between chosen peaks
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"sigmas_s", x.sigmas_s, "", "Gaussian scales (seconds)"});
      f(Field{"min_gap_s", x.min_gap_s, "min-gap", "merge key frames closer than this (seconds)"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes

namespace mocapkf::keyframes::saliency {

// Per-frame saliency of the trajectory whose point at frame t is row t of `positions` (all
// joints' x, y, z). For each scale σ (frames): G_σ(t) is a Gaussian-weighted mean of the points
// around t, computed as three successive moving averages whose widths give variance σ² as
// closely as odd widths allow (box_half_widths), with the trajectory extended past each end by
// point reflection (p(−k) = 2p(0) − p(k)) so a straight stretch stays straight up to the ends;
// the scale's saliency is |G_σ(t) − G_2σ(t)|, divided by its maximum over the clip (a scale
// whose maximum is 0 adds nothing). The result is the sum over scales. σ below 0.5 frames is
// raised to 0.5. O(T · 3J) per scale whatever σ; no allocation per frame.
Eigen::VectorXd curve_saliency(const motion::ClipPositions& positions, const std::vector<double>& sigmas_frames);

// Half widths (h, width 2h + 1) of the three box filters standing in for a Gaussian of σ frames:
// each width is wl or wl + 2 (wl odd) and the total variance Σ (w² − 1)/12 is the closest to σ².
std::array<int, 3> box_half_widths(double sigma);

// Exactly k frames (2 ≤ k ≤ saliency.size()): the first and last frame, then, in decreasing
// saliency (ties: the earlier frame), the local maxima of the saliency curve (findpeaks
// semantics) that are at least `min_gap` frames from every frame already chosen; then any
// frame that far; then, if the gap leaves fewer than k, the most salient remaining frames
// regardless of the gap. Sorted.
std::vector<int> pick_salient(const Eigen::VectorXd& saliency, int k, int min_gap);

}  // namespace mocapkf::keyframes::saliency
