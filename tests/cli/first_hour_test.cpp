// A new user's first hour, as commands typed at a shell: exit codes that tell the truth, errors
// that name what is wrong and what to do, paths as typed, one frame numbering. Each test runs
// the exact command and checks its exit code and message.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using mocapkf::testing::CliResult;
using mocapkf::testing::run_cli;
using mocapkf::testing::run_cli_line;
using mocapkf::testing::shell_quoted;
using mocapkf::testing::TempDir;

const fs::path kData = MOCAPKF_TEST_DATA;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// A small library: two DAZ clips with an inserted T-pose and blend-in, a Bandai clip, and one
// broken file; indexed once into lib.sqlite beside it.
class FirstHour : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("mocapkf_first_hour");
    fs::create_directories(lib() / "daz");
    fs::create_directories(lib() / "other");
    fs::copy_file(kData / "cmu_daz" / "09_06.bvh", lib() / "daz" / "09_06.bvh");
    fs::copy_file(kData / "cmu_daz" / "02_03.bvh", lib() / "daz" / "02_03.bvh");
    fs::copy_file(kData / "other" / "bandai2_run_normal_001.bvh", lib() / "other" / "bandai2_run_normal_001.bvh");
    fs::copy_file(kData / "broken" / "nan_value.bvh", lib() / "other" / "nan_value.bvh");
    const CliResult r = run_cli({"index", lib().string(), "--db", db()});
    ASSERT_EQ(r.exit_code, 3) << r.err;  // the broken file is recorded as a failure
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path lib() { return dir_->path() / "lib"; }
  static std::string db() { return (dir_->path() / "lib.sqlite").string(); }
  static const TempDir& dir() { return *dir_; }

 private:
  static TempDir* dir_;
};

TempDir* FirstHour::dir_ = nullptr;

// ---- Output lost or problems reported as success ---------------------------------------------

TEST_F(FirstHour, ExportRefusesOnePathGivenTwice) {
  TempDir out;
  const std::string y = (out / "y.bvh").string();
  const CliResult r = run_cli({"export", "09_06", "--db", db(), "--keyframes", y, "--reconstructed", y});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "--keyframes and --reconstructed name the same file")) << r.err;
  EXPECT_FALSE(fs::exists(y));
}

TEST_F(FirstHour, ExportIntoAMissingFolderNamesTheFolderNotATempFile) {
  TempDir out;
  const std::string target = (out / "nosuch" / "y.bvh").string();
  const CliResult r = run_cli({"export", "09_06", "--db", db(), "--keyframes", target});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.err, "mocapkf export: cannot write " + target + ": no folder " + (out / "nosuch").string()))
      << r.err;
  EXPECT_FALSE(has(r.err, ".tmp-")) << r.err;
}

TEST_F(FirstHour, BrowseNamesAMissingSourceAndExitsOne) {
  TempDir work;
  fs::copy(lib(), work / "lib", fs::copy_options::recursive);
  const std::string moved_db = (work / "m.sqlite").string();
  ASSERT_EQ(run_cli({"index", (work / "lib").string(), "--db", moved_db}).exit_code, 3);
  fs::remove(work / "lib" / "daz" / "02_03.bvh");
  const CliResult r = run_cli({"browse", "--db", moved_db, "--out", (work / "site").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.err, "mocapkf browse: daz/02_03.bvh: source file not found at " +
                             (work / "lib" / "daz" / "02_03.bvh").string()))
      << r.err;
  EXPECT_TRUE(fs::exists(work / "site" / "index.html"));  // the site is written all the same
  // Sizes and times as a person reads them: "0.3 MB in 0.12 s", not "0.327698 MB in 0.0719631 s".
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(; \d+\.\d MB in \d+\.\d\d s\n)"))) << r.err;
}

