#pragma once
// Rebuilding every frame of a clip from its key frames.
#include <string_view>
#include <vector>

#include "motion/clip.hpp"

namespace mocapkf::eval {

// Raw: the literal reading of the paper (docs/table3.md): linear in the stored values, no
// unwrapping, and eq. 2 without the wrapped difference. Cubic: the fitted Hermite curves of
// docs/animation.md.
enum class Interpolation { Linear, Slerp, Raw, Cubic };
std::string_view to_string(Interpolation interpolation);  // "linear", "slerp", "raw", "cubic"
bool parse_interpolation(std::string_view text, Interpolation& out);

// T × C channel values rebuilt from `keys` (sorted, unique, first 0 and last T − 1).
// Linear: per channel, linear in time between the surrounding key frames; rotation channels are
// unwrapped first so a 179° → −179° step is 2°. Slerp: each joint's rotation (3 channels) as a
// quaternion, spherical interpolation, back to the joint's Euler order; positions linear. Raw:
// linear in the stored values as they are (a 179° → −179° step is a 358° sweep). Cubic: between
// two keys a cubic Hermite curve with tangents fitted by least squares to the segment's frames,
// on each joint's quaternion (normalised) and per position channel (eval/hermite.hpp). `shared`: the
// clip's KeyValues for this interpolation if the caller has them (eval/interpolator.hpp).
// `quaternions`, when given and the interpolation is cubic, receives every frame's quaternion
// tracks as well (T rows of Interpolator::rotations()'s width, Interpolator::frame with quaternions):
// what FK from quaternions takes, as the budget checker runs it.
struct KeyValues;
motion::ChannelMatrix reconstruct(const motion::Clip& clip, const std::vector<int>& keys, Interpolation interpolation,
                                  const KeyValues* shared = nullptr, motion::ChannelMatrix* quaternions = nullptr);

}  // namespace mocapkf::eval
