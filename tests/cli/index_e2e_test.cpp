// End to end: `mocapkf index` on a small library with good and bad files, incremental re-runs,
// pruning, kill -9 and resume, and the query/show/export commands on the result.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/scan.hpp"
#include "db/run_lock.hpp"
#include "db/shards.hpp"
#include "db/sqlite.hpp"
#include "io/bvh.hpp"
#include "support/cli.hpp"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kData = MOCAPKF_TEST_DATA;
const std::string kBinary = MOCAPKF_BINARY;

struct CommandResult {
  int code = -1;
  std::string out;
  std::string err;
};

// Starts `mocapkf ARGS` in the background, stdout to /dev/null and stderr to `err`.
pid_t spawn_mocapkf(std::vector<std::string> args, const fs::path& err) {
  args.insert(args.begin(), kBinary);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawn(&pid, kBinary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

int exit_code_of(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Library : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("mocapkf_e2e_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    lib_ = root_ / "lib";
    fs::create_directories(lib_ / "cmu");
    fs::create_directories(lib_ / "asfamc");
    fs::create_directories(lib_ / "orphan");
    fs::create_directories(lib_ / "bad");
    fs::copy_file(kData / "cmu_mb/05_06.bvh", lib_ / "cmu/05_06.bvh");
    fs::copy_file(kData / "cmu_daz/09_06.bvh", lib_ / "cmu/09_06.bvh");
    fs::copy_file(kData / "other/bandai2_run_normal_001.bvh", lib_ / "bandai_run.BVH");
    fs::copy_file(kData / "cmu_asfamc/09-run.asf", lib_ / "asfamc/09-run.asf");
    fs::copy_file(kData / "cmu_asfamc/09_06-run.amc", lib_ / "asfamc/09_06-run.amc");
    fs::copy_file(kData / "cmu_asfamc/09_06-run.amc", lib_ / "orphan/07_01.amc");  // no ASF anywhere near
    const std::string good = mocapkf::testing::read_file(kData / "other/bandai2_run_normal_001.bvh");
    write(lib_ / "bad/truncated.bvh", good.substr(0, good.size() * 9 / 10));
    write(lib_ / "bad/empty.bvh", "");
    static constexpr char kJunk[] =
        "\x7f"
        "ELF\x02\x01\x01\x00\x00\x00 binary junk";  // NULs inside
    write(lib_ / "bad/junk.bvh", std::string(kJunk, sizeof kJunk - 1));
    write(lib_ / "notes.txt", "not a motion file");
    fs::create_directory_symlink(lib_, lib_ / "cmu/loop");
    db_ = root_ / "index.sqlite";
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

  CommandResult run(const std::string& args) const {
    mocapkf::testing::CliResult r = mocapkf::testing::run_cli_line(args);
    return {r.exit_code, std::move(r.out), std::move(r.err)};
  }
  CommandResult index(const std::string& extra = "") const {
    return run("index '" + lib_.string() + "' --db '" + db_.string() + "' --json " + extra);
  }

  // Everything an index says about the library, minus run ids and timestamps.
  static std::string content(const fs::path& db) {
    mocapkf::db::Connection c(db, mocapkf::db::Connection::Mode::ReadOnly);
    std::string out;
    const char* queries[] = {
        "SELECT path, size, mtime_ns, format, asf_path, trial, motion_type, frames, fps, joints, channels, height,"
        " first_frame, analysed_frames, params_key FROM clips ORDER BY path",
        "SELECT c.path, k.method, k.params, k.k, k.ratio_pct, k.paper_error, k.pos_mean, k.pos_max, k.frames"
        " FROM keyframes k JOIN clips c ON c.id = k.clip_id ORDER BY c.path, k.method",
        "SELECT path, error, size, mtime_ns FROM failures ORDER BY path"};
    for (const char* sql : queries) {
      mocapkf::db::Statement s(c, sql);
      while (s.step()) {
        for (int i = 0; i < s.columns(); ++i) out += s.text(i) + "|";
        out += '\n';
      }
    }
    return out;
  }

  fs::path root_, lib_, db_;
};

const std::vector<std::string> kGood{"asfamc/09_06-run.amc", "bandai_run.BVH", "cmu/05_06.bvh", "cmu/09_06.bvh"};
const std::vector<std::string> kBad{"bad/empty.bvh", "bad/junk.bvh", "bad/truncated.bvh", "orphan/07_01.amc"};

}  // namespace

TEST_F(Library, IndexesGoodClipsRecordsBadOnesAndReRunsIncrementally) {
  const CommandResult first = index();
  ASSERT_EQ(first.code, 3) << first.err;  // completed, some files failed
  const json s = json::parse(first.out);
  EXPECT_EQ(s["seen"], 8);
  EXPECT_EQ(s["indexed"], 4);
  EXPECT_EQ(s["failed"], 4);
  EXPECT_EQ(s["skipped"], 0);
  EXPECT_EQ(s["frames"], 885 + 142 + 68 + 141);
  for (const char* key : {"seen", "indexed", "skipped", "failed", "frames", "seconds"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s.size(), 6u);

  const json clips = json::parse(run("query --db '" + db_.string() + "' --json").out);
  ASSERT_EQ(clips.size(), kGood.size());
  std::map<std::string, json> by_path;
  for (const auto& c : clips) by_path[c["path"]] = c;
  for (const auto& g : kGood) {
    ASSERT_TRUE(by_path.count(g)) << g;
    const json& c = by_path[g];
    EXPECT_GT(c["frames"].get<int>(), 0) << g;
    ASSERT_EQ(c["methods"].size(), 4u) << g;  // amplitude, uniform and nearopt at the same K; budget
    std::map<std::string, json> by_method;
    for (const json& m : c["methods"]) by_method[m["method"]] = m;
    ASSERT_EQ(by_method.size(), 4u) << g;
    const int k = by_method["amplitude"]["k"];
    EXPECT_EQ(by_method["uniform"]["k"], k) << g;
    EXPECT_EQ(by_method["nearopt"]["k"], k) << g;
    ASSERT_TRUE(by_method.count("budget")) << g;
    EXPECT_GE(k, 2);
    EXPECT_LE(k, c["frames"].get<int>());
  }
  EXPECT_EQ(by_path["cmu/05_06.bvh"]["motion_type"], "dance");
  EXPECT_EQ(by_path["asfamc/09_06-run.amc"]["motion_type"], "run");

  const json failures = json::parse(run("query --failures --db '" + db_.string() + "' --json").out);
  ASSERT_EQ(failures.size(), kBad.size());
  for (std::size_t i = 0; i < kBad.size(); ++i) {
    EXPECT_EQ(failures[i]["path"], kBad[i]);
    const std::string error = failures[i]["error"];
    EXPECT_NE(error.find(fs::path(kBad[i]).filename().string()), std::string::npos) << error;
  }
  EXPECT_NE(failures[0]["error"].get<std::string>().find("empty"), std::string::npos);
  EXPECT_NE(failures[3]["error"].get<std::string>().find(".asf"), std::string::npos);

  // Nothing changed: nothing is redone, and the index is byte-for-byte the same content.
  const std::string before = content(db_);
  const CommandResult second = index("--stats");
  EXPECT_EQ(second.code, 3) << second.err;  // the recorded failures remain failures of the index
  EXPECT_EQ(json::parse(second.out)["skipped"], 8);
  EXPECT_EQ(json::parse(second.out)["indexed"], 0);
  EXPECT_EQ(json::parse(second.out)["skipped_failed"], 4);  // and the user is told they are still failures
  EXPECT_NE(second.err.find("4 recorded failures remain: unchanged files that failed before"), std::string::npos)
      << second.err;
  EXPECT_EQ(content(db_), before);

  // A touched file is redone; so is an orphan AMC once its folder gains an ASF.
  fs::last_write_time(lib_ / "cmu/09_06.bvh", fs::last_write_time(lib_ / "cmu/09_06.bvh") + std::chrono::seconds(5));
  fs::copy_file(kData / "cmu_asfamc/09-run.asf", lib_ / "orphan/07.asf");
  const json third = json::parse(index().out);
  EXPECT_EQ(third["indexed"], 2);
  EXPECT_EQ(third["skipped"], 6);
  EXPECT_EQ(third["failed"], 0);  // the three still-bad files are unchanged: skipped, not retried

  // Different parameters re-index everything that can be indexed.
  EXPECT_EQ(json::parse(index("--tau 0.9").out)["indexed"], 5);

  // A deleted file is pruned.
  fs::remove(lib_ / "bandai_run.BVH");
  fs::remove(lib_ / "bad/junk.bvh");
  const json pruned = json::parse(index("--tau 0.9 --prune --stats").out);
  EXPECT_EQ(pruned["pruned"], 2);
  EXPECT_EQ(json::parse(run("query --db '" + db_.string() + "' --json").out).size(), 4u);
  EXPECT_EQ(json::parse(run("query --failures --db '" + db_.string() + "' --json").out).size(), 2u);
}

TEST_F(Library, FatalErrorsHaveTheirOwnExitCode) {
  EXPECT_EQ(run("index '" + (root_ / "missing").string() + "' --db '" + db_.string() + "'").code, 4);
  fs::create_directories(root_ / "ro");
  EXPECT_EQ(run("index '" + lib_.string() + "' --db '" + (root_ / "no/such/dir/x.sqlite").string() + "'").code, 4);
  EXPECT_EQ(run("index '" + lib_.string() + "' --methods nonsense").code, 2);
}

TEST_F(Library, QueryShowAndExportTheResult) {
  ASSERT_EQ(index().code, 3);
  const json summary = json::parse(run("query --summary --db '" + db_.string() + "' --json").out);
  ASSERT_TRUE(summary.is_object() || summary.is_array());

  const CommandResult show = run("show 05_06 --db '" + db_.string() + "' --json");
  ASSERT_EQ(show.code, 0) << show.err;
  const json detail = json::parse(show.out);
  std::vector<int> keys;
  for (const auto& m : detail["methods"])
    if (m["method"] == "amplitude") keys = m["keyframes"].get<std::vector<int>>();
  ASSERT_GE(keys.size(), 2u);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), 884 - detail["first_frame"].get<int>());

  const fs::path kf = root_ / "kf.bvh";
  const fs::path rec = root_ / "rec.bvh";
  const CommandResult exported = run("export 05_06 --db '" + db_.string() + "' --keyframes '" + kf.string() +
                                     "' --reconstructed '" + rec.string() + "'");
  ASSERT_EQ(exported.code, 0) << exported.err;
  const mocapkf::motion::Clip key_poses = mocapkf::io::read_bvh(kf);
  const mocapkf::motion::Clip original = mocapkf::io::read_bvh(kData / "cmu_mb/05_06.bvh");
  ASSERT_EQ(key_poses.frames(), static_cast<int>(keys.size()));
  const int offset = detail["first_frame"];
  for (std::size_t i = 0; i < keys.size(); ++i)
    EXPECT_TRUE(
        key_poses.values.row(static_cast<Eigen::Index>(i)).isApprox(original.values.row(keys[i] + offset), 1e-9))
        << i;
  const mocapkf::motion::Clip rebuilt = mocapkf::io::read_bvh(rec);
  EXPECT_EQ(rebuilt.frames(), 885 - offset);
  // At the key frames the reconstruction is the original (up to whole turns of unwrapping).
  const Eigen::RowVectorXd d = rebuilt.values.row(keys[1]) - original.values.row(keys[1] + offset);
  for (Eigen::Index c = 0; c < d.size(); ++c) EXPECT_NEAR(std::remainder(d[c], 360.0), 0.0, 1e-6) << c;

  // The wide text table carries each method's p99 next to its max, as the JSON has them.
  const CommandResult text = run("show 05_06 --wide --db '" + db_.string() + "'");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("p99 %"), std::string::npos) << text.out;
  for (const auto& m : detail["methods"]) {
    if (!m["pos_p99"].is_number()) continue;
    char p99[32];
    std::snprintf(p99, sizeof p99, "%.2f", m["pos_p99"].get<double>());
    const std::size_t row = text.out.find("\n" + m["method"].get<std::string>());
    ASSERT_NE(row, std::string::npos) << m["method"];
    const std::string line = text.out.substr(row + 1, text.out.find('\n', row + 1) - row - 1);
    EXPECT_NE(line.find(std::string(" ") + p99 + " "), std::string::npos) << line << " lacks p99 " << p99;
  }

  EXPECT_EQ(run("show nothing_like_this --db '" + db_.string() + "'").code, 1);
  EXPECT_EQ(run("export 05_06 --db '" + db_.string() + "' --method optimal --keyframes '" + kf.string() + "'").code, 1);
}

