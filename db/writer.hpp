#pragma once
// The index's single writer: records runs, clips with their key frames, and failures, in
// batched transactions the caller commits. Everything committed survives a crash (WAL); an
// uncommitted batch is lost as a whole, never half-written.
//
// Not thread-safe: one thread owns the writer (the batch's serial write stage).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/fingerprint.hpp"
#include "analysis/record.hpp"

namespace mocapkf::db {

using RunId = std::int64_t;

// The fingerprint types live with the record (analysis/fingerprint.hpp): batch/ decides with
// them which files a run skips. The aliases keep db's callers short.
using Fingerprint = analysis::Fingerprint;
using Fingerprints = analysis::Fingerprints;

// The totals a run reports when it finishes (stored in `runs`).
struct RunCounts {
  std::int64_t seen = 0;     // files found
  std::int64_t indexed = 0;  // written to `clips`
  std::int64_t skipped = 0;  // unchanged since the last run
  std::int64_t failed = 0;   // written to `failures`
};

// Row counts of the index's tables.
struct IndexCounts {
  std::int64_t runs = 0;
  std::int64_t clips = 0;
  std::int64_t keyframes = 0;
  std::int64_t failures = 0;
};

class IndexWriter {
 public:
  // Opens (creating if needed) the database and brings its schema up to date.
  // Throws DbError naming the file when it cannot be opened, written or migrated.
  explicit IndexWriter(const std::filesystem::path& db_path);
  // Commits an open batch (best effort: errors are swallowed; call commit() to see them).
  ~IndexWriter();
  IndexWriter(const IndexWriter&) = delete;
  IndexWriter& operator=(const IndexWriter&) = delete;

  // Starts a run (committed at once); later writes carry its id. `params` is stored as JSON.
  RunId begin_run(const nlohmann::json& params, int threads);
  // Records one file inside the open batch (opening it if needed). A record with `analysis`
  // replaces the path's clip and key frames and clears its failure; a record with `error`
  // deletes the path's clip and records the failure. Atomic per record: if it throws
  // (DbError, or std::invalid_argument for a record with neither or both), the batch holds
  // nothing of it and stays usable.
  void write(const analysis::ClipRecord& record);
  // Commits the open batch, if any; the caller decides how often (e.g. 256 clips or 0.5 s).
  void commit();
  // Records written since the last commit.
  std::size_t pending() const;
  // Commits, then stores the run's end time and counts.
  void finish_run(const RunCounts& counts);

  // Every path's fingerprint as of now (including this writer's uncommitted batch).
  Fingerprints fingerprints();
  // Deletes clips and failures whose path is not in `existing` (files that are gone), except
  // those `keep` (optional) says to keep: paths under a folder the walk could not read may well
  // still exist. Commits the open batch first and its own deletions after. Returns the paths removed.
  std::size_t prune(const std::unordered_set<std::string>& existing,
                    const std::function<bool(std::string_view)>& keep = {});
  // Deletes the failures recorded for folders (paths ending in '/'): every run records the
  // folders it cannot read afresh, so those of earlier runs go first. Inside the open batch.
  void forget_folder_failures();
  IndexCounts counts();

  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocapkf::db