TEST(FirstHourIndex, AFolderWithoutMotionFilesIsAWrongPath) {
  TempDir dir;
  dir.touch("emptylib/readme.txt", "not a clip");
  const std::string db = (dir / "e.sqlite").string();
  const CliResult r = run_cli({"index", (dir / "emptylib").string(), "--db", db});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(has(r.err, "mocapkf index: " + (dir / "emptylib").string() +
                             ": no .bvh or .amc file under this folder (1 other file); is it the library folder?"))
      << r.err;
  EXPECT_FALSE(fs::exists(db));  // no empty index left behind
}

TEST(FirstHourIndex, AFileIsNotAFolderAndExtractIsNamed) {
  TempDir dir;
  const std::string file = (kData / "cmu_daz" / "09_06.bvh").string();
  const CliResult r = run_cli({"index", file, "--db", (dir / "i.sqlite").string()});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(has(r.err, "mocapkf index: " + file +
                             " is a file, not a library folder; for one clip run "
                             "'mocapkf extract " +
                             file + "'"))
      << r.err;
  EXPECT_FALSE(has(r.err, "no such folder")) << r.err;
}

TEST(FirstHourIndex, ARerunSaysWhichFailuresRemainAndWhichRowsAreStale) {
  TempDir dir;
  fs::create_directories(dir / "lib");
  fs::copy_file(kData / "cmu_daz" / "09_06.bvh", dir / "lib" / "09_06.bvh");
  fs::copy_file(kData / "other" / "bvhio_example.bvh", dir / "lib" / "bvhio_example.bvh");
  fs::copy_file(kData / "broken" / "nan_value.bvh", dir / "lib" / "nan_value.bvh");
  const std::string db = (dir / "i.sqlite").string();
  const std::vector<std::string> index{"index", (dir / "lib").string(), "--db", db};
  ASSERT_EQ(run_cli(index).exit_code, 3);
  // Nothing changed: the failure is still recorded, so the run is still "completed with failures".
  const CliResult again = run_cli(index);
  EXPECT_EQ(again.exit_code, 3) << again.err;
  EXPECT_TRUE(has(again.err, "1 recorded failure remain")) << again.err;
  EXPECT_TRUE(has(again.err, "mocapkf query --failures --db " + db)) << again.err;
  EXPECT_TRUE(has(again.err, "--force retries them")) << again.err;
  // A file deleted: its row stays, and the run says so and how to drop it.
  fs::remove(dir / "lib" / "09_06.bvh");
  const CliResult gone = run_cli(index);
  EXPECT_TRUE(has(gone.err, "1 indexed file is no longer under the folder; their rows stay until a run with --prune"))
      << gone.err;
  std::vector<std::string> prune = index;
  prune.push_back("--prune");
  const CliResult pruned = run_cli(prune);
  EXPECT_FALSE(has(pruned.err, "no longer under the folder")) << pruned.err;
}

TEST(FirstHourIndex, ANegativeThreadCountPrintsASmallRange) {
  const CliResult r = run_cli({"index", kData.string(), "-j", "-1", "--db", "x.sqlite"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "-1")) << r.err;
  EXPECT_FALSE(std::regex_search(r.err, std::regex(R"(\d{11})"))) << r.err;  // no 300-digit DBL_MAX
}

// ---- Ordinary input answered with "no match" ------------------------------------------------

