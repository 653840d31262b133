// The batch: scanning a tree, and the flow graph's guarantees (every job once, results
// independent of thread count, bounded jobs in flight, cancellation).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "batch/indexer.hpp"
#include "batch/scan.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace mocapkf;

namespace {

const fs::path kData = MOCAPKF_TEST_DATA;

using mocapkf::testing::TempDir;

// Records in a vector; counts how many jobs were between "started" and "written" at most.
class VectorSink : public batch::RecordSink {
 public:
  explicit VectorSink(std::atomic<int>* started = nullptr) : started_(started) {}
  void write(const analysis::ClipRecord& r) override {
    records.push_back(r);
    if (started_) max_in_flight = std::max(max_in_flight, started_->load() - static_cast<int>(records.size()) + 1);
  }
  void commit() override { ++commits; }
  std::vector<analysis::ClipRecord> records;
  int commits = 0;
  int max_in_flight = 0;

 private:
  std::atomic<int>* started_;
};

std::map<std::string, std::vector<int>> keyframes_by_path(const std::vector<analysis::ClipRecord>& records) {
  std::map<std::string, std::vector<int>> out;
  for (const auto& r : records) {
    if (r.analysis)
      for (const auto& m : r.analysis->methods) out[r.meta.path + "#" + m.method] = m.keyframes;
  }
  return out;
}

}  // namespace

TEST(Scan, FindsMotionFilesSortedCaseInsensitiveAndIgnoresOthers) {
  TempDir dir;
  dir.touch("b/Second.BVH", "");
  dir.touch("a/first.bvh", "");
  dir.touch("a/notes.txt", "not motion");
  dir.touch("a/09.asf", "");
  dir.touch("c/deep/er/third.bvh", "");
  const batch::ScanReport report = batch::scan_library(dir.path());
  ASSERT_EQ(report.jobs.size(), 3u);
  EXPECT_EQ(report.jobs[0].relative, "a/first.bvh");
  EXPECT_EQ(report.jobs[1].relative, "b/Second.BVH");
  EXPECT_EQ(report.jobs[2].relative, "c/deep/er/third.bvh");
  EXPECT_EQ(report.ignored, 2);
  EXPECT_TRUE(report.jobs[2].file.is_absolute());
}

TEST(Scan, SymlinkLoopsAndUnpairedAmcDoNotStopTheWalk) {
  TempDir dir;
  dir.touch("x/a.bvh", "");
  fs::create_directory_symlink(dir.path(), dir.path() / "x/loop");
  dir.touch("lonely/05_01.amc", ":FULLY-SPECIFIED\n");
  const batch::ScanReport report = batch::scan_library(dir.path());
  ASSERT_EQ(report.jobs.size(), 2u);
  EXPECT_EQ(report.jobs[0].relative, "lonely/05_01.amc");
  ASSERT_TRUE(report.jobs[0].error.has_value());
  EXPECT_NE(report.jobs[0].error->find("05_01.amc"), std::string::npos) << *report.jobs[0].error;
  EXPECT_EQ(report.jobs[1].relative, "x/a.bvh");
  EXPECT_FALSE(report.jobs[1].error.has_value());
}

TEST(Scan, MissingRootIsAnError) {
  EXPECT_THROW(batch::scan_library("/nonexistent/mocapkf/library"), std::runtime_error);
}

TEST(Scan, MtimeIsUnixTimeInNanoseconds) {
  // Not file_clock's own epoch (libstdc++: 2174), which made every mtime a large negative number.
  TempDir dir;
  const fs::path file = dir.path() / "clip.bvh";
  std::ofstream(file) << "x";
  const auto now_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::int64_t size = 0, mtime = 0;
  ASSERT_TRUE(batch::file_fingerprint(file, size, mtime));
  EXPECT_EQ(size, 1);
  EXPECT_LT(std::llabs(mtime - now_ns), 600LL * 1000000000LL) << "within 10 minutes of now";
  // A file stamped at 2001-09-09 01:46:40 UTC is 10⁹ s after 1970.
  fs::last_write_time(file,
                      std::chrono::file_clock::from_sys(std::chrono::sys_seconds(std::chrono::seconds(1000000000))));
  ASSERT_TRUE(batch::file_fingerprint(file, size, mtime));
  EXPECT_EQ(mtime, 1000000000LL * 1000000000LL);
}

TEST(Scan, AmcTakesTheLaterMtimeOfItselfAndItsAsf) {
  TempDir dir;
  fs::copy_file(kData / "cmu_asfamc/09-run.asf", dir.path() / "09-run.asf");
  fs::copy_file(kData / "cmu_asfamc/09_06-run.amc", dir.path() / "09_06-run.amc");
  const auto t = fs::last_write_time(dir.path() / "09_06-run.amc");
  fs::last_write_time(dir.path() / "09-run.asf", t + std::chrono::hours(1));
  const batch::ScanReport report = batch::scan_library(dir.path());
  ASSERT_EQ(report.jobs.size(), 1u);
  ASSERT_TRUE(report.jobs[0].asf.has_value());
  EXPECT_EQ(report.jobs[0].asf_relative, "09-run.asf");
  std::int64_t size = 0, asf_mtime = 0;
  ASSERT_TRUE(batch::file_fingerprint(dir.path() / "09-run.asf", size, asf_mtime));
  EXPECT_EQ(report.jobs[0].mtime_ns, asf_mtime);
  EXPECT_EQ(report.ignored, 1);  // the .asf itself is not a job
}

