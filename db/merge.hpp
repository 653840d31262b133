#pragma once
// Merging shard indexes (`mocapkf index --shard I/N`) into one index with the schema, FTS and
// views of a one-machine index.
//
// Every table of the schema is copied generically, by the list in sqlite_master, except the FTS
// index (kept up by its triggers) and the shard's own identity row. Integer keys, and the
// columns that reference them, are moved into the shard's id range, id + (shard << 40), so rows
// of different shards never collide, a re-merge gives a row the same id again, and the shard a
// row came from is its id >> 40: a re-merge deletes and re-copies only the shards that changed.
//
// All checks come first (every shard present once, same N, parameters and tool version, each
// shard readable, intact and complete), then one write transaction: on any error OUT is left as
// it was (or not created).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "db/sqlite.hpp"

namespace mocapkf::db {

// A merge that cannot be done; the message names the file and what is wrong.
class MergeError : public DbError {
 public:
  using DbError::DbError;
};

// The bits of a merged id above which the shard index sits.
inline constexpr int kShardIdShift = 40;

struct MergedShard {
  std::filesystem::path file;
  std::uint32_t index = 0;
  bool copied = false;  // false: unchanged since the last merge, left as it was
  std::int64_t clips = 0;
  std::int64_t failures = 0;
  std::string host;  // where its last run ran
};

struct MergeReport {
  std::uint32_t count = 0;          // N
  std::vector<MergedShard> shards;  // by shard index
  std::int64_t clips = 0;           // in OUT afterwards
  std::int64_t failures = 0;
  double seconds = 0.0;
};

// Merges `shards` (all N of them, any order) into `out`, created if missing. `out` may be new,
// empty, or an earlier merge of the same N and parameters. Throws MergeError (or DbError).
MergeReport merge_shards(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards);

// The tables a merge copies, as the schema of `connection` lists them (sorted by name).
std::vector<std::string> merged_tables(Connection& connection);

}  // namespace mocapkf::db