TEST_F(FirstHour, AClipIsFoundByItsPathAsTypedRelativeOrAbsolute) {
  // From the library's parent folder, as "lib/daz/09_06.bvh".
  const CliResult relative =
      run_cli_line("show lib/daz/09_06.bvh --db " + shell_quoted(db()), "cd " + shell_quoted(dir().path()) + " && ");
  EXPECT_EQ(relative.exit_code, 0) << relative.err;
  EXPECT_EQ(relative.out.rfind("daz/09_06.bvh\n", 0), 0u) << relative.out;
  const CliResult absolute = run_cli({"show", (lib() / "daz" / "09_06.bvh").string(), "--db", db()});
  EXPECT_EQ(absolute.exit_code, 0) << absolute.err;
  EXPECT_EQ(absolute.out.rfind("daz/09_06.bvh\n", 0), 0u) << absolute.out;
  // From inside the library's folder, "../lib/daz/02_03.bvh"; export takes it the same way.
  TempDir out;
  const CliResult exported = run_cli_line("export ../other/bandai2_run_normal_001.bvh --db " + shell_quoted(db()) +
                                              " --keyframes " + shell_quoted((out / "k.bvh").string()),
                                          "cd " + shell_quoted((lib() / "daz").string()) + " && ");
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_TRUE(fs::exists(out / "k.bvh"));
  // The failure of a file given by its path is found the same way.
  const CliResult failed = run_cli({"show", (lib() / "other" / "nan_value.bvh").string(), "--db", db()});
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_TRUE(has(failed.err, "mocapkf show: other/nan_value.bvh could not be indexed: ")) << failed.err;
}

TEST_F(FirstHour, AnUnknownMethodOrTypeIsAUsageErrorAndTypesIgnoreCase) {
  const CliResult method = run_cli({"query", "--db", db(), "--method", "amplitud"});
  EXPECT_EQ(method.exit_code, 2) << method.err;
  EXPECT_TRUE(has(method.err, "unknown key-frame method 'amplitud' (known: amplitude, ")) << method.err;
  const CliResult type = run_cli({"query", "--db", db(), "--type", "walkk"});
  EXPECT_EQ(type.exit_code, 2) << type.err;
  EXPECT_TRUE(has(type.err, "has motion type 'walkk' (its types: run)")) << type.err;
  const CliResult summary = run_cli({"query", "--summary", "--db", db(), "--type", "walkk"});
  EXPECT_EQ(summary.exit_code, 2) << summary.err;
  const CliResult upper = run_cli({"query", "--db", db(), "--type", "RUN"});
  EXPECT_EQ(upper.exit_code, 0) << upper.err;
  EXPECT_TRUE(has(upper.out, "daz/09_06.bvh")) << upper.out;
  EXPECT_TRUE(has(upper.out, "3 clips")) << upper.out;
}

TEST(FirstHourQuery, AFileThatIsNotSqliteIsNotAMocapkfIndex) {
  const std::string bvh = (kData / "cmu_daz" / "09_06.bvh").string();
  const CliResult r = run_cli({"query", "--db", bvh});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(has(r.err, "mocapkf query: " + bvh + ": not a mocapkf index (not an SQLite database")) << r.err;
  EXPECT_FALSE(has(r.err, "PRAGMA")) << r.err;
}

TEST(FirstHourFiles, AMissingFileIsOneMessageAndCodeOneForEveryCommand) {
  TempDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"info", "nosuch.bvh"},
        {"extract", "nosuch.bvh"},
        {"compare", "nosuch.bvh"},
        {"plot", "nosuch.bvh", "--out", (dir / "c.svg").string(), "--db", (dir / "none.sqlite").string()}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 1) << args[0] << ": " << r.err;
    EXPECT_TRUE(has(r.err, "mocapkf " + args[0] + ": nosuch.bvh: no such file")) << r.err;
    EXPECT_FALSE(has(r.err, "File does not exist")) << r.err;
  }
}

TEST_F(FirstHour, FailuresDoNotRepeatThePath) {
  const CliResult r = run_cli({"query", "--failures", "--db", db()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line))
    if (line.rfind("other/nan_value.bvh", 0) == 0) {
      ++rows;
      EXPECT_EQ(line.find("nan_value.bvh", std::string("other/nan_value.bvh").size()), std::string::npos) << line;
    }
  EXPECT_EQ(rows, 1) << r.out;
}

// ---- One clip, one frame numbering -----------------------------------------------------------

