#pragma once
// One clip's whole analysis: T-pose handling, FK, feature curve, every requested method's key
// frames and their metrics. Pure and single-threaded; batch/ runs many of these in parallel.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/metrics.hpp"
#include "features/curve.hpp"
#include "keyframes/selector.hpp"
#include "motion/clip.hpp"

namespace mocapkf::analysis {

struct AnalysisOptions {
  std::vector<std::string> methods{"amplitude", "uniform"};
  keyframes::SelectorParams params;  // params.k unset: methods that need K use amplitude's K
  features::CurveOptions curve;
  bool keep_tpose = false;           // analyse an inserted T-pose frame 0 too
  bool keep_curve = false;           // keep FeatureCurve::distances etc. (plots); else summary only
};

struct MethodResult {
  std::string method;
  nlohmann::json params;       // what the selector reports it used, plus "interp"
  std::vector<int> keyframes;  // indices into the analysed frames
  eval::Metrics metrics;
};

struct ClipAnalysis {
  int file_frames = 0;      // frames in the file
  int first_frame = 0;      // frames left out at the start: an inserted T-pose and its blend-in
  int blend_frames = 0;     // of those, the blend-in frames after the T-pose
  int frames = 0;           // frames analysed (file_frames − first_frame)
  double height = 0.0;      // skeleton height, file units
  double explained_variance = 0.0;
  std::vector<std::string> approximated_roles;
  features::FeatureCurve curve;  // full only with keep_curve; candidates are always kept
  std::vector<MethodResult> methods;
};

// Throws std::invalid_argument for an unknown method or unusable parameters, and
// std::runtime_error for a clip that cannot be analysed (e.g. fewer than 2 frames).
ClipAnalysis analyse_clip(const motion::Clip& clip, const AnalysisOptions& options);

// The clip actually analysed: `clip` without its inserted T-pose frame and blend-in unless
// keep_tpose. `first_frame` receives the frames left out, `blend_frames` (if given) the blend-in.
motion::Clip analysed_frames(const motion::Clip& clip, bool keep_tpose, int& first_frame, int* blend_frames = nullptr);

}  // namespace mocapkf::analysis
