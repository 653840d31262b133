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

// play/<slug>.js: `window.MKF_PLAY = {...}`. Throws std::runtime_error when the source cannot be
// read or no longer matches the index (frame count).
std::string playback_js(const ClipPage& page, double max_fps, const report::Camera& camera);

// The player's compact, lossless encoding of quantised positions (`values`: rows of `width`,
// one per sample), as base64 text. Each value is predicted from the two samples before it
// (2·x[t−1] − x[t−2]; x[t−1] for the second, 0 for the first), minus `reference` when given
// (the original motion, so a reconstruction costs only its error's changes). The residuals are
// zigzag-coded and bit-packed in blocks of 16: a 5-bit width, then that many bits per value, LSB
// first. clip.js decodes it (MKF_UNPACK); about a third of int16 in practice.
std::string pack_positions(const std::vector<std::int16_t>& values, std::size_t width,
                           const std::vector<std::int16_t>* reference = nullptr);
// The inverse. Throws std::invalid_argument for text that is not such an encoding of `count` values.
std::vector<std::int16_t> unpack_positions(std::string_view text, std::size_t count, std::size_t width,
                                           const std::vector<std::int16_t>* reference = nullptr);

}  // namespace mocapkf::site
