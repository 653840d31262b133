#pragma once
// The clip page's key poses as data (site/ internal): clip.js draws the strips from it on
// canvases, only the figures in view, instead of the page carrying every figure as SVG.
#include <string>

#include "report/svg.hpp"
#include "site/site.hpp"

namespace mocapkf::site {

// `window.MKF_POSES = {...};` for an inline <script>: every kept pose once (analysis::pack_poses,
// the index's own coding of them, as base64), the skeleton once, the clip's camera, and what
// the labels need (first file frame, fps). Empty when the clip has no stored poses.
std::string key_poses_js(const ClipPage& page, const report::Camera& camera);

}  // namespace mocapkf::site
