#pragma once
// Pictures of a clip's analysis, as standalone SVG documents a browser renders.
#include <string>
#include <vector>

#include "analysis/analyse.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::report {

struct CurvePlotOptions {
  std::string title;            // usually the clip's file name
  bool with_distances = false;  // the nine raw distances in small panels under the curve
  int width = 960;
};

// The paper's Fig. 2: the smoothed feature curve (and the unsmoothed one, faint), the
// candidates (circles) and the final key frames (asterisks) of `method` (index into
// analysis.methods), with axes, ticks, legend and title. `analysis` must have been computed with
// keep_curve = true.
std::string feature_curve_svg(const analysis::ClipAnalysis& analysis, std::size_t method,
                              double frame_time, const CurvePlotOptions& options);

// A strip of stick figures, one per key frame (front view, the skeleton's X–Y plane), each
// labelled with its frame number and time: the clip at a glance.
std::string key_poses_svg(const motion::Clip& clip, const std::vector<int>& keyframes, const std::string& title,
                          int max_poses = 24);

// Escapes &, <, >, " for SVG text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace mocapkf::report
