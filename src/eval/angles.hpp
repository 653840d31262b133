#pragma once
// Degree arithmetic for rotation channels: wrapping differences and unwrapping curves in time.
#include "motion/clip.hpp"

namespace mocapkf::eval {

// `degrees` moved into (−180, 180] by whole turns.
inline double wrap_degrees(double degrees) {
  // degrees − 360·ceil((degrees − 180) / 360), rounding with the 1.5·2^52 trick instead of a
  // libm call: this runs for every rotation value of every method, so it must inline.
  constexpr double kRound = 6755399441055744.0;
  const double x = (degrees - 180.0) * (1.0 / 360.0);
  double n = (x + kRound) - kRound;  // nearest integer
  n += n < x ? 1.0 : 0.0;            // → ceiling (branch-free, so loops over it vectorise)
  return degrees - 360.0 * n;
}

// Throws std::invalid_argument unless the skeleton's channel lists cover exactly the clip's columns.
void check_channel_columns(const motion::Clip& clip);

// The clip's channel values with every rotation channel unwrapped along time: each step from
// frame t − 1 to t becomes the shortest turn (a 179° → −179° step is +2°, so the curve goes on
// to 181°). Rows differ from the stored ones by whole turns only; position channels are copied.
motion::ChannelMatrix unwrap_rotation_channels(const motion::Clip& clip);

}  // namespace mocapkf::eval
