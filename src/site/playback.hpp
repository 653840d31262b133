#pragma once
// The player's motion: the original clip and each method's reconstruction, joint positions
// sampled at up to `max_fps`, from the library file (site/ internal).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "report/svg.hpp"
#include "site/site.hpp"

namespace mocapkf::site {

// play/<slug>.js: `window.MKF_PLAY = {...}`: the original motion and the rebuilds `player`
// carries. Throws std::runtime_error when the source cannot be read or no longer matches the
// index (frame count).
std::string playback_js(const ClipPage& page, double max_fps, const report::Camera& camera,
                        const PlayerOptions& player = {});

// Every how many frames the player keeps one, for a file of `fps` frames a second and a player of
// at most `max_fps`: the fewest that keep the rate within max_fps, read to 0.1 %, because a
// file's frame time is printed rounded (CMU's 0.00833333 s is 120.00005 fps, which would
// otherwise give every 5th frame at 30 fps, and every 9th at 15).
int playback_step(double fps, double max_fps);

// The player's encoding of quantised positions: analysis::pack_positions (Linear prediction,
// minus `reference` when given) as base64 text, which clip.js decodes (MKF_UNPACK).
std::string pack_positions(const std::vector<std::int16_t>& values, std::size_t width,
                           const std::vector<std::int16_t>* reference = nullptr);
// The inverse. Throws std::invalid_argument for text that is not such an encoding of `count` values.
std::vector<std::int16_t> unpack_positions(std::string_view text, std::size_t count, std::size_t width,
                                           const std::vector<std::int16_t>* reference = nullptr);

}  // namespace mocapkf::site
