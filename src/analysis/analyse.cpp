#include "analysis/analyse.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "motion/fk.hpp"

namespace mocapkf::analysis {

motion::Clip analysed_frames(const motion::Clip& clip, bool keep_tpose, int& first_frame, int* blend_frames) {
  const motion::InsertedPose inserted = keep_tpose ? motion::InsertedPose{} : motion::detect_inserted_pose(clip);
  first_frame = inserted.skipped();
  if (blend_frames) *blend_frames = inserted.blend_frames;
  if (first_frame == 0) return clip;
  std::vector<int> rest(static_cast<std::size_t>(clip.frames() - first_frame));
  std::iota(rest.begin(), rest.end(), first_frame);
  return motion::select_frames(clip, rest);
}

ClipAnalysis analyse_clip(const motion::Clip& input, const AnalysisOptions& options) {
  ClipAnalysis result;
  result.file_frames = input.frames();
  const motion::Clip clip = analysed_frames(input, options.keep_tpose, result.first_frame, &result.blend_frames);
  result.frames = clip.frames();
  if (result.frames < 2)
    throw std::runtime_error("clip has " + std::to_string(result.frames) + " frame(s) to analyse; key frames need at least 2");

  result.height = motion::skeleton_height(clip.skeleton);
  if (!(result.height > 0.0)) throw std::runtime_error("skeleton has zero height in its rest pose");

  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  features::FeatureCurve curve = features::compute_curve(clip.skeleton, positions, result.height, options.curve);
  result.explained_variance = curve.explained_variance;
  result.approximated_roles = curve.approximated_roles;

  const keyframes::SelectionInput selection{clip, positions, curve, result.height};
  keyframes::SelectorParams params = options.params;

  // Methods that need K and were given none take the amplitude method's K (the paper's Table 3
  // compares every method at the compression ratio the amplitude method chose).
  std::vector<std::string> order = options.methods;
  const bool needs_default_k =
      !params.k && std::any_of(order.begin(), order.end(), [](const std::string& m) {
        return keyframes::make_selector(m)->requires_k();
      });
  std::optional<std::vector<int>> amplitude_keys;
  if (needs_default_k) {
    amplitude_keys = keyframes::make_amplitude_selector()->select(selection, params);
  }

  for (const std::string& name : order) {
    const auto selector = keyframes::make_selector(name);
    keyframes::SelectorParams method_params = params;
    if (selector->requires_k() && !method_params.k) method_params.k = static_cast<int>(amplitude_keys->size());
    MethodResult method;
    method.method = name;
    method.keyframes = (name == "amplitude" && amplitude_keys && !params.k) ? *amplitude_keys
                                                                             : selector->select(selection, method_params);
    method.params = selector->parameters(method_params);
    method.params["interp"] = std::string(eval::to_string(params.interpolation));
    method.metrics = eval::measure(clip, positions, method.keyframes, params.interpolation, result.height);
    result.methods.push_back(std::move(method));
  }

  if (!options.keep_curve) {
    curve.distances.resize(0, 0);
    curve.projected.resize(0);
    curve.smoothed.resize(0);
  }
  result.curve = std::move(curve);
  return result;
}

}  // namespace mocapkf::analysis
