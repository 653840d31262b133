#pragma once
// `mocapkf browse`: a static web site of an index. The model (what each page shows) is built
// from the index alone; the library files, when they are there, add the player's motion.
//
//   db ──▶ SiteModel (library rows, summaries, clip pages) ──▶ write_site: HTML, data as .js
//   files (so file:// works), thumbnails, playback data; CSS/JS embedded in the binary.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/assets.hpp"
#include "db/queries.hpp"
#include "source/reopen.hpp"

namespace mocapkf::site {

// What `browse` found of a clip's source file (source::locate, as `export` finds it).
using source::SourceState;
using source::to_string;

struct ClipPage {
  // In the model only what the library page lists: the clip's row and each method's metrics
  // (no key frames, no parameters, no params key), so that the model stays small at any library
  // size. write_site reads the whole detail from the index a batch of clips at a time, with the
  // assets, for the pages it writes.
  db::ClipDetail detail;
  // The stored key poses and curve. Null in the model: write_site reads them from the index a
  // batch of clips at a time and points each page it renders at them; null there too for a
  // clip indexed before schema 2.
  const analysis::ClipAssets* assets = nullptr;
  std::string slug;                                 // file name stem of its page, from the path (stable across merges)
  std::filesystem::path source;                     // the library file (absolute), empty when no root is known
  std::filesystem::path asf;                        // its ASF, for AMC
  SourceState source_state = SourceState::Missing;  // source::locate's verdict
  nlohmann::json run_params;                        // the parameters of the run that indexed it (null in the model)
  double cm_per_unit = 0.0;                         // from the stored metrics; 0 when the unit is unknown
};

struct SiteModel {
  std::filesystem::path db_path;
  std::vector<std::string> methods;  // every method the index holds, paper first, then baselines, ours
  db::Summary summary;
  std::vector<db::FailureRow> failures;
  std::vector<ClipPage> clips;                        // ordered by path
  std::map<std::int64_t, nlohmann::json> run_params;  // by run id: the parameters of each run (once, not per clip)
};

struct ModelOptions {
  std::optional<std::filesystem::path> library;  // overrides the root each run recorded
};

// Reads what the site shows of every clip but what only its page shows (the key frames, the
// parameters and the assets: write_site reads those a batch at a time). Throws db::DbError
// (missing index, old schema, ...).
SiteModel build_model(db::IndexReader& reader, const std::filesystem::path& db_path, const ModelOptions& options);

// A file-name-safe, collision-free stem for a clip path ("cmu/01_01.bvh" → "cmu_01_01.bvh-1a2b3c4d").
std::string slug_of(const std::string& path);

// What the player's files carry besides the original motion. A default-constructed one is the
// full player: every method's rebuild under its own curve and under the other one (the player's
// curves switch). default_player() is lighter, and only play/ shrinks: pages, strips, tables and
// curves keep every method.
struct PlayerOptions {
  std::optional<std::vector<std::string>> methods;  // nullopt: every method; empty: the original only
  bool other_curves = true;                         // also each rebuild under the other kind of curve
  bool carries(const std::string& method) const;
  // The methods of `page` whose rebuilds its player carries, in the page's order.
  std::vector<std::string> carried(const ClipPage& page) const;
  // Whether `page`'s player is the full one (every method of the clip, both curves).
  bool full_for(const ClipPage& page) const;
};

// The one method the default player carries: `budget` when the index holds it (the key frames
// the index keeps for users), else `amplitude` (the paper's), else the index's first method;
// "" for an index without methods.
std::string default_player_method(const SiteModel& model);
// `browse`'s default player: that method's rebuild under both curves (so the linear/cubic switch
// stays), about a third of the full player's bytes.
PlayerOptions default_player(const SiteModel& model);
// `browse`'s default --playback-fps: of 30, 24, 20 and 15 the one that keeps the default site
// near 100 KB a clip on the CMU-sized library (96.9 KB there; docs/browse.md).
inline constexpr double kDefaultPlaybackFps = 15;

struct WriteOptions {
  int threads = 0;                            // 0: all cores
  double playback_fps = kDefaultPlaybackFps;  // the player's frames per second at most (samples of the file's frames)
  PlayerOptions player;                       // the full player unless told (browse passes default_player)
  bool force = false;                         // write into a folder that holds other files (never over one of them)
  // Clips whose assets are read from the index at a time. A few batches are in memory at once
  // (one being read, the others rendered), so memory does not grow with the library.
  int batch = 16;
};

// Why the site may not be written into `out`, or "" when it may. A folder that is missing, empty
// or a site of ours (it has site-state.json) may be written. Any other folder needs `force`, and
// even then no file the site would write may already be there: a site never replaces or deletes
// a file it did not write.
std::string folder_refusal(const SiteModel& model, const std::filesystem::path& out, bool force);

// The site refused to write into its folder (folder_refusal says why).
struct FolderRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct WriteReport {
  int pages = 0;                             // clip pages in the site
  int rendered = 0;                          // clip pages rendered this run (the others' inputs had not changed)
  int written = 0;                           // clip pages (re)written this run
  int unchanged = 0;                         // clip pages left as they were
  int removed = 0;                           // pages of clips no longer in the index
  int playable = 0;                          // clips with playback data
  std::vector<std::string> playback_errors;  // "path: error" for sources that failed to load
  std::uintmax_t bytes = 0;                  // size of the site's files (the sum of `parts`)
  // Where the bytes go: "clips" (pages), "play", "thumbs", "data", "assets", "index.html",
  // "site-state.json". The library page's footer shows the same, per clip.
  std::map<std::string, std::uintmax_t> parts;
};

// Writes (or updates) the site in `out`. Only pages whose content changed are rewritten.
// `reader` is the index the model was built from; the clips' assets are read from it as the
// pages are written. Throws FolderRefused when folder_refusal refuses `out`, db::DbError when an
// asset row cannot be read, and std::runtime_error naming the file when something cannot be
// written.
WriteReport write_site(const SiteModel& model, db::IndexReader& reader, const std::filesystem::path& out,
                       const WriteOptions& options);

}  // namespace mocapkf::site
