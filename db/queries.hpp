#pragma once
// Read-only queries over an index: the per-type summary, clip lists, one clip's details and the
// failures. Returns plain structs; printing is the CLI's job.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/assets.hpp"
#include "eval/metrics.hpp"

namespace mocapkf::db {

// One (motion type, method) group, or one method over every type. Errors are means over the
// clips of the group; "max" is the largest per-clip maximum. std::nullopt where no clip had a
// value (e.g. cm when no clip's length unit is known). The p99 and within-1 cm figures are
// defined in db/schema.cpp (migration 3): per-clip p99s do not combine exactly, the share does.
struct SummaryRow {
  std::string motion_type;  // empty in the all-types rows
  std::string method;
  // The interpolations the group's rows were measured under (their params' "interp", linear
  // when a row has none), sorted and comma-separated: "cubic", or "cubic,linear" in an index
  // written partly by an older run.
  std::string interp;
  std::int64_t clips = 0;
  std::int64_t frames = 0;  // frames in the files
  double hours = 0.0;       // Σ frames / fps / 3600
  double mean_ratio_pct = 0.0;
  double median_ratio_pct = 0.0;
  std::optional<double> mean_paper_error;
  std::optional<double> mean_pos_mean_pct;  // joint-position error, % of skeleton height
  std::optional<double> max_pos_max_pct;
  std::optional<double> mean_pos_mean_cm;  // the same in cm, over clips whose unit is known
  std::optional<double> max_pos_max_cm;
  std::int64_t clips_with_cm = 0;
  std::optional<double> max_pos_p99_pct;         // the worst clip's p99 (bounds the group's p99)
  std::optional<double> frame_mean_pos_p99_pct;  // clips' p99s weighted by analysed frames
  std::optional<double> max_pos_p99_cm;
  std::optional<double> frame_mean_pos_p99_cm;
  std::int64_t frames_within_1cm = 0;    // analysed frames whose worst joint is within 1 cm
  std::int64_t frames_with_cm = 0;       // analysed frames of the clips with a known unit
  std::optional<double> within_1cm_pct;  // 100 · frames_within_1cm / frames_with_cm
};

struct Summary {
  std::vector<SummaryRow> by_type;    // ordered by motion type, then method
  std::vector<SummaryRow> all_types;  // per method over every type; empty when filtered by type
};

// One method's result for one clip: its metrics as eval::measure gave them (metrics.frames is
// the clip's analysed frames), plus what only the stored row has.
struct MethodStats {
  std::string method;
  // A value the row does not hold (NULL: a column added after the row was written) is NaN, and
  // frames_within_1cm unset, as eval::Metrics marks an unknown cm figure; eval::known() reads it.
  eval::Metrics metrics;
  nlohmann::json params;    // what the selector used, "interp" among them
  std::vector<int> frames;  // key frames, indices into the analysed frames; find_clips and all_clips only
};

struct ClipRow {
  std::int64_t id = 0;
  std::string path;
  std::string format;
  std::string trial;
  std::string description;
  std::string motion_type;
  int frames = 0;  // in the file
  double fps = 0.0;
  int first_frame = 0;  // frames left out at the start: key frame i is frame first_frame + i of the file
  // Of those, the frames that blend out of the inserted T-pose (first_frame − 1 of them when
  // there is one); unset for a row written before schema 4.
  std::optional<int> blend_frames;
  std::vector<MethodStats> methods;  // ordered by method name
};

// Everything the index knows about one clip.
struct ClipDetail {
  ClipRow clip;
  std::int64_t size = 0;
  std::int64_t mtime_ns = 0;
  std::string asf_path;
  std::string subject;
  int joints = 0;
  int channels = 0;
  double height = 0.0;
  std::string length_unit;
  int analysed_frames = 0;
  double explained_variance = 0.0;
  std::vector<std::string> approximated_roles;
  std::string params_key;
  std::string indexed_at;
  std::optional<std::int64_t> run_id;
};

struct FailureRow {
  std::string path;
  std::string error;
  std::int64_t size = 0;
  std::int64_t mtime_ns = 0;
  std::optional<std::int64_t> run_id;
  std::string at;
};

struct ClipFilter {
  std::optional<std::string> motion_type{};  // exact
  std::optional<std::string> search{};       // words that must all occur (FTS5; "walk*" = prefix)
  std::optional<int> min_frames{};
  std::optional<std::string> method{};  // only clips with this method, and only its stats
  std::optional<int> limit{};
};

class IndexReader {
 public:
  // Opens an existing index read-only; never creates a file. Throws DbError naming the file
  // when it is missing, is not a mocapkf index, or has a schema this build does not know.
  explicit IndexReader(const std::filesystem::path& db_path);
  ~IndexReader();
  IndexReader(const IndexReader&) = delete;
  IndexReader& operator=(const IndexReader&) = delete;

  Summary summary(const std::optional<std::string>& motion_type = std::nullopt);
  std::vector<ClipRow> list_clips(const ClipFilter& filter);
  // Clips named by CLIP: a file as typed (relative to the working folder, or absolute) that lies
  // under the library folder of the run that indexed it; else its exact relative path; else
  // every clip whose trial is CLIP or whose path ends in "/CLIP". More than one result means
  // CLIP is ambiguous.
  std::vector<ClipDetail> find_clips(std::string_view clip);
  // Every clip with each method's key frames and params, ordered by path (what `browse` shows).
  std::vector<ClipDetail> all_clips();
  // The same clips, one at a time (ordered by path), so that a reader of a large index keeps
  // only what it needs of each.
  void for_each_clip(const std::function<void(ClipDetail&)>& visit);
  // The clips `clip_ids` names, as all_clips gives them, in that order (an id with no clip is
  // left out): a batch at a time.
  std::vector<ClipDetail> clips_of(std::span<const std::int64_t> clip_ids);
  // Every clip's stored key poses and curve (clip_assets), by clip id. Clips indexed before
  // schema 2 have no entry.
  std::map<std::int64_t, analysis::ClipAssets> all_assets();
  // The stored assets of the clips `clip_ids` names, by clip id (those without a row have no
  // entry): a batch at a time, so that a reader of every clip holds only a batch in memory.
  std::map<std::int64_t, analysis::ClipAssets> assets_of(std::span<const std::int64_t> clip_ids);
  std::vector<FailureRow> failures();
  // The motion types the index's clips have, sorted.
  std::vector<std::string> motion_types();
  // Failures of the file CLIP names as typed (as find_clips), else whose path is CLIP or ends in "/CLIP".
  std::vector<FailureRow> find_failures(std::string_view clip);
  // The parameters a run was started with (runs.params; `mocapkf index` stores the library
  // folder there as "dir"), or null when there is no such run.
  nlohmann::json run_params(std::int64_t run_id);

 private:
  // CLIP as a file on disk: its path relative to each library folder of the index's runs that
  // holds it (root as the run recorded it). Empty when CLIP is not an existing file.
  struct TypedPath {
    std::string relative;
    std::string root;
  };
  std::vector<TypedPath> typed_paths(std::string_view clip);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The FTS5 query for a user's search text: each word quoted (so punctuation is literal), all
// required; a trailing '*' keeps prefix search. Empty for text without words.
std::string fts_query(std::string_view text);

}  // namespace mocapkf::db
