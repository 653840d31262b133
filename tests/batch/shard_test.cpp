// The shard partition: parsing --shard, the stable hash, pairs kept together, byte balance on a
// CMU-sized library, independence from order, and what adding files moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "batch/shard.hpp"
#include "synth/synth.hpp"

namespace {

using mocapkf::batch::Job;
using mocapkf::batch::parse_shard_spec;
using mocapkf::batch::ShardSpec;
using mocapkf::batch::ShardSpecError;

mocapkf::batch::EnvLookup env_of(std::map<std::string, std::string> vars) {
  return [vars](std::string_view name) -> std::optional<std::string> {
    const auto it = vars.find(std::string(name));
    return it == vars.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
}

std::string error_of(const std::string& spec, const mocapkf::batch::EnvLookup& env = {}) {
  try {
    parse_shard_spec(spec, env);
  } catch (const ShardSpecError& e) {
    return e.what();
  }
  return "no error";
}

Job bvh(std::string path, std::int64_t size) {
  Job job;
  job.relative = std::move(path);
  job.size = size;
  return job;
}

// A CMU-sized library's files: CMU's 2,534 clip lengths as `mocapkf synth` draws them (4.25 M
// frames), at the 765 bytes per frame of a 96-channel BVH with 4 decimals; one subject in ten
// as ASF/AMC (its trials share the subject's ASF).
std::vector<Job> cmu_sized_library() {
  const auto plan = mocapkf::synth::plan_library(2534, 4'250'000, 7);
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const int subject = static_cast<int>(i / 25);
    const std::string s = std::to_string(subject);
    Job job = bvh(s + "/" + s + "_" + std::to_string(i % 25) + (subject % 10 == 0 ? ".amc" : ".bvh"),
                  static_cast<std::int64_t>(plan[i].frames) * 765);
    if (subject % 10 == 0) job.asf_relative = s + "/" + s + ".asf";
    jobs.push_back(job);
  }
  return jobs;
}

std::vector<std::int64_t> bytes_per_shard(const std::vector<Job>& jobs, std::uint32_t n) {
  std::vector<std::int64_t> bytes(n, 0);
  const auto shards = mocapkf::batch::assign_shards(jobs, n);
  for (std::size_t i = 0; i < jobs.size(); ++i) bytes[shards[i]] += jobs[i].size;
  return bytes;
}

TEST(ShardSpecTest, ParsesExplicitSlurmAndAuto) {
  EXPECT_EQ(parse_shard_spec("0/1", {}), (ShardSpec{0, 1}));
  EXPECT_EQ(parse_shard_spec("3/7", {}), (ShardSpec{3, 7}));
  EXPECT_EQ(parse_shard_spec("65535/65536", {}), (ShardSpec{65535, 65536}));
  EXPECT_EQ(parse_shard_spec("slurm/8", env_of({{"SLURM_ARRAY_TASK_ID", "5"}})), (ShardSpec{5, 8}));
  EXPECT_EQ(parse_shard_spec("auto", env_of({{"SLURM_ARRAY_TASK_ID", "2"},
                                             {"SLURM_ARRAY_TASK_COUNT", "4"},
                                             {"SLURM_ARRAY_TASK_MIN", "0"},
                                             {"SLURM_ARRAY_TASK_MAX", "3"}})),
            (ShardSpec{2, 4}));
  EXPECT_EQ(mocapkf::batch::to_string(ShardSpec{3, 7}), "3/7");
}

TEST(ShardSpecTest, RejectsWhatIsInvalidSayingWhy) {
  EXPECT_NE(error_of("4/4").find("shard 4 does not exist; shards are 0..3"), std::string::npos);
  EXPECT_NE(error_of("0/0").find("N must be at least 1"), std::string::npos);
  EXPECT_NE(error_of("0/65537").find("at most 65536"), std::string::npos);
  EXPECT_NE(error_of("1").find("expected I/N, slurm/N or auto"), std::string::npos);
  EXPECT_NE(error_of("-1/4").find("I must be a whole number"), std::string::npos);
  EXPECT_NE(error_of("1/4x").find("N must be a whole number"), std::string::npos);
  EXPECT_NE(error_of(" 1/4").find("I must be a whole number"), std::string::npos);
  EXPECT_NE(error_of("slurm/4").find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos);
  EXPECT_NE(error_of("slurm/4", env_of({{"SLURM_ARRAY_TASK_ID", "4"}})).find("shard 4 does not exist"),
            std::string::npos);
  EXPECT_NE(error_of("slurm/4", env_of({{"SLURM_ARRAY_TASK_ID", "x"}})).find("is not a whole number"),
            std::string::npos);
  // A re-submitted subset of the array: auto cannot know N.
  EXPECT_NE(error_of("auto", env_of({{"SLURM_ARRAY_TASK_ID", "2"},
                                     {"SLURM_ARRAY_TASK_COUNT", "1"},
                                     {"SLURM_ARRAY_TASK_MIN", "2"},
                                     {"SLURM_ARRAY_TASK_MAX", "2"}}))
                .find("not 0..N-1; use --shard slurm/N"),
            std::string::npos);
}

TEST(ShardHashTest, IsTheDocumentedFunction) {
  // FNV-1a 64 then splitmix64's finaliser, computed independently (Python).
  EXPECT_EQ(mocapkf::batch::stable_hash(""), 0xf52a15e9a9b5e89bULL);
  EXPECT_EQ(mocapkf::batch::stable_hash("01/01_01.bvh"), 0x4db816f29c82b474ULL);
}

TEST(ShardAssignTest, OneShardTakesEverythingAndPairsStayTogether) {
  std::vector<Job> jobs = cmu_sized_library();
  const auto one = mocapkf::batch::assign_shards(jobs, 1);
  EXPECT_TRUE(std::all_of(one.begin(), one.end(), [](std::uint32_t s) { return s == 0; }));
  for (const std::uint32_t n : {2u, 7u, 16u, 64u}) {
    const auto shards = mocapkf::batch::assign_shards(jobs, n);
    std::map<std::string, std::uint32_t> shard_of_asf;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      ASSERT_LT(shards[i], n);
      if (jobs[i].asf_relative.empty()) continue;
      const auto [it, fresh] = shard_of_asf.emplace(jobs[i].asf_relative, shards[i]);
      EXPECT_EQ(it->second, shards[i]) << jobs[i].relative << " is not with its ASF's other AMCs, N = " << n;
    }
    EXPECT_EQ(shard_of_asf.size(), 11u);  // subjects 0, 10, ..., 100
  }
}

