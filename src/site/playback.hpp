#pragma once
// The player's motion: the original clip and each method's reconstruction, joint positions
// sampled at up to `max_fps`, from the library file (site/ internal).
#include <string>

#include "report/svg.hpp"
#include "site/site.hpp"

namespace mocapkf::site {

// play/<slug>.js: `window.MKF_PLAY = {...}`. Throws std::runtime_error when the source cannot be
// read or no longer matches the index (frame count).
std::string playback_js(const ClipPage& page, double max_fps, const report::Camera& camera);

}  // namespace mocapkf::site
