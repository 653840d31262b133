#pragma once
// The curves of --interp cubic for a clip and its key frames, laid out as an animation file stores
// them (a glTF 2.0 CUBICSPLINE sampler: per key an in-tangent, a value and an out-tangent).
// Evaluating them as eval/hermite.hpp says (rotation tracks normalised) gives what
// Interpolator::frame computes: the same fit, taken from the same Interpolator::set_segment.
#include <vector>

#include "eval/rotation_tracks.hpp"
#include "motion/clip.hpp"

namespace mocapkf::eval {

struct KeyValues;

struct CubicCurves {
  std::vector<int> keys;              // frame numbers, sorted, first 0 and last T − 1
  double frame_time = 0.0;            // seconds per frame, so key k plays at keys[k] · frame_time
  std::vector<RotationTrack> tracks;  // rotation_tracks(skeleton, true)
  // K × C: every channel's key values (rotation channels unwrapped along time, what a key holds).
  // (K − 1) × C: per segment k (keys[k] → keys[k + 1]) the channel's out-tangent at its start and
  // in-tangent at its end, per unit of s ∈ [0, 1] (divide by segment_seconds(k) for per second).
  // A channel that belongs to a rotation track is rebuilt from the track; its own curve only picks
  // which of the rotation's equivalent Euler triples its value is written as.
  motion::ChannelMatrix channel_values, channel_out, channel_in;
  // K × R (R = track_components(tracks)): the tracks' key values, every key's on the previous
  // key's side of the sphere (the first as rotation_track_values has it), so one value per key
  // serves both of its segments. (K − 1) × R: per segment the tangents on those signs, per unit of s.
  motion::ChannelMatrix rotation_values, rotation_out, rotation_in;

  double segment_seconds(int k) const {
    return (keys[static_cast<std::size_t>(k) + 1] - keys[static_cast<std::size_t>(k)]) * frame_time;
  }
};

// The cubic curves through `keys` (checked as reconstruct checks them). `shared`: the clip's cubic
// KeyValues if the caller has them.
CubicCurves cubic_curves(const motion::Clip& clip, const std::vector<int>& keys, const KeyValues* shared = nullptr);

}  // namespace mocapkf::eval
