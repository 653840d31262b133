// The index run as a use case (batch::run_index), called directly with an in-memory index:
// what it records, what a re-run skips, what --prune removes and keeps, and a shard's share.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <set>

#include "analysis/analyse.hpp"
#include "batch/index_run.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace mocapkf;

namespace {

const fs::path kData = MOCAPKF_TEST_DATA;
using mocapkf::testing::TempDir;

// An index in a map: a path's row is its last record, as in db::IndexWriter.
class MemoryStore : public batch::IndexStore {
 public:
  void write(const analysis::ClipRecord& record) override {
    rows[record.meta.path] = record;
    ++writes;
  }
  void commit() override { ++commits; }
  analysis::Fingerprints fingerprints() override {
    analysis::Fingerprints out;
    for (const auto& [path, r] : rows)
      out.add(path, analysis::Fingerprint{r.meta.size, r.meta.mtime_ns, r.params_key, r.error.has_value()});
    return out;
  }
  void begin_run(const nlohmann::json& params, int threads) override {
    run_params = params;
    run_threads = threads;
    ++runs;
  }
  void forget_folder_failures() override {
    std::erase_if(rows, [](const auto& row) { return row.first.ends_with('/'); });
  }
  std::size_t prune(const std::unordered_set<std::string>& existing,
                    const std::function<bool(std::string_view)>& keep) override {
    return std::erase_if(rows,
                         [&](const auto& row) { return !existing.contains(row.first) && !(keep && keep(row.first)); });
  }
  void finish_run(const batch::IndexReport& report) override {
    finished = report;
    ++finishes;
  }

  std::set<std::string> paths() const {
    std::set<std::string> out;
    for (const auto& [path, r] : rows) out.insert(path);
    return out;
  }
  std::set<std::string> failed_paths() const {
    std::set<std::string> out;
    for (const auto& [path, r] : rows)
      if (r.error) out.insert(path);
    return out;
  }

  std::map<std::string, analysis::ClipRecord> rows;
  int writes = 0;
  int commits = 0;
  int runs = 0;
  int finishes = 0;
  int run_threads = 0;
  nlohmann::json run_params;
  batch::IndexReport finished;
};

// Two cheap methods keep the runs short; the use case does not depend on which run.
batch::IndexRequest request_for(const fs::path& dir) {
  batch::IndexRequest request;
  request.dir = dir;
  request.options.threads = 2;
  request.options.analysis.methods = {"amplitude", "uniform"};
  return request;
}

// A small library (three copies of one real clip, one in a subfolder), an empty index, and the
// request that indexes the one into the other.
class SmallLibrary : public ::testing::Test {
 protected:
  void SetUp() override {
    dir.copy(kData / "other/sinusoidal.bvh", "a.bvh");
    dir.copy(kData / "other/sinusoidal.bvh", "b.bvh");
    fs::create_directories(dir / "sub");
    dir.copy(kData / "other/sinusoidal.bvh", "sub/c.bvh");
  }
  TempDir dir;
  MemoryStore store;
  batch::IndexRequest request = request_for(dir.path());
};

// Eight copies of one real clip, to be split into shards.
class EightClips : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int i = 0; i < 8; ++i) dir.copy(kData / "other/sinusoidal.bvh", "clip_" + std::to_string(i) + ".bvh");
  }
  TempDir dir;
};

}  // namespace

