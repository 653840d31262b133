// `mocapkf synth`'s source folder: the default is tests/data relative to the working folder (the
// binary carries no checkout path), and a missing one is an error that names it.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using mocapkf::testing::CliResult;
using mocapkf::testing::run_cli_line;
using mocapkf::testing::shell_quoted;
using mocapkf::testing::TempDir;

const fs::path kData = MOCAPKF_TEST_DATA;

std::size_t count_bvh(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.path().extension() == ".bvh";
  return n;
}

TEST(SynthCommand, ByDefaultItReadsTestsDataUnderTheWorkingFolder) {
  TempDir dir;
  const fs::path repo = kData.parent_path().parent_path();  // <repo>/tests/data
  const CliResult r =
      run_cli_line("synth --out " + shell_quoted((dir / "lib").string()) + " --clips 3 --frames-total 600",
                   "cd " + shell_quoted(repo.string()) + " && ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_bvh(dir / "lib"), 3u);
}

TEST(SynthCommand, WithoutTestsDataUnderTheWorkingFolderItSaysWhereItLookedAndExitsFour) {
  TempDir dir;
  const CliResult r =
      run_cli_line("synth --out " + shell_quoted((dir / "lib").string()) + " --clips 3 --frames-total 600",
                   "cd " + shell_quoted(dir.path().string()) + " && ");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("no folder of source clips at 'tests/data'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((dir.path() / "tests/data").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--data"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "lib"));
}

TEST(SynthCommand, AnExplicitDataFolderWorksFromAnyWorkingFolder) {
  TempDir dir;
  const CliResult r = run_cli_line("synth --data " + shell_quoted(kData.string()) + " --out " +
                                       shell_quoted((dir / "lib").string()) + " --clips 2 --frames-total 400",
                                   "cd " + shell_quoted(dir.path().string()) + " && ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_bvh(dir / "lib"), 2u);
}

}  // namespace
