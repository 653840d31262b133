// End-to-end: an index built with the writer API, read back by the real `mocapkf query` and
// `mocapkf show` (MOCAPKF_BINARY, run through popen): output, JSON and exit codes.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "db/writer.hpp"
#include "support/cli.hpp"
#include "support/db_fixtures.hpp"

namespace db = mocapkf::db;
using mocapkf::testing::ClipSpec;
using mocapkf::testing::make_failure;
using mocapkf::testing::make_record;
using mocapkf::testing::MethodSpec;
using mocapkf::testing::TempDir;

namespace {

using Output = mocapkf::testing::CliResult;

// Runs `mocapkf ARGS` in `cwd` (the index a test finds by default is the folder's own).
Output run_mocapkf(const std::string& args, const std::filesystem::path& cwd) {
  return mocapkf::testing::run_cli_line(args, "cd " + mocapkf::testing::shell_quoted(cwd.string()) + " && ");
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// The index every test reads: four clips of three types and one failure.
//   jump/amplitude: ratios 4 and 6 → mean 5, median 5; paper errors 1 and 3 → mean 2
//   every clip has uniform at ratio 5 except the kick clip
class QueryCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("query_cli_test");
    db::IndexWriter w(dir_->path() / "mocapkf.sqlite");
    w.begin_run({{"methods", {"amplitude", "uniform"}}}, 2);
    auto clip = [](std::string path, std::string trial, std::string type, std::string description, int frames,
                   std::vector<MethodSpec> methods) {
      return make_record(ClipSpec{.path = std::move(path),
                                  .motion_type = std::move(type),
                                  .frames = frames,
                                  .fps = 120.0,
                                  .description = std::move(description),
                                  .trial = std::move(trial),
                                  .methods = std::move(methods)});
    };
    const std::string jumps = "playground - forward jumps, turn around";
    w.write(clip("cmu_mb/01_01.bvh", "01_01", "jump", jumps, 2752,
                 {{.method = "amplitude",
                   .ratio_pct = 4,
                   .paper_error = 1,
                   .pos_mean_pct = 0.5,
                   .pos_max_pct = 2,
                   .pos_mean_cm = 0.9,
                   .pos_max_cm = 3.5,
                   .pos_p99_pct = 1.5,
                   .pos_p99_cm = 2.5,
                   .frames_within_1cm = 2000,
                   .keyframes = {0, 40, 90, 2751}},
                  {.method = "uniform", .ratio_pct = 5, .paper_error = 7}}));
    w.write(clip("cmu_asfamc/01_01.amc", "01_01", "jump", jumps, 2751,
                 {{.method = "amplitude", .ratio_pct = 6, .paper_error = 3}, {.method = "uniform", .ratio_pct = 5}}));
    w.write(clip("cmu_daz/09_06.bvh", "09_06", "run", "run", 141,
                 {{.method = "amplitude", .ratio_pct = 10, .keyframes = {0, 14, 28, 140}},
                  {.method = "uniform", .ratio_pct = 5}}));
    w.write(clip("other/bandai1_kick_normal_001.bvh", "bandai1_kick_normal_001", "kick", "", 357,
                 {{.method = "amplitude", .ratio_pct = 8}}));
    w.write(make_failure("other/broken.bvh", "other/broken.bvh:7: expected 'ROOT', found 'JOINT'"));
    w.finish_run({.seen = 5, .indexed = 4, .skipped = 0, .failed = 1});
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static Output run(const std::string& args) { return run_mocapkf(args, dir_->path()); }
  static inline TempDir* dir_ = nullptr;
};

}  // namespace