TEST(IndexRun, TheBundledSampleGivesItsThirteenClipsAndSixFailures) {
  MemoryStore store;
  const batch::IndexReport report = batch::run_index(request_for(kData), store);
  EXPECT_EQ(report.seen, 19);
  // The three files of broken/, and three real ones too short or flat to analyse.
  EXPECT_EQ(report.indexed, 13);
  EXPECT_EQ(report.failed, 6);
  EXPECT_EQ(report.skipped, 0);
  EXPECT_FALSE(report.cancelled);
  EXPECT_EQ(report.threads, 2);
  EXPECT_GT(report.frames, 0);
  EXPECT_EQ(store.rows.size(), 19u);
  const std::set<std::string> failed{"broken/amc_without_asf.amc",
                                     "broken/download_cut_short.bvh",
                                     "broken/nan_value.bvh",
                                     "cmu_mb/rest_tpose.bvh",
                                     "other/testA.bvh",
                                     "other/test_simple.bvh"};
  EXPECT_EQ(store.failed_paths(), failed);
  ASSERT_EQ(report.failures.size(), 6u);
  std::set<std::string> named;  // each message starts with its file's library-relative path
  for (const std::string& message : report.failures) named.insert(message.substr(0, message.find_first_of(":")));
  EXPECT_EQ(named, failed);
  // The run is recorded with its parameters, its folder and its threads, and finished once.
  EXPECT_EQ(report.params_key, analysis::params_key(request_for(kData).options.analysis));
  EXPECT_EQ(store.run_params["dir"], fs::absolute(kData).lexically_normal().string());
  EXPECT_FALSE(store.run_params.contains("shard"));
  EXPECT_EQ(store.run_threads, 2);
  EXPECT_EQ(store.runs, 1);
  EXPECT_EQ(store.finishes, 1);
  EXPECT_EQ(store.finished.indexed, 13);
  EXPECT_GE(store.commits, 1);
  for (const auto& [path, r] : store.rows) EXPECT_EQ(r.params_key, report.params_key) << path;
}

TEST(IndexRun, ASecondRunSkipsEveryUnchangedFileAndForceRedoesThem) {
  MemoryStore store;
  const batch::IndexRequest request = request_for(kData);
  batch::run_index(request, store);
  const int writes = store.writes;

  const batch::IndexReport again = batch::run_index(request, store);
  EXPECT_EQ(again.seen, 19);
  EXPECT_EQ(again.skipped, 19);
  EXPECT_EQ(again.skipped_failed, 6);  // the failed files are not retried
  EXPECT_EQ(again.indexed, 0);
  EXPECT_EQ(again.failed, 0);
  EXPECT_TRUE(again.failures.empty());
  EXPECT_EQ(store.writes, writes);

  batch::IndexRequest forced = request;
  forced.force = true;
  const batch::IndexReport redone = batch::run_index(forced, store);
  EXPECT_EQ(redone.skipped, 0);
  EXPECT_EQ(redone.indexed, 13);
  EXPECT_EQ(redone.failed, 6);
}

TEST_F(SmallLibrary, AChangedParameterReindexesEveryFile) {
  EXPECT_EQ(batch::run_index(request, store).indexed, 3);
  request.options.analysis.params.k = 3;
  const batch::IndexReport report = batch::run_index(request, store);
  EXPECT_EQ(report.skipped, 0);
  EXPECT_EQ(report.indexed, 3);
}

TEST_F(SmallLibrary, PruneRemovesOnlyRowsOfFilesThatAreGone) {
  batch::run_index(request, store);
  ASSERT_EQ(store.paths(), (std::set<std::string>{"a.bvh", "b.bvh", "sub/c.bvh"}));

  fs::remove(dir / "b.bvh");
  const batch::IndexReport kept = batch::run_index(request, store);  // without --prune: the row stays
  EXPECT_EQ(kept.pruned, 0u);
  EXPECT_EQ(kept.seen, 2);
  EXPECT_EQ(store.paths(), (std::set<std::string>{"a.bvh", "b.bvh", "sub/c.bvh"}));

  request.prune = true;
  const batch::IndexReport pruned = batch::run_index(request, store);
  EXPECT_EQ(pruned.pruned, 1u);
  EXPECT_EQ(pruned.skipped, 2);
  EXPECT_EQ(store.paths(), (std::set<std::string>{"a.bvh", "sub/c.bvh"}));
}

