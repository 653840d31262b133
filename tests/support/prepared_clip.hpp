#pragma once
// A clip and everything a key-frame method needs, kept alive together, for the selector tests.
#include <utility>
#include <vector>

#include "eval/metrics.hpp"
#include "features/curve.hpp"
#include "keyframes/method.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::testing {

struct PreparedClip {
  motion::Clip clip;
  motion::ClipPositions positions;
  double height;
  features::FeatureCurve curve;  // empty unless asked for: amplitude and saliency read it

  explicit PreparedClip(motion::Clip c, bool with_curve = false)
      : clip(std::move(c)),
        positions(motion::forward_kinematics(clip)),
        height(motion::skeleton_height(clip.skeleton)) {
    if (with_curve) curve = features::compute_curve(clip.skeleton, positions, height);
  }
  keyframes::SelectionInput input() const { return {clip, positions, curve, height}; }
  eval::Metrics measure(const std::vector<int>& keys,
                        eval::Interpolation interpolation = eval::Interpolation::Linear) const {
    return eval::measure(clip, positions, keys, interpolation, height);
  }
  // The worst joint error in a budget tolerance's unit: cm when the unit is known, else % of height.
  double worst(const std::vector<int>& keys, eval::Interpolation interpolation) const {
    const eval::Metrics m = measure(keys, interpolation);
    return clip.skeleton.unit_to_cm > 0.0 ? m.pos_max_cm : m.pos_max_pct;
  }
};

}  // namespace mocapkf::testing