// The default index keeps budget's answer under cubic (the others linear), within its tolerance,
// and every output says so; an explicit --interp rebuilds every method, budget included, with it.
TEST_F(Library, TheDefaultIndexKeepsBudgetUnderCubicAndSaysSo) {
  ASSERT_EQ(index().code, 3);
  const CommandResult show = run("show 05_06 --db '" + db_.string() + "' --json");
  ASSERT_EQ(show.code, 0) << show.err;
  const json detail = json::parse(show.out);
  int checked = 0;
  for (const auto& m : detail["methods"]) {
    const bool budget = m["method"] == "budget";
    EXPECT_EQ(m["interp"], budget ? "cubic" : "linear") << m["method"];
    EXPECT_EQ(m["params"]["interp"], m["interp"]) << m["method"];
    if (budget) {
      EXPECT_LE(m["pos_max_cm"].get<double>(), 1.0);  // 05_06 is in cm (inches × 2.54)
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1);
  EXPECT_EQ(detail["params_key"]["settings"]["budget"]["interp"], "cubic");
  const CommandResult text = run("show 05_06 --db '" + db_.string() + "'");
  EXPECT_NE(text.out.find("\nbudget/cubic "), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("amplitude/linear"), std::string::npos) << text.out;
  const json summary = json::parse(run("query --summary --db '" + db_.string() + "' --json").out);
  for (const auto& row : summary["all_types"])
    EXPECT_EQ(row["interp"], row["method"] == "budget" ? "cubic" : "linear") << row["method"];
  const CommandResult table = run("query --summary --db '" + db_.string() + "'");
  EXPECT_NE(table.out.find("budget/cubic"), std::string::npos) << table.out;

  const fs::path linear_db = root_ / "linear.sqlite";
  ASSERT_EQ(run("index '" + lib_.string() + "' --db '" + linear_db.string() + "' --interp linear").code, 3);
  const json linear = json::parse(run("show 05_06 --db '" + linear_db.string() + "' --json").out);
  for (const auto& m : linear["methods"]) EXPECT_EQ(m["interp"], "linear") << m["method"];
  const json linear_summary = json::parse(run("query --summary --db '" + linear_db.string() + "' --json").out);
  for (const auto& row : linear_summary["all_types"]) EXPECT_EQ(row["interp"], "linear") << row["method"];
}

// One verdict on "changed", the scan's: an AMC's fingerprint takes the later of its own and its
// skeleton's mtime, so touching the ASF is a change for `export` (a warning) and `browse` (a
// flag) alike, and the re-index that records the new fingerprint silences both.
TEST_F(Library, ATouchedSkeletonIsAChangeForExportAndBrowseUntilReIndexed) {
  ASSERT_EQ(index().code, 3);
  const std::string db = " --db '" + db_.string() + "'";
  const std::string clip = "asfamc/09_06-run.amc";
  const fs::path kf = root_ / "kf.bvh";
  auto export_warns = [&] {
    const CommandResult r = run("export " + clip + db + " --force --keyframes '" + kf.string() + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    return r.err.find("changed since it was indexed") != std::string::npos;
  };
  auto browse_changed = [&] {
    const CommandResult r = run("browse" + db + " --threads 1 --json --out '" + (root_ / "site").string() + "'");
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(r.out).at("changed").get<int>();
  };
  EXPECT_FALSE(export_warns());
  EXPECT_EQ(browse_changed(), 0);

  const fs::path asf = lib_ / "asfamc/09-run.asf";
  fs::last_write_time(asf, fs::last_write_time(asf) + std::chrono::seconds(5));
  EXPECT_TRUE(export_warns());
  EXPECT_EQ(browse_changed(), 1);

  const CommandResult reindexed = index();  // the recorded failures are skipped, and still failures: exit 3
  ASSERT_EQ(reindexed.code, 3) << reindexed.err;
  EXPECT_EQ(json::parse(reindexed.out).at("indexed"), 1);  // the AMC, and only it
  EXPECT_FALSE(export_warns());
  EXPECT_EQ(browse_changed(), 0);
  ASSERT_EQ(index("--force").code, 3);
  EXPECT_FALSE(export_warns());
  // What the index (and show) holds is that fingerprint: the skeleton's mtime, now the later one.
  const json shown = json::parse(run("show " + clip + db + " --json").out);
  EXPECT_EQ(shown.at("mtime_ns").get<std::int64_t>(), mocapkf::batch::unix_ns(fs::last_write_time(asf)));
  EXPECT_NE(run("show " + clip + db).out.find(" (the later of the AMC's and its skeleton's)"), std::string::npos);
}

TEST_F(Library, KillNineMidwayThenResumeEqualsAnUninterruptedRun) {
  // Enough work that one thread cannot finish before the poll below sees the first commits:
  // 300 copies of a 885-frame clip (about two seconds on one thread in a release build).
  constexpr int kCopies = 300;
  // Hard links keep 300 clips from costing 250 MB of temporary disk.
  fs::copy_file(kData / "cmu_mb/05_06.bvh", lib_ / "cmu/copy_0.bvh");
  for (int i = 1; i < kCopies; ++i) {
    const fs::path copy = lib_ / "cmu" / ("copy_" + std::to_string(i) + ".bvh");
    std::error_code ec;
    fs::create_hard_link(lib_ / "cmu/copy_0.bvh", copy, ec);
    if (ec) fs::copy_file(lib_ / "cmu/copy_0.bvh", copy);
  }

  const fs::path reference = root_ / "reference.sqlite";
  ASSERT_EQ(run("index '" + lib_.string() + "' --db '" + reference.string() + "' --threads 2").code, 3);

  const pid_t pid = spawn_mocapkf({"index", lib_.string(), "--db=" + db_.string(), "--threads", "1"}, "/dev/null");
  ASSERT_GT(pid, 0);

  // Kill it once some, but not all, clips are committed.
  int committed = 0;
  for (int tries = 0; tries < 20000 && committed < 3; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    try {
      mocapkf::db::Connection c(db_, mocapkf::db::Connection::Mode::ReadOnly);
      mocapkf::db::Statement s(c, "SELECT count(*) FROM clips");
      if (s.step()) committed = s.integer(0);
    } catch (const std::exception&) {
      // not created yet
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  ASSERT_GE(committed, 3);
  ASSERT_LT(committed, kCopies);

  const CommandResult resumed = run("index '" + lib_.string() + "' --db '" + db_.string() + "' --threads 2 --json");
  ASSERT_EQ(resumed.code, 3) << resumed.err;
  EXPECT_GE(json::parse(resumed.out)["skipped"].get<int>(), committed);
  EXPECT_EQ(content(db_), content(reference));
}

TEST_F(Library, ASecondIndexRunOnTheSameDatabaseRefusesNamingTheFirstOrWaitsForIt) {
  const std::string index = "index '" + lib_.string() + "' --db '" + db_.string() + "'";
  {
    // A holder of the run lock (this test process, as a running index would): refused, exit 5,
    // its pid and host named, and the database not even created.
    mocapkf::db::LockHolder none;
    std::optional<mocapkf::db::RunLock> lock = mocapkf::db::RunLock::try_acquire(db_, none);
    ASSERT_TRUE(lock.has_value());
    const CommandResult refused = run(index);
    EXPECT_EQ(refused.code, 5) << refused.err;
    const std::string who = "(pid " + std::to_string(::getpid()) + " on host " + mocapkf::db::host_name() + " since ";
    EXPECT_NE(refused.err.find("another index run holds " + db_.string() + " " + who), std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("pass --wait to wait for it"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(db_));

    // --wait: still waiting while the lock is held, runs once it is released.
    const fs::path err = root_ / "wait.err";
    const pid_t waiting = spawn_mocapkf({"index", lib_.string(), "--db", db_.string(), "--wait"}, err);
    ASSERT_GT(waiting, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    int status = 0;
    EXPECT_EQ(::waitpid(waiting, &status, WNOHANG), 0) << "--wait did not wait";
    EXPECT_FALSE(fs::exists(db_));
    lock.reset();
    EXPECT_EQ(exit_code_of(waiting), 3);  // the fixture's bad files: completed with failures
    EXPECT_NE(mocapkf::testing::read_file(err).find("waiting for the index run that holds " + db_.string() + " " + who),
              std::string::npos)
        << mocapkf::testing::read_file(err);
    ASSERT_TRUE(fs::exists(db_));
  }

  // Two real runs: the second, started while the first works through 200 copies on one thread
  // (over a second), names the first's pid and leaves the index to it.
  fs::copy_file(kData / "cmu_mb/05_06.bvh", lib_ / "cmu/copy_0.bvh");
  for (int i = 1; i < 200; ++i) {
    const fs::path copy = lib_ / "cmu" / ("copy_" + std::to_string(i) + ".bvh");
    std::error_code ec;
    fs::create_hard_link(lib_ / "cmu/copy_0.bvh", copy, ec);
    if (ec) fs::copy_file(lib_ / "cmu/copy_0.bvh", copy);
  }
  const pid_t first =
      spawn_mocapkf({"index", lib_.string(), "--db", db_.string(), "--threads", "1"}, root_ / "first.err");
  ASSERT_GT(first, 0);
  for (int tries = 0; tries < 5000 && mocapkf::db::read_lock_holder(db_).pid != first; ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const CommandResult second = run(index);
  EXPECT_EQ(second.code, 5) << second.err;
  EXPECT_NE(second.err.find("(pid " + std::to_string(first) + " on host "), std::string::npos) << second.err;
  EXPECT_EQ(exit_code_of(first), 3);  // the bad files failed before and are unchanged: skipped, still failures
  // Only the first run and the waiting one above are recorded.
  mocapkf::db::Connection c(db_, mocapkf::db::Connection::Mode::ReadOnly);
  mocapkf::db::Statement runs(c, "SELECT count(*) FROM runs");
  ASSERT_TRUE(runs.step());
  EXPECT_EQ(runs.integer(0), 2);
}
