#include "source/reopen.hpp"

#include <string>
#include <utility>

#include "analysis/analyse.hpp"
#include "batch/scan.hpp"
#include "io/load.hpp"

namespace mocapkf::source {

namespace fs = std::filesystem;

std::string_view to_string(SourceState state) {
  switch (state) {
    case SourceState::Available: return "available";
    case SourceState::Missing: return "missing";
    case SourceState::Changed: return "changed";
  }
  return "missing";
}

namespace {

SourceState state_of(const db::ClipDetail& clip, const Source& source) {
  if (source.file.empty()) return SourceState::Missing;
  std::error_code ec;
  if (!source.asf.empty() && !fs::is_regular_file(source.asf, ec)) return SourceState::Missing;  // cannot be loaded
  std::int64_t size = 0, mtime_ns = 0;
  if (!batch::source_fingerprint(source.file, source.asf, size, mtime_ns)) return SourceState::Missing;
  return size == clip.size && mtime_ns == clip.mtime_ns ? SourceState::Available : SourceState::Changed;
}

// The run's T-pose rule, from the params key the clip was analysed with; a key without it (or
// not JSON) leaves it to the row: nothing was left out only when the T-pose was kept or absent.
bool kept_tpose(const db::ClipDetail& clip) {
  const nlohmann::json key = nlohmann::json::parse(clip.params_key, nullptr, /*allow_exceptions=*/false);
  if (key.is_object() && key.contains("keep_tpose") && key["keep_tpose"].is_boolean())
    return key["keep_tpose"].get<bool>();
  return clip.clip.first_frame == 0;
}

}  // namespace

Source locate(const db::ClipDetail& clip, const nlohmann::json& run_params, const std::optional<fs::path>& library) {
  Source source;
  if (library)
    source.root = *library;
  else if (run_params.is_object() && run_params.contains("dir") && run_params["dir"].is_string())
    source.root = run_params["dir"].get<std::string>();
  if (!source.root.empty()) {
    source.file = source.root / clip.clip.path;
    if (!clip.asf_path.empty()) source.asf = source.root / clip.asf_path;
  }
  source.state = state_of(clip, source);
  return source;
}

Reopened reopen(const db::ClipDetail& clip, const Source& source, Keep keep) {
  io::LoadOptions load;
  if (!source.asf.empty()) load.asf = source.asf;
  Reopened r;
  motion::Clip file = io::load_clip(source.file, load);
  if (keep == Keep::AnalysedOnly) {
    r.analysed = analysis::analysed_frames(std::move(file), kept_tpose(clip), r.first_frame);
  } else {
    r.analysed = analysis::analysed_frames(file, kept_tpose(clip), r.first_frame);
    r.file = std::move(file);
  }
  if (r.first_frame != clip.clip.first_frame || r.analysed.frames() != clip.analysed_frames)
    throw SourceMismatch(source.file.string() + ": has " + std::to_string(r.analysed.frames()) +
                         " frames to analyse from frame " + std::to_string(r.first_frame) + ", the index has " +
                         std::to_string(clip.analysed_frames) + " from frame " + std::to_string(clip.clip.first_frame) +
                         "; re-index it");
  return r;
}

eval::Interpolation stored_interpolation(const db::MethodStats& method) {
  eval::Interpolation interpolation = eval::Interpolation::Linear;
  const std::string name = analysis::interpolation_name(method.params);
  if (!eval::parse_interpolation(name, interpolation))
    throw std::runtime_error("method '" + method.method + "' was indexed with interpolation \"" + name +
                             "\", which this mocapkf does not know");
  return interpolation;
}

}  // namespace mocapkf::source
