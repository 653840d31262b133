// extract, compare and plot, run as a user runs them: on real fixtures, checking the numbers
// each prints against values worked out by hand (uniform frames, ratios, the T-pose offset).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using mocapkf::testing::run_cli;
using mocapkf::testing::TempDir;

const fs::path kData = MOCAPKF_TEST_DATA;
// cgspeed DAZ 09_06: 142 frames, frame 0 an inserted T-pose and frames 1–4 blending out of it,
// so 137 analysed (file frames 5..141).
const std::string kRun = (kData / "cmu_daz/09_06.bvh").string();
// cgspeed DAZ 02_03: 174 frames, also with the T-pose and a 4-frame blend-in: 169 analysed.
const std::string kJog = (kData / "cmu_daz/02_03.bvh").string();

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST(ExtractCli, UniformAtKFiveOnARealClip) {
  const auto r = run_cli({"extract", kRun, "--method", "uniform", "--k", "5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["file"], kRun);
  EXPECT_EQ(j["method"], "uniform");
  EXPECT_EQ(j["frames"], 137);
  EXPECT_EQ(j["file_frames"], 142);
  EXPECT_EQ(j["first_frame"], 5);
  EXPECT_EQ(j["blend_frames"], 4);
  EXPECT_EQ(j["k"], 5);
  EXPECT_EQ(j["keyframes"], nlohmann::json::array({0, 34, 68, 102, 136}));  // round(136 · i / 4)
  EXPECT_NEAR(j["ratio_pct"].get<double>(), 500.0 / 137, 1e-9);
  EXPECT_NEAR(j["paper_rmse"].get<double>(), std::sqrt(j["paper_error"].get<double>()), 1e-9);
  EXPECT_GT(j["paper_error"].get<double>(), 0.0);
}

TEST(ExtractCli, KeepingTheTPoseAnalysesEveryFileFrame) {
  const auto r = run_cli({"extract", kRun, "--method", "uniform", "--k", "3", "--keep-tpose", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 142);
  EXPECT_EQ(j["first_frame"], 0);
  EXPECT_EQ(j["keyframes"], nlohmann::json::array({0, 71, 141}));  // round(141 · i / 2)
}

TEST(ExtractCli, ABrokenFileIsExitOneNamingFileAndLine) {
  const std::string broken = (kData / "broken/download_cut_short.bvh").string();
  const auto r = run_cli({"extract", broken});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("download_cut_short.bvh:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(run_cli({"extract", kRun, "--method", "no-such-method"}).exit_code, 2);
}

TEST(ExtractCli, EveryMethodMeasuredUnderCubic) {
  // DAZ: unit unknown, so budget's tolerance is 1 % of the height (pos_max).
  for (const char* method :
       {"amplitude", "uniform", "saliency", "quaternion", "chord", "nearopt", "optimal", "budget", "budget-exact"}) {
    const auto r = run_cli({"extract", kRun, "--method", method, "--interp", "cubic", "--json"});
    ASSERT_EQ(r.exit_code, 0) << method << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(std::isfinite(j["pos_max"].get<double>())) << method;
    EXPECT_GE(j["k"].get<int>(), 2) << method;
    if (std::string(method).rfind("budget", 0) == 0) {
      EXPECT_LE(j["pos_max"].get<double>(), 1.0) << method;
    }
  }
  // The same keys rebuild closer under cubic than linear.
  const auto linear =
      nlohmann::json::parse(run_cli({"extract", kRun, "--method", "uniform", "--k", "12", "--json"}).out);
  const auto cubic = nlohmann::json::parse(
      run_cli({"extract", kRun, "--method", "uniform", "--k", "12", "--interp", "cubic", "--json"}).out);
  EXPECT_EQ(linear["keyframes"], cubic["keyframes"]);
  EXPECT_LT(cubic["pos_mean"].get<double>(), linear["pos_mean"].get<double>());
  // budget keeps fewer keys for the same tolerance; without --interp it is cubic.
  const auto budget_linear =
      nlohmann::json::parse(run_cli({"extract", kRun, "--method", "budget", "--interp", "linear", "--json"}).out);
  const auto budget_cubic =
      nlohmann::json::parse(run_cli({"extract", kRun, "--method", "budget", "--interp", "cubic", "--json"}).out);
  const auto budget_own = nlohmann::json::parse(run_cli({"extract", kRun, "--method", "budget", "--json"}).out);
  EXPECT_LT(budget_cubic["k"].get<int>(), budget_linear["k"].get<int>());
  EXPECT_EQ(budget_own["keyframes"], budget_cubic["keyframes"]);
  EXPECT_EQ(budget_own["params"]["interp"], "cubic");
  EXPECT_EQ(budget_linear["params"]["interp"], "linear");
  const auto compare = run_cli({"compare", kRun, "--k", "6", "--interp", "cubic", "--json"});
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  // Parsed into a local: a range-for over a member of a temporary would read freed memory.
  const auto compared = nlohmann::json::parse(compare.out);
  for (const auto& m : compared["methods"]) EXPECT_TRUE(std::isfinite(m["pos_max"].get<double>())) << m["method"];
}

TEST(CompareCli, EveryMethodAtTheSameKForEachFile) {
  const auto r = run_cli({"compare", kRun, kJog, "--k", "6", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::vector<nlohmann::json> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["file"], kRun);
  EXPECT_EQ(rows[0]["frames"], 137);
  EXPECT_EQ(rows[1]["file"], kJog);
  EXPECT_EQ(rows[1]["frames"], 169);
  for (const auto& row : rows) {
    EXPECT_EQ(row["k"], 6);
    std::vector<std::string> names;
    for (const auto& m : row["methods"]) {
      names.push_back(m["method"]);
      EXPECT_EQ(m["k"], 6) << m["method"];
      EXPECT_NEAR(m["ratio_pct"].get<double>(), 600.0 / row["frames"].get<int>(), 1e-9) << m["method"];
    }
    EXPECT_EQ(names, (std::vector<std::string>{"amplitude", "uniform", "saliency", "quaternion", "chord", "nearopt",
                                               "optimal"}));
    // optimal has the least eq. 2 error of any K frames: no method at the same K goes below it.
    const double optimal = row["methods"][6]["paper_error"].get<double>();
    for (const auto& m : row["methods"]) EXPECT_LE(optimal, m["paper_error"].get<double>() + 1e-9) << m["method"];
  }
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// The mm table and the library-wide figures of --markdown agree with the metrics of --json (the
// p99 and within-1 cm counts themselves are checked by hand in tests/eval): mm = 10 · cm, "unit
// unknown" for the DAZ BVH, and the library rows over the one clip with a unit (the ASF/AMC run).
TEST(CompareCli, MarkdownHasTheMillimetreTableAndTheLibraryFigures) {
  const std::string amc = (kData / "cmu_asfamc/09_06-run.amc").string();
  const auto md = run_cli({"compare", kRun, amc, "--k", "6", "--markdown"});
  ASSERT_EQ(md.exit_code, 0) << md.err;
  const auto js = run_cli({"compare", kRun, amc, "--k", "6", "--json"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  std::istringstream lines(js.out);
  std::string daz_line, amc_line;
  std::getline(lines, daz_line);
  std::getline(lines, amc_line);
  const nlohmann::json daz = nlohmann::json::parse(daz_line);
  const nlohmann::json run = nlohmann::json::parse(amc_line);
  EXPECT_NE(md.out.find("| clip | method | K | ratio % | max mm | mean mm | max % h | mean % h |"), std::string::npos)
      << md.out;
  const auto& u = run["methods"][1];
  ASSERT_EQ(u["method"], "uniform");
  const int frames = run["frames"].get<int>();
  const std::string row =
      "| cmu_asfamc/09_06-run.amc | `uniform` (baseline) | 6 | " + fixed(u["ratio_pct"].get<double>(), 1) + " | " +
      fixed(10 * u["pos_max_cm"].get<double>(), 1) + " | " + fixed(10 * u["pos_mean_cm"].get<double>(), 2) + " | " +
      fixed(u["pos_max"].get<double>(), 2) + " | " + fixed(u["pos_mean"].get<double>(), 3) + " |\n";
  EXPECT_NE(md.out.find(row), std::string::npos) << row << md.out;
  EXPECT_NE(md.out.find("| cmu_daz/09_06.bvh | `uniform` (baseline) | 6 | " +
                        fixed(daz["methods"][1]["ratio_pct"].get<double>(), 1) + " | unit unknown | unit unknown | " +
                        fixed(daz["methods"][1]["pos_max"].get<double>(), 2) + " | "),
            std::string::npos)
      << md.out;
  EXPECT_TRUE(daz["methods"][1]["frames_within_1cm"].is_null());

  EXPECT_NE(md.out.find("over the 1 clip whose length unit is known (1 clip without one left out)"), std::string::npos)
      << md.out;
  const double p99 = u["pos_p99_cm"].get<double>();
  const int within = u["frames_within_1cm"].get<int>();
  EXPECT_LE(p99, u["pos_max_cm"].get<double>());
  EXPECT_GT(p99, 0.0);
  EXPECT_GE(within, 6);  // at least the keys
  EXPECT_LT(within, frames);
  const std::string library = "| `uniform` (baseline) | 1 | " + std::to_string(frames) + " | " +
                              fixed(600.0 / frames, 2) + " | " + fixed(10 * u["pos_max_cm"].get<double>(), 1) + " | " +
                              fixed(10 * p99, 1) + " | " + fixed(10 * p99, 1) + " | " +
                              fixed(100.0 * within / frames, 1) + " |\n";
  EXPECT_NE(md.out.find(library), std::string::npos) << library << md.out;
}

TEST(CompareCli, OneBadFileOfTwoIsExitOneAndTheOtherIsStillCompared) {
  const std::string broken = (kData / "broken/nan_value.bvh").string();
  const auto r = run_cli({"compare", broken, kRun, "--k", "4", "--json"});
  EXPECT_EQ(r.exit_code, 1);
  std::istringstream lines(r.out);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  const nlohmann::json bad = nlohmann::json::parse(first);
  EXPECT_EQ(bad["file"], broken);
  EXPECT_TRUE(bad.contains("error"));
  EXPECT_EQ(nlohmann::json::parse(second)["k"], 4);
  EXPECT_NE(r.err.find("nan_value.bvh"), std::string::npos) << r.err;
}

TEST(PlotCli, WritesTheCurveAndThePosesOfTheChosenMethod) {
  const TempDir dir("plot_cli_test");
  const fs::path curve = dir / "curve.svg";
  const fs::path poses = dir / "poses.svg";
  const auto r = run_cli({"plot", kRun, "--method", "uniform", "--k", "4", "--out", curve.string(), "--poses",
                          poses.string(), "--distances"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = mocapkf::testing::read_file(curve);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find(">09_06.bvh</text>"), std::string::npos);
  EXPECT_NE(svg.find("uniform: 4 key frames of 137 (2.92 %)"), std::string::npos);
  EXPECT_EQ(count(svg, "stroke=\"#7f7f7f\" stroke-width=\"1.8\""), 4u + 1u);  // keys + the legend's (uniform's colour)
  EXPECT_EQ(count(svg, "<polyline"), 2u + 9u);                                // curve, Lowess, 9 distances
  // The key poses are labelled with file frames: analysed 0, 45, 91, 136 (round(136 · i / 3))
  // are file frames 5, 50, 96, 141 once the T-pose and its blend-in are left out.
  const std::string strip = mocapkf::testing::read_file(poses);
  EXPECT_EQ(count(strip, "<g class=\"pose\""), 4u);
  for (int f : {5, 50, 96, 141}) EXPECT_NE(strip.find(">" + std::to_string(f) + " · "), std::string::npos) << f;
  EXPECT_NE(r.err.find("wrote " + curve.string()), std::string::npos);
}

TEST(PlotCli, AnUnwritableOutputIsExitOne) {
  const auto r = run_cli({"plot", kRun, "--out", "/nonexistent-dir/curve.svg"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent-dir/curve.svg"), std::string::npos) << r.err;
}

}  // namespace