TEST_F(QueryCli, MissingDatabaseIsFatalAndNotCreated) {
  TempDir empty("query_cli_test_empty");
  const Output q = run_mocapkf("query --summary", empty.path());
  EXPECT_EQ(q.exit_code, 4);
  EXPECT_TRUE(contains(q.err, "mocapkf query: mocapkf.sqlite: no index database here")) << q.err;
  EXPECT_EQ(q.out, "");
  const Output s = run_mocapkf("show 01_01 --db other.sqlite", empty.path());
  EXPECT_EQ(s.exit_code, 4);
  EXPECT_TRUE(contains(s.err, "mocapkf show: other.sqlite: no index database here")) << s.err;
  EXPECT_FALSE(std::filesystem::exists(empty / "mocapkf.sqlite"));
  EXPECT_FALSE(std::filesystem::exists(empty / "other.sqlite"));
}

TEST_F(QueryCli, SummaryJson) {
  const Output r = run("query --summary --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // jump/amplitude, jump/uniform, kick/amplitude, run/amplitude, run/uniform
  ASSERT_EQ(j["by_type"].size(), 5u);
  const auto& jump = j["by_type"][0];
  EXPECT_EQ(jump["motion_type"], "jump");
  EXPECT_EQ(jump["method"], "amplitude");
  EXPECT_EQ(jump["clips"], 2);
  EXPECT_EQ(jump["frames"], 2752 + 2751);
  EXPECT_NEAR(jump["hours"].get<double>(), (2752 + 2751) / 120.0 / 3600.0, 1e-12);
  EXPECT_NEAR(jump["mean_ratio_pct"].get<double>(), 5.0, 1e-12);
  EXPECT_NEAR(jump["median_ratio_pct"].get<double>(), 5.0, 1e-12);
  EXPECT_NEAR(jump["mean_paper_error"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(jump["mean_pos_mean_cm"].get<double>(), 0.9, 1e-12);
  EXPECT_EQ(jump["clips_with_cm"], 1);
  EXPECT_NEAR(jump["max_pos_p99_pct"].get<double>(), 1.5, 1e-12);  // the other jump clip's is 0
  EXPECT_NEAR(jump["frame_mean_pos_p99_pct"].get<double>(), 1.5 * 2752 / (2752 + 2751), 1e-12);
  EXPECT_NEAR(jump["max_pos_p99_cm"].get<double>(), 2.5, 1e-12);
  EXPECT_NEAR(jump["frame_mean_pos_p99_cm"].get<double>(), 2.5, 1e-12);  // one clip with cm
  EXPECT_EQ(jump["frames_within_1cm"], 2000);
  EXPECT_EQ(jump["frames_with_cm"], 2752);
  EXPECT_NEAR(jump["within_1cm_pct"].get<double>(), 100.0 * 2000 / 2752, 1e-12);
  EXPECT_TRUE(j["by_type"][2]["within_1cm_pct"].is_null());  // kick
  EXPECT_NEAR(j["all_types"][0]["within_1cm_pct"].get<double>(), 100.0 * 2000 / 2752, 1e-12);
  EXPECT_TRUE(j["by_type"][2]["mean_pos_mean_cm"].is_null());  // kick: no unit known
  ASSERT_EQ(j["all_types"].size(), 2u);
  EXPECT_EQ(j["all_types"][0]["method"], "amplitude");
  EXPECT_EQ(j["all_types"][0]["clips"], 4);
  EXPECT_NEAR(j["all_types"][0]["median_ratio_pct"].get<double>(), 7.0, 1e-12);  // 4 6 | 8 10
  EXPECT_EQ(j["all_types"][1]["clips"], 3);

  const Output filtered = run("query --summary --type run --json");
  ASSERT_EQ(filtered.exit_code, 0);
  const auto f = nlohmann::json::parse(filtered.out);
  ASSERT_EQ(f["by_type"].size(), 2u);
  EXPECT_EQ(f["by_type"][0]["motion_type"], "run");
  EXPECT_TRUE(f["all_types"].empty());
}

TEST_F(QueryCli, SummaryTable) {
  const Output r = run("query --summary");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string header, rule, first;
  std::getline(lines, header);
  std::getline(lines, rule);
  std::getline(lines, first);
  // The compact columns (80 characters); --wide below has every one.
  EXPECT_EQ(header, "type   method     clips  time  ratio %  pos mean %  pos max %  p99 max cm") << header;
  EXPECT_EQ(rule.find_first_not_of('-'), std::string::npos);
  // Every row says its method's role (paper, baseline, ours, bound). jump/amplitude: p99 1.5 % and
  // 0 % → max 1.50; the cm figures and the share from the one clip with a unit: 2000 of 2752 frames.
  // jump/amplitude: 5503 frames at 120 fps are 46 s (0.01 h).
  EXPECT_EQ(first, "jump   amplitude      2  46 s     5.00        0.25       2.00        2.50") << first;
  EXPECT_TRUE(contains(r.out, "\np99: a clip's 99th-percentile frame error")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n(all)  amplitude")) << r.out;
  const Output wide = run("query --summary --wide");
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  std::istringstream wide_lines(wide.out);
  std::getline(wide_lines, header);
  EXPECT_EQ(header,
            "type   method     role      clips  frames  time  ratio %  median %  paper err  pos mean %  pos max %"
            "  pos mean cm  pos max cm  p99 max %  p99 max cm  p99 fw cm  within 1cm %")
      << header;
  std::getline(wide_lines, rule);
  std::getline(wide_lines, first);
  EXPECT_EQ(first,
            "jump   amplitude  paper         2    5503  46 s     5.00      5.00      2.000        0.25       2.00"
            "         0.90        3.50       1.50        2.50       2.50          72.7")
      << first;
  EXPECT_TRUE(contains(wide.out, "uniform    baseline")) << wide.out;
}

TEST_F(QueryCli, ListFiltersAndJson) {
  Output r = run("query --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j[0]["path"], "cmu_asfamc/01_01.amc");  // ordered by path
  EXPECT_EQ(j[3]["path"], "other/bandai1_kick_normal_001.bvh");
  EXPECT_TRUE(j[3]["description"].is_null());
  EXPECT_EQ(j[1]["path"], "cmu_daz/09_06.bvh");
  ASSERT_EQ(j[2]["methods"].size(), 2u);
  EXPECT_EQ(j[2]["path"], "cmu_mb/01_01.bvh");
  EXPECT_EQ(j[2]["methods"][0]["method"], "amplitude");
  EXPECT_EQ(j[2]["methods"][0]["k"], 110);  // round(4 % of 2752)
  EXPECT_NEAR(j[2]["methods"][0]["pos_max_cm"].get<double>(), 3.5, 1e-12);
  EXPECT_TRUE(j[2]["methods"][1]["pos_max_cm"].is_null());
  // One unit per key, as in extract and compare (eval/metrics_json.hpp): % of height, cm, file units.
  EXPECT_NEAR(j[2]["methods"][0]["pos_p99"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(j[2]["methods"][0]["pos_p99_units"].get<double>(), 1.5 * 0.7, 1e-12);
  EXPECT_NEAR(j[2]["methods"][0]["pos_mean"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j[2]["methods"][0]["pos_max_units"].get<double>(), 2 * 0.7, 1e-12);
  EXPECT_FALSE(j[2]["methods"][0].contains("pos_p99_pct"));
  EXPECT_NEAR(j[2]["methods"][0]["pos_p99_cm"].get<double>(), 2.5, 1e-12);
  EXPECT_EQ(j[2]["methods"][0]["frames_within_1cm"], 2000);
  EXPECT_TRUE(j[2]["methods"][1]["frames_within_1cm"].is_null());

  auto count = [](const std::string& args) {
    const Output x = run(args + " --json");
    EXPECT_EQ(x.exit_code, 0) << args << ": " << x.err;
    return nlohmann::json::parse(x.out).size();
  };
  EXPECT_EQ(count("query --type jump"), 2u);
  EXPECT_EQ(count("query --search forward"), 2u);
  EXPECT_EQ(count("query --search 'forward turn' --type jump"), 2u);
  EXPECT_EQ(count("query --search kick"), 1u);
  EXPECT_EQ(count("query --search 'band*'"), 1u);
  EXPECT_EQ(count("query --search swim"), 0u);
  EXPECT_EQ(count("query --min-frames 357"), 3u);
  EXPECT_EQ(count("query --limit 1"), 1u);
  r = run("query --method uniform --json");
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 3u);
  for (const auto& c : j) {
    ASSERT_EQ(c["methods"].size(), 1u);
    EXPECT_EQ(c["methods"][0]["method"], "uniform");
  }
}

TEST_F(QueryCli, ListTable) {
  const Output r = run("query --type run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "cmu_daz/09_06.bvh  run      141  amplitude  14")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n1 clip (")) << r.out;
  const Output wide = run("query --type run --wide");
  EXPECT_TRUE(contains(wide.out, "cmu_daz/09_06.bvh  run      141  run          amplitude  paper     14")) << wide.out;
  // A type no clip has is a usage error that names the index's types; a search that finds
  // nothing is an empty answer.
  const Output swim = run("query --type swim");
  EXPECT_EQ(swim.exit_code, 2);
  EXPECT_TRUE(contains(swim.err, "no clip of mocapkf.sqlite has motion type 'swim'")) << swim.err;
  const Output none = run("query --search nosuchword");
  EXPECT_EQ(none.exit_code, 0);
  EXPECT_EQ(none.out, "No clips match.\n");
}

TEST_F(QueryCli, Failures) {
  Output r = run("query --failures --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["path"], "other/broken.bvh");
  EXPECT_EQ(j[0]["error"], "other/broken.bvh:7: expected 'ROOT', found 'JOINT'");
  EXPECT_EQ(j[0]["run_id"], 1);
  r = run("query --failures");
  EXPECT_TRUE(contains(r.out, "other/broken.bvh    1")) << r.out;
  EXPECT_TRUE(contains(r.out, "expected 'ROOT', found 'JOINT'"));
}

TEST_F(QueryCli, ShowOneClip) {
  Output r = run("show 09_06 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["path"], "cmu_daz/09_06.bvh");
  EXPECT_EQ(j["trial"], "09_06");
  EXPECT_EQ(j["frames"], 141);
  EXPECT_EQ(j["run_id"], 1);
  EXPECT_EQ(j["params_key"], (nlohmann::json{{"methods", {"amplitude", "uniform"}}}));
  ASSERT_EQ(j["methods"].size(), 2u);
  EXPECT_EQ(j["methods"][0]["keyframes"], (std::vector<int>{0, 14, 28, 140}));
  EXPECT_EQ(j["methods"][1]["keyframes"], (std::vector<int>{0, 140}));

  r = run("show cmu_mb/01_01.bvh");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("cmu_mb/01_01.bvh\n", 0), 0u);
  EXPECT_TRUE(contains(r.out, "  description   playground - forward jumps, turn around\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "  motion type   jump\n"));
  EXPECT_TRUE(contains(r.out, "  amplitude (4)  interp=linear\n    0 40 90 2751\n")) << r.out;
  EXPECT_EQ(run("show 09_06.bvh").exit_code, 0);  // a path's tail
}

TEST_F(QueryCli, ShowAmbiguousOrMissing) {
  Output r = run("show 01_01");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(contains(r.err, "'01_01' is ambiguous; 2 clips match:\n  cmu_asfamc/01_01.amc\n  cmu_mb/01_01.bvh\n"))
      << r.err;
  r = run("show 99_99");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "no clip matches '99_99' in mocapkf.sqlite")) << r.err;
  r = run("show broken.bvh");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "other/broken.bvh could not be indexed: other/broken.bvh:7:")) << r.err;
}

TEST_F(QueryCli, UsageErrors) {
  EXPECT_EQ(run("query --summary --failures").exit_code, 2);
  EXPECT_EQ(run("query --summary --search walk").exit_code, 2);
  EXPECT_EQ(run("query --limit 0").exit_code, 2);
  EXPECT_EQ(run("show").exit_code, 2);
}
