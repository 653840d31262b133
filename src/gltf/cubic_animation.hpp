#pragma once
// The cubic rebuild of a clip's key frames (--interp cubic, eval::cubic_curves) as a glTF
// CUBICSPLINE animation: the same key values and fitted tangents, rescaled to per second.
#include <vector>

#include "gltf/animation.hpp"
#include "motion/clip.hpp"

namespace mocapkf::gltf {

// A CubicSpline animation of `keys` of `analysed` whose playback (gltf::play) is the cubic rebuild:
// exact (to rounding) for joints with three rotation channels about an Euler order, one rotation
// channel, or only position channels. A joint with two rotation channels (ASF bones such as
// rradius) is the product of two cubic curves, which no single sampler holds: it gets the product's
// key values and its end derivatives (so it matches at the keys and leaves them with the right
// slope), and playback_error measures the rest. Throws std::invalid_argument for a joint whose
// rotation channels are no Euler order (their per-channel Euler curves have no glTF sampler).
Animation cubic_animation(const motion::Clip& analysed, const std::vector<int>& keys, int first_frame);

}  // namespace mocapkf::gltf
