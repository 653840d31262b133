#include "analysis/analyse.hpp"

#include <algorithm>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "eval/interpolator.hpp"
#include "motion/fk.hpp"
#include "text/json_text.hpp"

namespace mocapkf::analysis {

namespace {

// The frames analysed_frames() leaves out at the start (its `first_frame`).
int frames_left_out(const motion::Clip& clip, bool keep_tpose, int* blend_frames) {
  const motion::InsertedPose inserted = keep_tpose ? motion::InsertedPose{} : motion::detect_inserted_pose(clip);
  if (blend_frames) *blend_frames = inserted.blend_frames;
  return inserted.skipped();
}

motion::Clip frames_from(const motion::Clip& clip, int first_frame) {
  std::vector<int> rest(static_cast<std::size_t>(clip.frames() - first_frame));
  std::iota(rest.begin(), rest.end(), first_frame);
  return motion::select_frames(clip, rest);
}

}  // namespace

motion::Clip analysed_frames(const motion::Clip& clip, bool keep_tpose, int& first_frame, int* blend_frames) {
  first_frame = frames_left_out(clip, keep_tpose, blend_frames);
  return first_frame == 0 ? clip : frames_from(clip, first_frame);
}

motion::Clip analysed_frames(motion::Clip&& clip, bool keep_tpose, int& first_frame, int* blend_frames) {
  first_frame = frames_left_out(clip, keep_tpose, blend_frames);
  return first_frame == 0 ? std::move(clip) : frames_from(clip, first_frame);
}

namespace {

bool needs_default_k_run(const AnalysisOptions& options) {
  return !options.params.k && std::any_of(options.methods.begin(), options.methods.end(), [](const std::string& m) {
    return keyframes::find_method(m).k == keyframes::KUse::Required;
  });
}

}  // namespace

std::vector<std::string> methods_selected(const AnalysisOptions& options) {
  std::vector<std::string> out = options.methods;
  const std::string default_k(keyframes::DefaultKMethod::info.id);
  if (needs_default_k_run(options) && std::find(out.begin(), out.end(), default_k) == out.end())
    out.push_back(default_k);
  return out;
}

std::string params_key(const AnalysisOptions& options) {
  const keyframes::Params& p = options.params;
  nlohmann::json key;
  key["methods"] = options.methods;
  key["k"] = p.k ? nlohmann::json(*p.k) : nlohmann::json(nullptr);
  // The run's interpolation; a method rebuilt otherwise (budget by default) says so in its settings,
  // so an all-linear run keeps the key it had before methods had interpolations of their own.
  const eval::Interpolation run_interpolation = p.interpolation.value_or(eval::Interpolation::Linear);
  key["interp"] = std::string(eval::to_string(run_interpolation));
  AnalysisOptions::keyed_fields(options, [&](auto field) { key[std::string(field.key)] = field.value; });
  nlohmann::json& settings = key["settings"] = nlohmann::json::object();
  for (const std::string& m : methods_selected(options)) {
    settings[m] = keyframes::parameters_json(m, p);
    if (const eval::Interpolation own = keyframes::interpolation_for(m, p); own != run_interpolation)
      settings[m]["interp"] = std::string(eval::to_string(own));
    // Only from revision 2 on, so a key written before revisions existed stays valid for the
    // methods that have not changed since.
    if (const int revision = keyframes::find_method(m).revision; revision > 1) key["revisions"][m] = revision;
  }
  return text::json_text(key);  // nlohmann::json objects keep keys sorted: the dump is canonical
}

ClipAnalysis analyse_clip(const motion::Clip& input, const AnalysisOptions& options) {
  ClipAnalysis result;
  result.file_frames = input.frames();
  const motion::Clip clip = analysed_frames(input, options.keep_tpose, result.first_frame, &result.blend_frames);
  result.frames = clip.frames();
  if (result.frames < 2)
    throw std::runtime_error("clip has " + std::to_string(result.frames) +
                             " frame(s) to analyse; key frames need at least 2");

  result.height = motion::skeleton_height(clip.skeleton);
  if (!(result.height > 0.0)) throw std::runtime_error("skeleton has zero height in its rest pose");

  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  features::FeatureCurve curve = features::compute_curve(clip.skeleton, positions, result.height, options.curve);
  result.explained_variance = curve.explained_variance;
  result.approximated_roles = curve.approximated_roles;

  for (const std::string& name : options.methods) keyframes::check_runnable(name, options.params);
  // What the methods rebuilding under one interpolation share, made once per interpolation used:
  // the key values, and budget's verified segments (measured without FK of its rebuild again).
  struct Rebuild {
    eval::KeyValues key_values;
    eval::SegmentErrors segment_errors;
    keyframes::SelectionInput selection;
  };
  std::vector<std::unique_ptr<Rebuild>> rebuilds;
  auto rebuild_for = [&](const std::string& name) -> Rebuild& {
    const eval::Interpolation interpolation = keyframes::interpolation_for(name, options.params);
    for (const auto& r : rebuilds)
      if (r->key_values.interpolation == interpolation) return *r;
    // The unwrapped values of an interpolation already made are this one's too (eval::KeyValues).
    auto r = std::unique_ptr<Rebuild>(
        new Rebuild{rebuilds.empty() ? eval::KeyValues(clip, interpolation)
                                     : eval::KeyValues(clip, interpolation, rebuilds.front()->key_values),
                    eval::SegmentErrors(interpolation),
                    {clip, positions, curve, result.height, nullptr, nullptr}});
    r->selection.key_values = &r->key_values;
    r->selection.segment_errors = &r->segment_errors;
    rebuilds.push_back(std::move(r));
    return *rebuilds.back();
  };

  // Methods that need K and were given none take the default-K method's count. Each distinct
  // (method, K) is selected once: that method's own run is the one that set the default.
  using DefaultK = keyframes::DefaultKMethod;
  struct Selected {
    std::string method;
    std::optional<int> k;
    std::vector<int> keys;
  };
  std::vector<Selected> selected;
  auto keys_of = [&](const std::string& name, const keyframes::Params& params) -> const std::vector<int>& {
    const bool uses_k = keyframes::find_method(name).k != keyframes::KUse::None;
    const std::optional<int> k = uses_k ? params.k : std::nullopt;
    for (const Selected& s : selected)
      if (s.method == name && s.k == k) return s.keys;
    selected.push_back({name, k, keyframes::select(name, rebuild_for(name).selection, params)});
    return selected.back().keys;
  };
  const bool needs_default_k = needs_default_k_run(options);
  const std::optional<int> default_k =
      needs_default_k
          ? std::optional<int>(static_cast<int>(keys_of(std::string(DefaultK::info.id), options.params).size()))
          : std::nullopt;

  for (const std::string& name : options.methods) {
    keyframes::Params params = options.params;
    if (keyframes::find_method(name).k == keyframes::KUse::Required && !params.k) params.k = default_k;
    MethodResult method;
    method.method = name;
    method.keyframes = keys_of(name, params);
    method.params = keyframes::parameters_json(name, params);
    Rebuild& rebuild = rebuild_for(name);
    method.params["interp"] = std::string(eval::to_string(rebuild.key_values.interpolation));
    method.metrics = eval::measure(clip, positions, method.keyframes, rebuild.key_values.interpolation, result.height,
                                   &rebuild.key_values, &rebuild.segment_errors);
    result.methods.push_back(std::move(method));
  }

  std::vector<std::vector<int>> keys;
  for (const MethodResult& m : result.methods) keys.push_back(m.keyframes);
  result.assets = make_assets(clip.skeleton, positions, curve, keys, result.height);

  if (!options.keep_curve) {
    curve.distances.resize(0, 0);
    curve.projected.resize(0);
    curve.smoothed.resize(0);
  }
  result.curve = std::move(curve);
  return result;
}

std::string interpolation_name(const nlohmann::json& params) {
  if (params.is_object())
    if (const auto it = params.find("interp"); it != params.end() && it->is_string()) return it->get<std::string>();
  return "linear";
}

std::string method_with_interpolation(const std::string& method, const std::string& interp) {
  return interp.empty() || interp == "linear" ? method : method + "/" + interp;
}

}  // namespace mocapkf::analysis
