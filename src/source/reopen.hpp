#pragma once
// Reopening an indexed clip's source file, the one way `export`, `browse`'s model and its player
// all do it: the library folder from the run that indexed the clip, "changed or not" by the
// scan's own fingerprint (batch::source_fingerprint: size, and the later of the AMC's and the
// ASF's mtime), the analysed frames rebuilt by the run's T-pose rule and checked against the
// row, and each method's interpolation from its stored parameters. So the commands agree on
// whether a source changed, and a re-index makes them agree that it did not.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "db/queries.hpp"
#include "eval/reconstruct.hpp"
#include "motion/clip.hpp"

namespace mocapkf::source {

// What is found of a clip's source file: the file the index describes, no file (or no folder to
// look in), or a file whose fingerprint is not the indexed one.
enum class SourceState { Available, Missing, Changed };
std::string_view to_string(SourceState state);  // "available", "missing", "changed"

// Where an indexed clip's files are, and whether they are still the indexed ones. Reads no motion.
struct Source {
  std::filesystem::path root;  // the library folder; empty when neither given nor recorded
  std::filesystem::path file;  // root / the clip's path; empty without a root
  std::filesystem::path asf;   // root / its skeleton's path, for an AMC
  SourceState state = SourceState::Missing;
};

// Locates `clip`'s files under `library` when given, else under the folder its run indexed
// (`run_params`' "dir"), and compares their fingerprint with the row's size and mtime_ns.
Source locate(const db::ClipDetail& clip, const nlohmann::json& run_params,
              const std::optional<std::filesystem::path>& library = std::nullopt);

// A source no longer has the frames the index analysed.
class SourceMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Reopened {
  motion::Clip file;      // every frame of the file (empty when reopened with Keep::AnalysedOnly)
  motion::Clip analysed;  // the frames the index analysed: the file without what it left out
  int first_frame = 0;    // frames left out at the start: key frame i is frame first_frame + i of `file`
};

// Loads `source` (it throws what io::load_clip throws) and rebuilds the analysed frames with the
// T-pose rule of the clip's stored params key (its "keep_tpose"). Throws SourceMismatch, naming
// the file, when they do not start at the indexed first frame or are not as many as the index has.
// Keep::AnalysedOnly leaves `file` empty: playback reads only the analysed frames, and a clip
// with nothing left out then costs no copy of its values.
enum class Keep { FileAndAnalysed, AnalysedOnly };
Reopened reopen(const db::ClipDetail& clip, const Source& source, Keep keep = Keep::FileAndAnalysed);

// The interpolation `method`'s reconstruction used: its stored "interp", linear when there is
// none. Throws std::runtime_error naming the method for one this build does not know.
eval::Interpolation stored_interpolation(const db::MethodStats& method);

}  // namespace mocapkf::source
