#include "batch/shard.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <numeric>

namespace mocapkf::batch {

namespace {

__extension__ typedef unsigned __int128 u128;  // exact products of byte counts and shard counts

// A decimal number with nothing around it, or nullopt.
std::optional<std::uint64_t> parse_number(std::string_view text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::uint32_t parse_count(std::string_view text, std::string_view spec) {
  const auto n = parse_number(text);
  if (!n)
    throw ShardSpecError("--shard " + std::string(spec) + ": N must be a whole number, got '" + std::string(text) +
                         "'");
  if (*n == 0) throw ShardSpecError("--shard " + std::string(spec) + ": N must be at least 1");
  if (*n > kMaxShards)
    throw ShardSpecError("--shard " + std::string(spec) + ": N must be at most " + std::to_string(kMaxShards));
  return static_cast<std::uint32_t>(*n);
}

std::uint64_t env_number(const EnvLookup& env, std::string_view name, std::string_view spec) {
  const std::optional<std::string> value = env ? env(name) : std::nullopt;
  if (!value)
    throw ShardSpecError("--shard " + std::string(spec) + ": " + std::string(name) +
                         " is not set (not inside a Slurm array task?)");
  const auto n = parse_number(*value);
  if (!n)
    throw ShardSpecError("--shard " + std::string(spec) + ": " + std::string(name) + "='" + *value +
                         "' is not a whole number");
  return *n;
}

ShardSpec checked(std::uint64_t index, std::uint32_t count, std::string_view spec) {
  if (index >= count)
    throw ShardSpecError("--shard " + std::string(spec) + ": shard " + std::to_string(index) +
                         " does not exist; shards are 0.." + std::to_string(count - 1));
  return ShardSpec{static_cast<std::uint32_t>(index), count};
}

}  // namespace

ShardSpec parse_shard_spec(std::string_view text, const EnvLookup& env) {
  if (text == "auto") {
    const std::uint64_t count = env_number(env, "SLURM_ARRAY_TASK_COUNT", text);
    const std::uint64_t min = env_number(env, "SLURM_ARRAY_TASK_MIN", text);
    const std::uint64_t max = env_number(env, "SLURM_ARRAY_TASK_MAX", text);
    // A re-submitted subset (--array=2,5) has fewer tasks than shards: auto cannot know N.
    if (min != 0 || max + 1 != count)
      throw ShardSpecError("--shard auto: the array is " + std::to_string(min) + ".." + std::to_string(max) + " with " +
                           std::to_string(count) + " tasks, not 0..N-1; use --shard slurm/N");
    const std::uint32_t n = parse_count(std::to_string(count), text);
    return checked(env_number(env, "SLURM_ARRAY_TASK_ID", text), n, text);
  }
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos)
    throw ShardSpecError("--shard " + std::string(text) + ": expected I/N, slurm/N or auto");
  const std::uint32_t count = parse_count(text.substr(slash + 1), text);
  const std::string_view first = text.substr(0, slash);
  if (first == "slurm") return checked(env_number(env, "SLURM_ARRAY_TASK_ID", text), count, text);
  const auto index = parse_number(first);
  if (!index)
    throw ShardSpecError("--shard " + std::string(text) + ": I must be a whole number or 'slurm', got '" +
                         std::string(first) + "'");
  return checked(*index, count, text);
}

std::string to_string(const ShardSpec& spec) { return std::to_string(spec.index) + "/" + std::to_string(spec.count); }

std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a offset basis
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  // splitmix64's finaliser: FNV alone leaves paths that differ in the last byte close together.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

const std::string& shard_key(const Job& job) { return job.asf_relative.empty() ? job.relative : job.asf_relative; }

std::vector<std::uint32_t> assign_shards(const std::vector<Job>& jobs, std::uint32_t count) {
  if (count == 0 || count > kMaxShards)
    throw std::invalid_argument("assign_shards: count must be 1.." + std::to_string(kMaxShards));
  struct Group {
    std::uint64_t hash = 0;
    std::uint64_t bytes = 0;
    std::uint32_t shard = 0;
  };
  std::map<std::string_view, Group> by_key;  // ordered: ties of the hash break on the key
  for (const Job& job : jobs) {
    Group& g = by_key[shard_key(job)];
    g.hash = stable_hash(shard_key(job));
    g.bytes += static_cast<std::uint64_t>(std::max<std::int64_t>(job.size, 0)) + 1;  // + 1: empty files weigh too
  }
  std::vector<Group*> order;
  order.reserve(by_key.size());
  for (auto& [key, group] : by_key) order.push_back(&group);
  std::stable_sort(order.begin(), order.end(), [](const Group* a, const Group* b) { return a->hash < b->hash; });
  const u128 total =
      std::accumulate(order.begin(), order.end(), u128{0}, [](u128 s, const Group* g) { return s + g->bytes; });

  // Large groups (over 1/32 of a shard: long clips, ASFs with many AMCs) would unbalance the cut
  // by up to their size, so they are placed first, largest first, each on the lightest shard.
  std::vector<u128> load(count, 0);
  std::vector<Group*> large;
  std::vector<Group*> small;
  for (Group* g : order) (u128{g->bytes} * 32 * count > total ? large : small).push_back(g);
  std::stable_sort(large.begin(), large.end(), [](const Group* a, const Group* b) { return a->bytes > b->bytes; });
  for (Group* g : large) {
    g->shard = static_cast<std::uint32_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[g->shard] += g->bytes;
  }
  // The small groups, in hash order, fill what each shard lacks of total / N: a group goes to the
  // shard whose stretch of that free space holds its byte midpoint.
  std::vector<u128> free_end(count, 0);  // running sum of the shards' free space
  u128 free_total = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    const u128 target = total / count;
    free_total += load[k] < target ? target - load[k] : 0;
    free_end[k] = free_total;
  }
  const u128 small_total =
      std::accumulate(small.begin(), small.end(), u128{0}, [](u128 s, const Group* g) { return s + g->bytes; });
  u128 before = 0;
  for (Group* g : small) {
    // Twice the midpoint, scaled from the small groups' bytes onto the free space, in integers.
    const u128 mid = free_total == 0 ? 0 : (2 * before + g->bytes) * free_total / (2 * small_total);
    const auto k = std::upper_bound(free_end.begin(), free_end.end(), mid) - free_end.begin();
    g->shard = static_cast<std::uint32_t>(std::min<std::ptrdiff_t>(k, count - 1));
    before += g->bytes;
  }
  std::vector<std::uint32_t> shards;
  shards.reserve(jobs.size());
  for (const Job& job : jobs) shards.push_back(by_key.find(shard_key(job))->second.shard);
  return shards;
}

std::uint32_t shard_of_folder(std::string_view relative, std::uint32_t count) {
  return static_cast<std::uint32_t>(stable_hash(relative) % count);
}

std::vector<Job> jobs_of_shard(const std::vector<Job>& jobs, const ShardSpec& spec) {
  const std::vector<std::uint32_t> shards = assign_shards(jobs, spec.count);
  std::vector<Job> out;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (shards[i] == spec.index) out.push_back(jobs[i]);
  return out;
}

}  // namespace mocapkf::batch
