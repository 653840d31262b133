#pragma once
// Degree arithmetic for rotation channels: wrapping differences and unwrapping curves in time.
#include "motion/clip.hpp"

namespace mocapkf::eval {

// `degrees` moved into (−180, 180] by whole turns.
double wrap_degrees(double degrees);

// Throws std::invalid_argument unless the skeleton's channel lists cover exactly the clip's columns.
void check_channel_columns(const motion::Clip& clip);

// The clip's channel values with every rotation channel unwrapped along time: each step from
// frame t − 1 to t becomes the shortest turn (a 179° → −179° step is +2°, so the curve goes on
// to 181°). Rows differ from the stored ones by whole turns only; position channels are copied.
motion::ChannelMatrix unwrap_rotation_channels(const motion::Clip& clip);

}  // namespace mocapkf::eval