TEST_F(FirstHour, ShowAndExtractNumberKeyFramesAsTheFileDoes) {
  const CliResult json = run_cli({"show", "09_06", "--db", db(), "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const int first = j["first_frame"].get<int>();
  ASSERT_GT(first, 0);  // the DAZ clip's T-pose and blend-in are left out
  std::string expected;
  for (const auto& m : j["methods"])
    if (m["method"] == "amplitude") {
      std::vector<int> in_file;
      for (int f : m["keyframes"].get<std::vector<int>>()) {
        in_file.push_back(f + first);
        if (!expected.empty()) expected.push_back(' ');
        expected.append(std::to_string(f + first));
      }
      EXPECT_EQ(m["keyframes_in_file"].get<std::vector<int>>(), in_file);
    }
  ASSERT_FALSE(expected.empty());
  const CliResult text = run_cli({"show", "09_06", "--db", db()});
  EXPECT_TRUE(has(text.out, "Key frames (frames of the file):\n  amplitude (")) << text.out;
  EXPECT_TRUE(has(text.out, "\n    " + expected + "\n")) << text.out;
  // extract on the file gives the same frames, in the same numbering.
  const CliResult extract = run_cli({"extract", (lib() / "daz" / "09_06.bvh").string()});
  EXPECT_TRUE(has(extract.out, "key frames (file frames): " + expected + "\n")) << extract.out;
}

TEST(FirstHourCompare, EveryColumnMarksItsBest) {
  const CliResult r = run_cli({"compare", (kData / "cmu_daz" / "09_06.bvh").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);  // the clip
  std::getline(lines, line);  // the header
  const std::string header = line;
  std::vector<std::size_t> ends;  // where each metric column ends (right-aligned)
  for (const char* name : {"paper error", "rmse", "pos mean %h", "pos max %h"})
    ends.push_back(header.find(name) + std::string(name).size());
  std::vector<int> stars(ends.size(), 0);
  while (std::getline(lines, line))
    for (std::size_t c = 0; c < ends.size(); ++c)
      if (line.size() >= ends[c] && line.compare(ends[c] - 2, 2, " *") == 0) ++stars[c];
  for (std::size_t c = 0; c < ends.size(); ++c) EXPECT_GE(stars[c], 1) << "column " << c << "\n" << r.out;
}

// ---- Output that fits -------------------------------------------------------------------------

std::size_t widest_line(const std::string& text) {
  std::istringstream lines(text);
  std::size_t widest = 0;
  for (std::string line; std::getline(lines, line);) widest = std::max(widest, line.size());
  return widest;
}

TEST_F(FirstHour, TablesFitTheTerminalAndWideShowsEverything) {
  const std::string columns = "COLUMNS=80 ";
  for (const std::string command : {"query --summary", "query", "show 09_06"}) {
    const CliResult r = run_cli_line(command + " --db " + shell_quoted(db()), columns);
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    EXPECT_LE(widest_line(r.out), 80u) << command << ":\n" << r.out;
  }
  // A path longer than the terminal allows keeps its file name.
  const CliResult narrow = run_cli_line("query --db " + shell_quoted(db()), "COLUMNS=76 ");
  EXPECT_LE(widest_line(narrow.out), 76u) << narrow.out;
  EXPECT_TRUE(has(narrow.out, "...")) << narrow.out;
  EXPECT_TRUE(has(narrow.out, "_001.bvh")) << narrow.out;
  // --wide: every column, whatever the terminal.
  const CliResult wide = run_cli_line("query --summary --wide --db " + shell_quoted(db()), columns);
  EXPECT_TRUE(has(wide.out, "within 1cm %")) << wide.out;
  EXPECT_TRUE(has(wide.out, "median %")) << wide.out;
  // A small library's duration in seconds, not "0.00" hours: 09_06 + 02_03 at 120 fps and the
  // Bandai clip at 30 fps, 142 + 174 frames / 120 + 68 / 30 = 4.9 s.
  const CliResult summary = run_cli({"query", "--summary", "--db", db()});
  EXPECT_TRUE(std::regex_search(summary.out, std::regex(R"(\n\(all\)\s+amplitude\s+3\s+5 s\s)"))) << summary.out;
  EXPECT_FALSE(has(summary.out, "0.00 h")) << summary.out;
  // show's params: one setting per line, not one long JSON line.
  const CliResult show = run_cli({"show", "09_06", "--db", db()});
  EXPECT_TRUE(has(show.out, "\n  params\n    interp: \"linear\"\n")) << show.out;
  EXPECT_TRUE(has(show.out, "\n    settings.amplitude: {")) << show.out;
}

// ---- Smaller ---------------------------------------------------------------------------------

TEST(FirstHourHelp, ExitCodeFootersListWhatEachCommandReturns) {
  const CliResult top = run_cli({"--help"});
  EXPECT_TRUE(has(top.out, "5 another index run holds the database, 130 interrupted")) << top.out;
  for (const char* command : {"query", "show", "export"}) {
    const CliResult r = run_cli({command, "--help"});
    EXPECT_EQ(r.exit_code, 0);
    const std::size_t at = r.out.find("Exit codes:");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_FALSE(has(r.out.substr(at), " 3 ")) << command << ": " << r.out.substr(at);
    EXPECT_TRUE(has(r.out.substr(at), "4 no usable index")) << r.out.substr(at);
  }
}

TEST_F(FirstHour, PlotRefusesToOverwriteAndTakesAClipName) {
  TempDir out;
  const std::string svg = (out / "c.svg").string();
  const CliResult by_name = run_cli({"plot", "09_06", "--db", db(), "--out", svg});
  EXPECT_EQ(by_name.exit_code, 0) << by_name.err;
  ASSERT_TRUE(fs::exists(svg));
  const CliResult again = run_cli({"plot", "09_06", "--db", db(), "--out", svg});
  EXPECT_EQ(again.exit_code, 1) << again.err;
  EXPECT_TRUE(has(again.err, "mocapkf plot: " + svg + " exists; pass --force to overwrite it")) << again.err;
  EXPECT_EQ(run_cli({"plot", "09_06", "--db", db(), "--out", svg, "--force"}).exit_code, 0);
  const CliResult none = run_cli({"plot", "99_99", "--db", db(), "--out", (out / "n.svg").string()});
  EXPECT_EQ(none.exit_code, 1) << none.err;
  EXPECT_TRUE(has(none.err, "mocapkf plot: no clip matches '99_99'")) << none.err;
}

TEST_F(FirstHour, PlotNeverReplacesWhatItReadsNorWritesOneFileTwice) {
  TempDir out;
  const fs::path amc = out / "09_06-run.amc", asf = out / "09-run.asf";
  fs::copy_file(std::string(MOCAPKF_TEST_DATA) + "/cmu_asfamc/09_06-run.amc", amc);
  fs::copy_file(std::string(MOCAPKF_TEST_DATA) + "/cmu_asfamc/09-run.asf", asf);
  const auto size_of = [](const fs::path& p) { return fs::file_size(p); };
  const std::uintmax_t amc_size = size_of(amc), asf_size = size_of(asf);
  for (const fs::path& input : {amc, asf}) {
    const CliResult r = run_cli({"plot", amc.string(), "--out", input.string(), "--force"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(has(r.err, "it is never overwritten")) << r.err;
  }
  EXPECT_EQ(size_of(amc), amc_size);
  EXPECT_EQ(size_of(asf), asf_size);
  const std::string svg = (out / "x.svg").string();
  const CliResult twice = run_cli({"plot", amc.string(), "--out", svg, "--poses", svg});
  EXPECT_EQ(twice.exit_code, 2) << twice.err;
  EXPECT_TRUE(has(twice.err, "--out and --poses name the same file (" + svg + "); give each its own")) << twice.err;
  EXPECT_FALSE(fs::exists(svg));
}

}  // namespace