TEST(ShardAssignTest, DoesNotDependOnTheOrderOfTheWalk) {
  std::vector<Job> jobs = cmu_sized_library();
  const auto before = mocapkf::batch::assign_shards(jobs, 16);
  std::map<std::string, std::uint32_t> expected;
  for (std::size_t i = 0; i < jobs.size(); ++i) expected[jobs[i].relative] = before[i];
  std::shuffle(jobs.begin(), jobs.end(), std::mt19937(42));
  const auto after = mocapkf::batch::assign_shards(jobs, 16);
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(after[i], expected[jobs[i].relative]);
}

TEST(ShardAssignTest, BalancesBytesWithinTenPercentUpToSixteenShards) {
  const std::vector<Job> jobs = cmu_sized_library();
  for (std::uint32_t n = 2; n <= 16; ++n) {
    const auto bytes = bytes_per_shard(jobs, n);
    const auto [lo, hi] = std::minmax_element(bytes.begin(), bytes.end());
    EXPECT_LE(static_cast<double>(*hi) / static_cast<double>(*lo), 1.10) << "N = " << n;
  }
  // For comparison: a plain hash modulo N (no byte balancing) misses 10 % at N = 16.
  std::vector<std::int64_t> modulo(16, 0);
  for (const Job& job : jobs) modulo[mocapkf::batch::stable_hash(mocapkf::batch::shard_key(job)) % 16] += job.size;
  const auto [lo, hi] = std::minmax_element(modulo.begin(), modulo.end());
  EXPECT_GT(static_cast<double>(*hi) / static_cast<double>(*lo), 1.10);
}

TEST(ShardAssignTest, AddingOnePercentOfFilesMovesFewOldOnes) {
  std::vector<Job> jobs = cmu_sized_library();
  const auto before = mocapkf::batch::assign_shards(jobs, 16);
  const std::size_t old_count = jobs.size();
  for (int i = 0; i < 25; ++i) jobs.push_back(bvh("new/new_" + std::to_string(i) + ".bvh", 1'300'000));
  const auto after = mocapkf::batch::assign_shards(jobs, 16);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < old_count; ++i) moved += before[i] != after[i];
  // Only files next to the 15 cut points move: far fewer than with hash-mod-N re-numbering
  // (which would move about 15/16 of them if N changed) — here under 5 % of the old files.
  EXPECT_GT(moved, 0u);
  EXPECT_LT(moved, old_count / 20);
}

TEST(ShardAssignTest, JobsOfShardPartitionTheLibrary) {
  const std::vector<Job> jobs = cmu_sized_library();
  std::size_t total = 0;
  for (std::uint32_t i = 0; i < 7; ++i) total += mocapkf::batch::jobs_of_shard(jobs, ShardSpec{i, 7}).size();
  EXPECT_EQ(total, jobs.size());
  EXPECT_TRUE(mocapkf::batch::jobs_of_shard({}, ShardSpec{0, 3}).empty());
}

}  // namespace
