// One exception → exit-code policy for every command (src/cli/exit_policy.hpp), run as a user
// runs them: a file given to a command that cannot be read is 1, an index or folder a command
// cannot work with is 4, a bad command line is 2; each failure is named once on stderr as
// "mocapkf COMMAND: ...".
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using mocapkf::testing::CliResult;
using mocapkf::testing::run_cli;
using mocapkf::testing::TempDir;

const fs::path kCorpus = MOCAPKF_ERROR_CORPUS;
const fs::path kData = MOCAPKF_TEST_DATA;
const std::string kBroken = (kCorpus / "nan_value.bvh").string();

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The code, and the one line on stderr that names the command and the file.
void expect_failure(const CliResult& r, int code, const std::string& command, const std::string& named) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(occurrences(r.err, "mocapkf " + command + ": "), 1) << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
}

}  // namespace

TEST(ExitCodes, AnUnreadableInputFileIsOneForEveryCommandThatReadsFiles) {
  TempDir dir;
  expect_failure(run_cli({"extract", kBroken}), 1, "extract", "nan_value.bvh");
  expect_failure(run_cli({"plot", kBroken, "--out", (dir / "c.svg").string()}), 1, "plot", "nan_value.bvh");
  expect_failure(run_cli({"compare", kBroken}), 1, "compare", "nan_value.bvh");
  EXPECT_FALSE(fs::exists(dir / "c.svg"));
}

TEST(ExitCodes, ExtractJsonAnswersOnStdoutTooAndKeepsTheCode) {
  const CliResult r = run_cli({"extract", kBroken, "--json"});
  expect_failure(r, 1, "extract", "nan_value.bvh");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["file"], kBroken);
  EXPECT_NE(j["error"].get<std::string>().find("NaN"), std::string::npos) << r.out;
}

TEST(ExitCodes, AnIndexThatCannotBeWorkedWithIsFour) {
  TempDir dir;
  // Not an SQLite file: every reader fails to open it (db::DbError), and index will not write it.
  const std::string db = dir.touch("bogus.sqlite", std::string(4096, 'x')).string();
  expect_failure(run_cli({"query", "--db", db}), 4, "query", "bogus.sqlite");
  expect_failure(run_cli({"show", "01_01", "--db", db}), 4, "show", "bogus.sqlite");
  expect_failure(run_cli({"export", "01_01", "--db", db, "--keyframes", (dir / "k.bvh").string()}), 4, "export",
                 "bogus.sqlite");
  expect_failure(run_cli({"index", (kData / "other").string(), "--db", db}), 4, "index", "bogus.sqlite");
}

TEST(ExitCodes, AnyOtherFailureOfAnIndexOrLibraryCommandIsFour) {
  TempDir dir;
  // A labels file with a bad line: index stops before it writes anything.
  const std::string labels = dir.touch("labels.tsv", "01_01\n").string();
  const std::string db = (dir / "i.sqlite").string();
  expect_failure(run_cli({"index", (kData / "other").string(), "--db", db, "--labels", labels}), 4, "index",
                 "labels.tsv");
  // synth onto a path that is a file, not a folder (a std::filesystem error).
  const std::string file = dir.touch("taken", "x").string();
  expect_failure(run_cli({"synth", "--data", kData.string(), "--out", file, "--clips", "2", "--frames-total", "200"}),
                 4, "synth", "taken");
}

TEST(ExitCodes, ABadCommandLineIsTwo) {
  EXPECT_EQ(run_cli({"extract"}).exit_code, 2);
  EXPECT_EQ(run_cli({"index", (kData / "other").string(), "--shard", "3/2", "--db", "x.sqlite"}).exit_code, 2);
  EXPECT_EQ(run_cli({"export", "01_01", "--db", "x.sqlite"}).exit_code, 2);  // neither --keyframes nor --reconstructed
  EXPECT_EQ(run_cli({"nosuchcommand"}).exit_code, 2);
}

// browse's player options: a method the index does not hold is a bad command line (2), named
// with its option and the valid methods, and nothing is written; good ones are echoed by --json.
// Without the option the player carries budget's rebuilds alone (amplitude's in an index without
// budget), at 15 samples a second; `all` carries every method.
TEST(ExitCodes, ABrowsePlayerMethodTheIndexDoesNotHoldIsTwoAndListsTheValidOnes) {
  TempDir dir;
  fs::create_directories(dir / "lib");
  dir.copy(kData / "other" / "sinusoidal.bvh", "lib/sinusoidal.bvh");
  const std::string db = (dir / "i.sqlite").string();
  ASSERT_EQ(run_cli({"index", (dir / "lib").string(), "--db", db, "--methods", "amplitude,budget"}).exit_code, 0);
  const std::string out = (dir / "site").string();
  const CliResult unknown = run_cli({"browse", "--db", db, "--out", out, "--player-methods", "budget,nearopt"});
  expect_failure(unknown, 2, "browse", "--player-methods: 'nearopt' is not a method of this index");
  EXPECT_NE(unknown.err.find("the index's methods are amplitude, budget; or all, or none"), std::string::npos)
      << unknown.err;
  const CliResult mixed = run_cli({"browse", "--db", db, "--out", out, "--player-methods", "none,budget"});
  expect_failure(mixed, 2, "browse", "--player-methods: none cannot be combined with methods");
  const CliResult all_and = run_cli({"browse", "--db", db, "--out", out, "--player-methods", "budget,all"});
  expect_failure(all_and, 2, "browse", "--player-methods: all cannot be combined with methods");
  EXPECT_EQ(run_cli({"browse", "--db", db, "--out", out, "--player-curves", "other"}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "site"));
  const CliResult ok =
      run_cli({"browse", "--db", db, "--out", out, "--player-methods", "budget", "--player-curves", "own", "--json"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const nlohmann::json j = nlohmann::json::parse(ok.out);
  EXPECT_EQ(j["player_methods"], nlohmann::json({"budget"}));
  EXPECT_EQ(j["player_curves"], "own");
  const nlohmann::json light = nlohmann::json::parse(run_cli({"browse", "--db", db, "--out", out, "--json"}).out);
  EXPECT_EQ(light["player_methods"], nlohmann::json({"budget"}));
  EXPECT_EQ(light["player_curves"], "both");
  EXPECT_EQ(light["playback_fps"], 15);
  const nlohmann::json all = nlohmann::json::parse(
      run_cli({"browse", "--db", db, "--out", out, "--player-methods", "all", "--playback-fps", "30", "--json"}).out);
  EXPECT_EQ(all["player_methods"], nlohmann::json({"amplitude", "budget"}));
  EXPECT_EQ(all["player_curves"], "both");
  EXPECT_EQ(all["playback_fps"], 30);
  EXPECT_EQ(all["rendered"], 1);  // a different player: its play file and page again
  // An index without budget: the paper's method is the default player's.
  const std::string paper_db = (dir / "paper.sqlite").string();
  ASSERT_EQ(run_cli({"index", (dir / "lib").string(), "--db", paper_db, "--methods", "uniform,amplitude"}).exit_code,
            0);
  const nlohmann::json paper =
      nlohmann::json::parse(run_cli({"browse", "--db", paper_db, "--out", (dir / "paper").string(), "--json"}).out);
  EXPECT_EQ(paper["player_methods"], nlohmann::json({"amplitude"}));
}
