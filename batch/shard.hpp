#pragma once
// Splitting a library into N shards for a cluster (one Slurm array task per shard).
//
// The unit of assignment is a group: a BVH file alone, or every AMC that shares one ASF (a pair
// must land in one shard: its skeleton is read with it). Groups larger than 1/32 of a shard are
// placed first, largest first, each on the lightest shard. The rest are ordered by a stable
// 64-bit hash of their library-relative key and that sequence is cut so that each shard is
// filled up to total / N bytes. So shards are balanced by bytes (to about 1/32 of a shard, unless
// a single group is larger than a shard), and a file's shard depends only on the library's
// content, never on the machine, the thread count or the directory-walk order.
//
// Adding or removing files moves the cuts: small files near the N − 1 cut points change shard
// (about the added bytes' worth at each cut), and a group that crosses the 1/32 line can
// re-order the large ones (see docs/scale-out.md). A shard run drops the rows of files that
// moved out; the shard they moved to indexes them.
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "batch/scan.hpp"

namespace mocapkf::batch {

// The most shards a library may be split into.
inline constexpr std::uint32_t kMaxShards = 65536;

struct ShardSpec {
  std::uint32_t index = 0;  // 0 ≤ index < count
  std::uint32_t count = 1;
  bool operator==(const ShardSpec&) const = default;
};

// A --shard value that is malformed, out of range, or needs an environment it does not have.
class ShardSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Reads one environment variable (std::getenv in the CLI, a map in tests).
using EnvLookup = std::function<std::optional<std::string>(std::string_view name)>;

// Parses "I/N"; "slurm/N" (I from SLURM_ARRAY_TASK_ID); or "auto" (I and N from
// SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT, for an array that is exactly 0..N-1, as
// SLURM_ARRAY_TASK_MIN/MAX say). Throws ShardSpecError saying what was wrong.
ShardSpec parse_shard_spec(std::string_view text, const EnvLookup& env);

// "I/N".
std::string to_string(const ShardSpec& spec);

// FNV-1a over the bytes, finished with a 64-bit mixer so that similar paths spread out.
// Part of the shard format: changing it reassigns every file.
std::uint64_t stable_hash(std::string_view text);

// The key a job is grouped and hashed by: its ASF for a paired AMC, else its own path.
const std::string& shard_key(const Job& job);

// The shard of every job (same order as `jobs`), for `count` shards.
std::vector<std::uint32_t> assign_shards(const std::vector<Job>& jobs, std::uint32_t count);

// The shard that records an unreadable folder (a failure row of its own, not a file): a plain
// hash of its relative path, so exactly one shard holds it.
std::uint32_t shard_of_folder(std::string_view relative, std::uint32_t count);

// The jobs of one shard, in their original order.
std::vector<Job> jobs_of_shard(const std::vector<Job>& jobs, const ShardSpec& spec);

}  // namespace mocapkf::batch