TEST_F(SmallLibrary, PruneNeverRemovesRowsUnderAFolderThatCouldNotBeRead) {
  batch::run_index(request, store);

  // The walk could not list sub/ (as when it is unreadable; injected: the tests may run as root).
  fs::remove(dir / "sub/c.bvh");
  fs::remove(dir / "a.bvh");
  batch::ScanReport scan = batch::scan_library(dir.path());
  scan.unreadable.push_back({"sub/", "sub/: cannot list the folder: Permission denied"});
  std::vector<std::string> reported;
  batch::IndexCallbacks callbacks;
  callbacks.unreadable_folder = [&](const batch::FolderError& f) { reported.push_back(f.relative); };
  request.prune = true;
  const batch::IndexReport report = batch::run_index(request, scan, store, callbacks);

  EXPECT_EQ(reported, std::vector<std::string>{"sub/"});
  EXPECT_EQ(report.pruned, 1u);  // a.bvh, in a folder read to the end
  EXPECT_EQ(report.failed, 1);   // the folder is a failure of this run
  EXPECT_EQ(store.paths(), (std::set<std::string>{"b.bvh", "sub/", "sub/c.bvh"}));
  ASSERT_TRUE(store.rows.at("sub/").error.has_value());
  EXPECT_EQ(*store.rows.at("sub/").error, "sub/: cannot list the folder: Permission denied");

  // Once the folder reads again, its failure goes and the file that is gone is pruned.
  const batch::IndexReport readable = batch::run_index(request, store);
  EXPECT_EQ(readable.failed, 0);
  EXPECT_EQ(store.paths(), (std::set<std::string>{"b.bvh"}));
}

TEST_F(EightClips, EachShardIndexesItsShareAndTogetherTheyCoverTheLibrary) {
  const std::vector<batch::Job> all = batch::scan_library(dir.path()).jobs;
  std::set<std::string> covered;
  std::int64_t seen = 0;
  for (std::uint32_t i = 0; i < 2; ++i) {
    MemoryStore store;
    batch::IndexRequest request = request_for(dir.path());
    request.shard = batch::ShardSpec{i, 2};
    const batch::IndexReport report = batch::run_index(request, store);
    std::set<std::string> expected;
    for (const batch::Job& job : batch::jobs_of_shard(all, *request.shard)) expected.insert(job.relative);
    EXPECT_EQ(store.paths(), expected) << "shard " << i;
    EXPECT_EQ(report.seen, static_cast<std::int64_t>(expected.size()));
    EXPECT_EQ(store.run_params["shard"], std::to_string(i) + "/2");
    for (const std::string& p : store.paths()) EXPECT_TRUE(covered.insert(p).second) << p << " in two shards";
    seen += report.seen;
  }
  EXPECT_EQ(seen, 8);
  EXPECT_EQ(covered.size(), 8u);
}

TEST_F(EightClips, AShardDropsRowsOfFilesThatMovedToAnotherShard) {
  MemoryStore store;
  batch::IndexRequest request = request_for(dir.path());
  batch::run_index(request, store);  // the whole library, as if the partition had moved everything here
  request.shard = batch::ShardSpec{0, 2};
  const batch::IndexReport report = batch::run_index(request, store);
  const std::size_t mine = batch::jobs_of_shard(batch::scan_library(dir.path()).jobs, *request.shard).size();
  EXPECT_EQ(report.moved_to_other_shards, 8 - mine);
  EXPECT_EQ(store.rows.size(), mine);
  EXPECT_EQ(report.skipped, static_cast<std::int64_t>(mine));
}

TEST_F(SmallLibrary, ACancelledRunWritesNothingNewAndPrunesNothing) {
  store.rows["gone.bvh"].meta.path = "gone.bvh";
  std::atomic<bool> cancel{true};
  batch::IndexCallbacks callbacks;
  callbacks.cancel = &cancel;
  request.prune = true;
  const batch::IndexReport report = batch::run_index(request, store, callbacks);
  EXPECT_TRUE(report.cancelled);
  EXPECT_TRUE(store.finished.cancelled);
  EXPECT_EQ(report.indexed, 0);
  EXPECT_EQ(report.pruned, 0u);
  EXPECT_EQ(store.paths(), std::set<std::string>{"gone.bvh"});
}