class IndexGraph : public ::testing::Test {
 protected:
  void SetUp() override {
    // Twelve good clips (copies of small real fixtures) and three broken ones.
    for (int i = 0; i < 4; ++i) {
      fs::copy_file(kData / "other/bandai2_run_normal_001.bvh", dir.path() / ("run_" + std::to_string(i) + ".bvh"));
      fs::copy_file(kData / "cmu_daz/09_06.bvh", dir.path() / ("09_0" + std::to_string(i) + ".bvh"));
      fs::copy_file(kData / "other/test_mocapbank_crlf.bvh", dir.path() / ("bank_" + std::to_string(i) + ".bvh"));
    }
    dir.touch("empty.bvh", "");
    dir.touch("junk.bvh", std::string("\x01\x02\x00\xff garbage", 13));
    dir.touch("sub/05_01.amc", ":FULLY-SPECIFIED\n");
    jobs = batch::scan_library(dir.path()).jobs;
    ASSERT_EQ(jobs.size(), 15u);
  }
  TempDir dir;
  std::vector<batch::Job> jobs;
};

TEST_F(IndexGraph, EveryJobIsWrittenOnceAndFailuresAreRecords) {
  VectorSink sink;
  batch::IndexOptions options;
  options.threads = 2;
  const batch::Summary summary = batch::index_jobs(jobs, options, "{}", sink, {});
  EXPECT_EQ(summary.indexed, 12);
  EXPECT_EQ(summary.failed, 3);
  EXPECT_FALSE(summary.cancelled);
  ASSERT_EQ(sink.records.size(), 15u);
  std::vector<std::string> paths;
  for (const auto& r : sink.records) paths.push_back(r.meta.path);
  std::sort(paths.begin(), paths.end());
  EXPECT_EQ(std::unique(paths.begin(), paths.end()), paths.end());
  for (const auto& r : sink.records) {
    const bool bad = r.meta.path == "empty.bvh" || r.meta.path == "junk.bvh" || r.meta.path == "sub/05_01.amc";
    EXPECT_EQ(r.error.has_value(), bad) << r.meta.path;
    EXPECT_EQ(r.analysis.has_value(), !bad) << r.meta.path;
    if (bad) {
      EXPECT_NE(r.error->find(fs::path(r.meta.path).filename().string()), std::string::npos) << *r.error;
    }
    if (!bad) {
      EXPECT_GT(r.meta.frames, 0);
      EXPECT_GT(r.meta.height, 0.0);
      ASSERT_EQ(r.analysis->methods.size(), 4u);  // amplitude, uniform, nearopt, budget by default
      EXPECT_EQ(r.analysis->methods[0].keyframes.size(), r.analysis->methods[1].keyframes.size());
      EXPECT_EQ(r.analysis->methods[0].keyframes.size(), r.analysis->methods[2].keyframes.size());
    }
  }
  EXPECT_GE(sink.commits, 1);
  EXPECT_EQ(summary.frames, 4 * (68 + 142 + 455));
}

TEST_F(IndexGraph, ResultsDoNotDependOnTheThreadCount) {
  VectorSink one, two;
  batch::IndexOptions options;
  options.threads = 1;
  batch::index_jobs(jobs, options, "{}", one, {});
  options.threads = 2;
  batch::index_jobs(jobs, options, "{}", two, {});
  EXPECT_EQ(keyframes_by_path(one.records), keyframes_by_path(two.records));
}

TEST_F(IndexGraph, JobsInFlightStayWithinTheLimit) {
  std::atomic<int> started{0};
  VectorSink sink(&started);
  batch::IndexOptions options;
  options.threads = 2;
  options.max_in_flight = 3;
  const batch::Annotator count_start = [&](analysis::ClipMeta&) { ++started; };
  batch::index_jobs(jobs, options, "{}", sink, count_start);
  EXPECT_EQ(sink.records.size(), 15u);
  EXPECT_LE(sink.max_in_flight, 3);
  EXPECT_GE(sink.max_in_flight, 1);
}

TEST_F(IndexGraph, CancellingStopsFeedingAndKeepsWhatWasDone) {
  std::atomic<bool> cancel{false};
  VectorSink sink;
  batch::IndexOptions options;
  options.threads = 1;
  options.max_in_flight = 1;
  int seen = 0;
  const batch::ProgressCallback on_progress = [&](const batch::Progress& p) { seen = p.done; };
  options.commit_every = 1;
  // Cancel from the sink side after the second record: the graph stops feeding new jobs.
  class CancellingSink : public VectorSink {
   public:
    explicit CancellingSink(std::atomic<bool>& c) : cancel_(c) {}
    void write(const analysis::ClipRecord& r) override {
      VectorSink::write(r);
      if (records.size() == 2) cancel_ = true;
    }

   private:
    std::atomic<bool>& cancel_;
  } cancelling(cancel);
  const batch::Summary summary = batch::index_jobs(jobs, options, "{}", cancelling, {}, on_progress, &cancel);
  EXPECT_TRUE(summary.cancelled);
  EXPECT_LT(cancelling.records.size(), jobs.size());
  EXPECT_GE(cancelling.records.size(), 2u);
  EXPECT_EQ(seen, static_cast<int>(cancelling.records.size()));
}

TEST_F(IndexGraph, AFileThatVanishesAfterTheScanIsAFailureNotACrash) {
  fs::remove(dir.path() / "run_2.bvh");
  VectorSink sink;
  batch::IndexOptions options;
  options.threads = 2;
  const batch::Summary summary = batch::index_jobs(jobs, options, "{}", sink, {});
  EXPECT_EQ(summary.indexed, 11);
  EXPECT_EQ(summary.failed, 4);
  bool seen = false;
  for (const auto& r : sink.records)
    if (r.meta.path == "run_2.bvh") {
      seen = true;
      ASSERT_TRUE(r.error.has_value());
      EXPECT_NE(r.error->find("vanished"), std::string::npos) << *r.error;
    }
  EXPECT_TRUE(seen);
}
