#pragma once
// What a shard index records about itself, and what a merged index records about its shards.
//
// A shard file is an ordinary index plus two tables:
//   shard(shard_index, shard_count, params_key, tool_version)   -- one row: which shard this is
//   shard_runs(run_id, shard_index, shard_count, host, complete) -- per run: where it ran, and
//                                                                 whether it ran to the end
// A merged index keeps shard_runs (its run ids remapped) and adds
//   merged_shards(shard_index, shard_count, params_key, tool_version, host, source, signature, merged_at)
// Every index has the three tables (db/schema.cpp, migration 5); only shards and merged indexes
// fill them.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "db/sqlite.hpp"

namespace mocapkf::db {

struct ShardInfo {
  std::uint32_t index = 0;
  std::uint32_t count = 1;
  std::string params_key;
  std::string tool_version;
};

// What an index file on disk is, read without writing (or creating) anything.
struct IndexFileState {
  bool exists = false;
  bool has_rows = false;           // holds clips, failures or runs
  std::optional<ShardInfo> shard;  // set for a shard index
  bool merged = false;             // made by `mocapkf merge`
};

// Inspects `path`. Throws DbError naming the file when it exists but cannot be read.
IndexFileState inspect_index_file(const std::filesystem::path& path);

// Why indexing into `state` as shard `wanted` (nullopt: a one-machine run) would be wrong, or
// nullopt when it is fine: a shard file is only ever re-run as the same shard of the same N with
// the same parameters, and neither a shard nor a merged index takes a one-machine run.
std::optional<std::string> index_target_problem(const std::filesystem::path& path, const IndexFileState& state,
                                                const std::optional<ShardInfo>& wanted);

// The shard's one row, or nullopt when the connection's database is not a shard.
std::optional<ShardInfo> read_shard_info(Connection& connection);

// Sets the shard row of the index at `path` to `info` (one transaction). A run calls it before it
// writes its own run row: a shard run killed at any point then leaves a file that holds no rows or
// says which shard it is, and never one that index_target_problem takes for a one-machine index.
void record_shard(const std::filesystem::path& path, const ShardInfo& info);

// Records that `run_id` of the index at `path` is shard `info` running on `host` (complete = 0).
void begin_shard_run(const std::filesystem::path& path, const ShardInfo& info, std::int64_t run_id,
                     const std::string& host);
// Marks the run complete (it saw every file of its shard: not interrupted, not killed).
void complete_shard_run(const std::filesystem::path& path, std::int64_t run_id);

// This machine's host name ("unknown" if it has none).
std::string host_name();

}  // namespace mocapkf::db
