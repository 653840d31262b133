// text::shell_quote, the one quoting of every command the project shows to paste: each word
// must reach the program as it is, whatever it holds, and nothing in it may run.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"
#include "text/shell_quote.hpp"

namespace mocapkf {
namespace {

namespace fs = std::filesystem;

// Names a downloaded library could hold: quotes, a command separator, command substitution both
// ways, spaces, a newline, and bytes that are not UTF-8.
const std::vector<std::string> kHostile = {"a\"';alert(1);'.bvh",
                                           "x'; touch pwned; '.bvh",
                                           "$(touch pwned).bvh",
                                           "`touch pwned`.bvh",
                                           "two  words.bvh",
                                           "new\nline.bvh",
                                           "tab\there.bvh",
                                           "it's",
                                           "'",
                                           "''\\'",
                                           "~/home.bvh",
                                           "*.bvh",
                                           "a=b",
                                           "-n",
                                           "bad\xff\xfe.bvh",
                                           "",
                                           "!event",
                                           "#comment",
                                           "{a,b}",
                                           "back\\slash"};

// Runs `script` with `shell` in `cwd`; stdout.
std::string run_script(const std::string& shell, const fs::path& cwd, const std::string& script) {
  const fs::path file = cwd / "script.sh";
  std::ofstream(file, std::ios::binary) << script;
  const std::string command = "cd '" + cwd.string() + "' && " + shell + " script.sh";
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ::pclose(pipe);
  fs::remove(file);
  return out;
}

// The argv a stub `mocapkf` prints for `command`: each argument, then NUL.
const std::string kStub = "mocapkf() { for a in \"$@\"; do printf '%s\\0' \"$a\"; done; }\n";

std::string joined(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) out.append(a).push_back('\0');
  return out;
}

TEST(ShellQuote, LeavesPlainWordsAsTheyAreAndSingleQuotesTheRest) {
  EXPECT_EQ(text::shell_quote("sample.sqlite"), "sample.sqlite");
  EXPECT_EQ(text::shell_quote("cmu/01_01.bvh"), "cmu/01_01.bvh");
  EXPECT_EQ(text::shell_quote("--db"), "--db");
  EXPECT_EQ(text::shell_quote("a@b%c+d,e:f"), "a@b%c+d,e:f");
  EXPECT_EQ(text::shell_quote(""), "''");
  EXPECT_EQ(text::shell_quote("two words"), "'two words'");
  EXPECT_EQ(text::shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(text::shell_quote("'"), "''\\'''");
  EXPECT_EQ(text::shell_quote("$(x)"), "'$(x)'");
  EXPECT_EQ(text::shell_quote("a=b"), "'a=b'");  // never taken for an assignment, wherever it stands
  EXPECT_EQ(text::shell_quote("new\nline"), "'new\nline'");
  EXPECT_EQ(text::shell_command({"mocapkf", "show", "it's", "--db", "x.sqlite"}),
            "mocapkf show 'it'\\''s' --db x.sqlite");
}

TEST(ShellQuote, EveryWordReachesTheProgramAsItIsAndNothingRunsInBashOrSh) {
  testing::TempDir dir{"mocapkf_shell_quote"};
  std::vector<std::string> args{"export"};
  args.insert(args.end(), kHostile.begin(), kHostile.end());
  std::vector<std::string> words{"mocapkf"};
  words.insert(words.end(), args.begin(), args.end());
  const std::string command = text::shell_command(words);
  for (const std::string shell : {"bash", "sh"}) {
    EXPECT_EQ(run_script(shell, dir.path(), kStub + command + "\n"), joined(args)) << shell << ": " << command;
    EXPECT_FALSE(fs::exists(dir / "pwned")) << shell;
  }
  // One word at a time too, each alone on its command line.
  for (const std::string& word : kHostile)
    EXPECT_EQ(run_script("bash", dir.path(), kStub + "mocapkf " + text::shell_quote(word) + "\n"), joined({word}))
        << text::shell_quote(word);
}

}  // namespace
}  // namespace mocapkf
