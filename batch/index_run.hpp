#pragma once
// The index run as a use case: scan → skip unchanged → flow graph → prune → report.
//
// The app wires the index behind IndexStore (the CLI: db::IndexWriter; tests: a map), the
// labels behind the annotator and Ctrl-C behind the cancel flag. The run never prints: it calls
// back while it runs and returns an IndexReport.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/fingerprint.hpp"
#include "batch/indexer.hpp"
#include "batch/scan.hpp"
#include "batch/shard.hpp"

namespace mocapkf::batch {

struct IndexReport;

// The index a run updates. write() and commit() (RecordSink) are called serially from the
// graph's writer; the rest from the thread that called run_index, before or after the graph.
class IndexStore : public RecordSink {
 public:
  // Every path the index holds, with what decides whether a re-run may skip it.
  virtual analysis::Fingerprints fingerprints() = 0;
  // Starts the run; `params` (the params key's settings, plus "dir" and "shard") are stored with it.
  virtual void begin_run(const nlohmann::json& params, int threads) = 0;
  // Drops the folder failures (paths ending in '/') of earlier runs: each run records afresh
  // the folders it cannot read.
  virtual void forget_folder_failures() = 0;
  // Deletes the rows of paths not in `existing`, except those `keep` (optional) holds on to.
  // Returns how many paths went.
  virtual std::size_t prune(const std::unordered_set<std::string>& existing,
                            const std::function<bool(std::string_view)>& keep) = 0;
  // Ends the run with its totals (report.cancelled: it did not see every file of its share).
  virtual void finish_run(const IndexReport& report) = 0;
};

struct IndexRequest {
  std::filesystem::path dir;       // the library root
  IndexOptions options;            // threads, clips in flight, analysis, read limits, commits
  std::optional<ShardSpec> shard;  // index only this shard of the library
  bool force = false;              // re-index unchanged files too
  bool prune = false;              // delete the rows of files that are gone
};

struct IndexCallbacks {
  Annotator annotate;                                         // labels each clip's metadata
  ProgressCallback progress;                                  // from the writer, see index_jobs
  std::function<void(const FolderError&)> unreadable_folder;  // each, right after the scan
  const std::atomic<bool>* cancel = nullptr;                  // set: stop feeding new files
};

struct IndexReport {
  std::string params_key;
  int threads = 0;
  std::int64_t seen = 0;  // files of this run's share of the library
  std::int64_t indexed = 0;
  std::int64_t skipped = 0;         // unchanged since the last run
  std::int64_t skipped_failed = 0;  // of those, files whose recorded result is a failure
  std::int64_t failed = 0;          // files and unreadable folders recorded as failures
  std::int64_t frames = 0;
  double seconds = 0.0;  // of the graph
  double sink_busy_s = 0.0;
  std::size_t pruned = 0;                 // paths removed because their file is gone
  std::size_t stale = 0;                  // without --prune: indexed paths whose file is gone (kept)
  std::size_t moved_to_other_shards = 0;  // rows of this shard's index now in another shard
  bool cancelled = false;
  std::vector<std::string> failures;  // this run's failed files, in write order
};

// Scans `request.dir` and runs. Throws std::runtime_error when the root cannot be read, and
// whatever the store throws.
IndexReport run_index(const IndexRequest& request, IndexStore& store, const IndexCallbacks& callbacks = {});
// The same over a scan already made (of request.dir).
IndexReport run_index(const IndexRequest& request, ScanReport scan, IndexStore& store,
                      const IndexCallbacks& callbacks = {});

}  // namespace mocapkf::batch
