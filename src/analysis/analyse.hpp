#pragma once
// One clip's whole analysis: T-pose handling, FK, feature curve, every requested method's key
// frames and their metrics. Pure and single-threaded; batch/ runs many of these in parallel.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/assets.hpp"
#include "eval/metrics.hpp"
#include "features/curve.hpp"
#include "keyframes/methods.hpp"
#include "meta/option_field.hpp"
#include "motion/clip.hpp"

namespace mocapkf::analysis {

struct AnalysisOptions {
  // The paper's method (kept for reproduction), the baseline, ours at the paper's K, and the
  // fewest keys within the default budget: what `index` stores unless told otherwise.
  std::vector<std::string> methods{"amplitude", "uniform", "nearopt", "budget"};
  keyframes::Params params;  // params.k unset: methods that need K use the default-K method's K
  features::CurveOptions curve;
  bool keep_tpose = false;  // analyse an inserted T-pose frame 0 too
  bool keep_curve = false;  // keep FeatureCurve::distances etc. (plots); else summary only

  // The options params_key holds under their own names, besides the methods, K, the
  // interpolation and the methods' settings: every curve option, and keep_tpose.
  template <class O, class F>
  static constexpr void keyed_fields(O& o, F&& f) {
    features::CurveOptions::fields(o.curve, f);
    f(meta::OptionField{"keep_tpose", o.keep_tpose, "analyse an inserted T-pose frame 0 too"});
  }
};

struct MethodResult {
  std::string method;
  nlohmann::json params;       // what the selector reports it used, plus "interp"
  std::vector<int> keyframes;  // indices into the analysed frames
  eval::Metrics metrics;
};

struct ClipAnalysis {
  int file_frames = 0;   // frames in the file
  int first_frame = 0;   // frames left out at the start: an inserted T-pose and its blend-in
  int blend_frames = 0;  // of those, the blend-in frames after the T-pose
  int frames = 0;        // frames analysed (file_frames − first_frame)
  double height = 0.0;   // skeleton height, file units
  double explained_variance = 0.0;
  std::vector<std::string> approximated_roles;
  features::FeatureCurve curve;  // full only with keep_curve; candidates are always kept
  std::vector<MethodResult> methods;
  ClipAssets assets;  // key poses and a thinned curve, for browsing (see assets.hpp)
};

// Methods run in the order given; each is selected once (the default-K method's keys are reused
// when it is also asked for). Throws std::invalid_argument for an unknown method or unusable
// parameters, and
// std::runtime_error for a clip that cannot be analysed (e.g. fewer than 2 frames).
ClipAnalysis analyse_clip(const motion::Clip& clip, const AnalysisOptions& options);

// The methods whose selections determine the result: `options.methods`, plus the default-K
// method when one of them needs K and none is given.
std::vector<std::string> methods_selected(const AnalysisOptions& options);

// The canonical JSON of what determines a clip's analysis: equal keys mean a re-run would
// produce the same rows, so an unchanged file can be skipped. Holds every setting of every
// method in methods_selected, so a new setting changes the key without being named here, and
// each one's revision (MethodInfo::revision), so a changed algorithm re-analyses its clips.
std::string params_key(const AnalysisOptions& options);

// The interpolation a method result's parameters record (MethodResult::params, as stored in the
// index): their "interp", or "linear" for parameters without one (rows from before methods
// recorded it). The name as stored, even one this build does not know: tables show it as it is.
std::string interpolation_name(const nlohmann::json& params);

// "budget/cubic": a method and its interpolation, as every table and page that shows both names
// them; a method under linear is its plain name (their notes say so). Two characters shorter than
// "budget (cubic)", which kept the CLI's clip list within a 76-column terminal.
std::string method_with_interpolation(const std::string& method, const std::string& interp);

// The clip actually analysed: `clip` without its inserted T-pose frame and blend-in unless
// keep_tpose. `first_frame` receives the frames left out, `blend_frames` (if given) the blend-in.
motion::Clip analysed_frames(const motion::Clip& clip, bool keep_tpose, int& first_frame, int* blend_frames = nullptr);
// The same, taking `clip` over instead of copying it when nothing is left out.
motion::Clip analysed_frames(motion::Clip&& clip, bool keep_tpose, int& first_frame, int* blend_frames = nullptr);

}  // namespace mocapkf::analysis
