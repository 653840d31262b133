// End to end, a library the way users' disks really look: FIFOs, links to devices,
// absurd frame times, folders that cannot be read, deep nesting under a low descriptor limit,
// huge sparse files. `mocapkf index` must finish, say what failed and why, and never prune rows
// it cannot prove gone.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kData = MOCAPKF_TEST_DATA;

using Result = mocapkf::testing::CliResult;

// `html` with the four entities report::xml_escape writes turned back into characters.
std::string html_unescape(std::string html) {
  for (const auto& [entity, c] :
       {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
    for (std::size_t at = html.find(entity); at != std::string::npos; at = html.find(entity, at + c.size()))
      html.replace(at, entity.size(), c);
  return html;
}

// What pasting `commands` into bash in `cwd` passes to `mocapkf`, a stub there that prints each
// argument followed by NUL.
std::string argv_of(const fs::path& cwd, const std::string& commands) {
  const fs::path script = cwd.parent_path() / "pasted.sh";
  std::ofstream(script, std::ios::binary) << "mocapkf() { for a in \"$@\"; do printf '%s\\0' \"$a\"; done; }\n"
                                          << commands << '\n';
  std::string out;
  FILE* pipe = ::popen(("cd " + mocapkf::testing::shell_quoted(cwd.string()) + " && bash " +
                        mocapkf::testing::shell_quoted(script.string()))
                           .c_str(),
                       "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    lib_ = dir_ / "lib";
    fs::create_directories(lib_);
    db_ = dir_ / "index.sqlite";
  }

  // Runs the binary under `timeout` (a hang is a failure, not a stuck suite), optionally with a
  // shell prefix such as "ulimit -n 64;" and optionally as the unprivileged user nobody.
  Result run(const std::string& args, const std::string& prefix = "", bool unprivileged = false) const {
    const std::string as_nobody = unprivileged ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
    return mocapkf::testing::run_cli_line(args, prefix + as_nobody + "timeout 120 ");
  }
  Result index(const std::string& extra = "", const std::string& prefix = "", bool unprivileged = false) const {
    return run("index '" + lib_.string() + "' --db '" + db_.string() + "' --json " + extra, prefix, unprivileged);
  }
  std::set<std::string> indexed_paths() const {
    std::set<std::string> out;
    for (const auto& c : json::parse(run("query --db '" + db_.string() + "' --json").out))
      out.insert(c["path"].get<std::string>());
    return out;
  }
  std::map<std::string, std::string> failures() const {
    std::map<std::string, std::string> out;
    for (const auto& f : json::parse(run("query --failures --db '" + db_.string() + "' --json").out))
      out[f["path"].get<std::string>()] = f["error"].get<std::string>();
    return out;
  }
  void copy(const std::string& from, const std::string& to) const {
    fs::create_directories((lib_ / to).parent_path());
    fs::copy_file(kData / from, lib_ / to);
  }

  mocapkf::testing::TempDir dir_{"mocapkf_hostile"};
  fs::path lib_, db_;
};

}  // namespace

TEST_F(Hostile, SpecialFilesAndAbsurdFrameTimesAreFailuresOfTheirOwnNotAHangOrACrash) {
  copy("cmu_mb/05_06.bvh", "good.bvh");
  ASSERT_EQ(::mkfifo((lib_ / "fifo.bvh").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", lib_ / "zero.bvh");
  fs::create_directories(lib_ / "amc");
  ASSERT_EQ(::mkfifo((lib_ / "amc/01.asf").c_str(), 0600), 0);  // the FIFO that hung `index` forever
  copy("cmu_asfamc/09_06-run.amc", "amc/01_01.amc");
  const std::string good = mocapkf::testing::read_file(kData / "other/bandai2_run_normal_001.bvh");
  std::ofstream(lib_ / "tiny_frames.bvh")
      << std::regex_replace(good, std::regex("Frame Time:[^\\n]*"), "Frame Time: 1e-12");

  const Result r = index("--methods amplitude,saliency");
  ASSERT_EQ(r.exit_code, 3) << r.err;  // completed, with failures: no hang (timeout), no crash
  const json s = json::parse(r.out);
  EXPECT_EQ(s["seen"], 5);
  EXPECT_EQ(s["indexed"], 1);
  EXPECT_EQ(s["failed"], 4);
  EXPECT_EQ(indexed_paths(), std::set<std::string>{"good.bvh"});
  const auto f = failures();
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f.at("fifo.bvh"), "fifo.bvh: it is a FIFO (named pipe), not a regular file (only regular files are read)");
  EXPECT_EQ(f.at("zero.bvh"), "zero.bvh: it is a character device, not a regular file (only regular files are read)");
  EXPECT_NE(f.at("amc/01_01.amc").find("its skeleton 01.asf cannot be used: it is a FIFO"), std::string::npos);
  EXPECT_NE(f.at("tiny_frames.bvh").find("frame time '1e-12' s is outside the plausible range"), std::string::npos);

  // info and extract on the same files answer at once too.
  const Result info = run("info '" + (lib_ / "fifo.bvh").string() + "' '" + (lib_ / "zero.bvh").string() + "'");
  EXPECT_EQ(info.exit_code, 1);
  EXPECT_NE(info.err.find("it is a FIFO"), std::string::npos) << info.err;
  EXPECT_NE(info.err.find("a character device"), std::string::npos) << info.err;
  EXPECT_EQ(run("extract '" + (lib_ / "fifo.bvh").string() + "'").exit_code, 1);
  EXPECT_EQ(run("compare '" + (lib_ / "tiny_frames.bvh").string() + "'").exit_code, 1);
}

TEST_F(Hostile, DeepNestingUnderALowDescriptorLimitLosesNothingWithPrune) {
  // 20 folders and one 100 levels deep, `ulimit -n 64`: the old walk stopped at the first
  // folder it could not open and --prune then deleted 7 of the 21 clips.
  for (int i = 0; i < 20; ++i) copy("cmu_mb/05_06.bvh", std::to_string(i) + "_f/c.bvh");
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += std::to_string(i) + "_d/";
  copy("cmu_mb/05_06.bvh", deep + "deep.bvh");

  ASSERT_EQ(index().exit_code, 0);
  ASSERT_EQ(indexed_paths().size(), 21u);
  const Result again = index("--prune --force --threads 2", "ulimit -n 64; ");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(indexed_paths().size(), 21u);
}

TEST_F(Hostile, AnUnreadableFolderIsReportedAndNothingUnderItIsPruned) {
  copy("cmu_mb/05_06.bvh", "a/one.bvh");
  copy("cmu_mb/05_06.bvh", "locked/sub/two.bvh");
  copy("cmu_mb/05_06.bvh", "z/three.bvh");
  const bool root = ::geteuid() == 0;
  if (root) {
    // Root reads every folder whatever its mode: run the index as nobody instead, which needs
    // the scratch folder and the database to be theirs to write.
    if (run("--version", "", true).exit_code != 0) GTEST_SKIP() << "setpriv cannot drop to nobody here";
    fs::permissions(dir_.path(), fs::perms::all);
  }
  ASSERT_EQ(index("", "", root).exit_code, 0);
  ASSERT_EQ(indexed_paths().size(), 3u);

  fs::permissions(lib_ / "locked", fs::perms::none);
  const Result r = index("--prune", "", root);
  fs::permissions(lib_ / "locked", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                       fs::perms::others_read | fs::perms::others_exec);
  EXPECT_EQ(r.exit_code, 3) << r.err;  // a folder failed: not a clean run
  EXPECT_NE(r.err.find("locked/: cannot list the folder: Permission denied"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(r.out)["failed"], 1);
  EXPECT_EQ(indexed_paths(), (std::set<std::string>{"a/one.bvh", "locked/sub/two.bvh", "z/three.bvh"}));
  const auto f = failures();
  ASSERT_EQ(f.count("locked/"), 1u);
  EXPECT_EQ(f.at("locked/"), "locked/: cannot list the folder: Permission denied");

  // Readable again: the folder's failure goes, and its clips are still there.
  const Result ok = index("--prune", "", root);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(failures().empty());
  EXPECT_EQ(indexed_paths().size(), 3u);
}

TEST_F(Hostile, AHugeSparseFileIsRefusedForItsSize) {
  copy("cmu_mb/05_06.bvh", "good.bvh");
  { std::ofstream(lib_ / "huge.bvh") << "HIERARCHY\n"; }
  fs::resize_file(lib_ / "huge.bvh", std::uint64_t{3} << 30);
  const Result r = index();
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(
      failures().at("huge.bvh").find("more than the limit of 64 MiB for a motion file (raise it with --max-file-mb)"),
      std::string::npos);
}

TEST_F(Hostile, NamesThatAreNotUtf8OrHoldEscapeCodesBreakNoReaderAndReachNoTerminalRaw) {
  copy("cmu_mb/05_06.bvh", "good.bvh");
  copy("cmu_mb/05_06.bvh", std::string("bad\xff\xfe.bvh"));
  copy("cmu_mb/05_06.bvh", std::string("esc\x1b[31mred.bvh"));
  ASSERT_EQ(index().exit_code, 0);

  const Result q = run("query --db '" + db_.string() + "' --json");
  ASSERT_EQ(q.exit_code, 0) << q.err;  // was exit 4, nlohmann type_error 316, for the whole index
  const json clips = json::parse(q.out);
  ASSERT_EQ(clips.size(), 3u);
  std::set<std::string> paths;
  for (const auto& c : clips) paths.insert(c["path"].get<std::string>());
  EXPECT_EQ(paths.count("bad\xEF\xBF\xBD\xEF\xBF\xBD.bvh"), 1u);  // each invalid byte → U+FFFD
  EXPECT_EQ(paths.count("esc\x1b[31mred.bvh"), 1u);               // JSON escapes ESC itself (\u001b)
  EXPECT_EQ(q.out.find('\x1b'), std::string::npos);

  const Result show = run("show 'esc\x1b[31mred.bvh' --db '" + db_.string() + "' --json");
  EXPECT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NO_THROW(json::parse(show.out));
  const Result show_bad = run("show 'bad\xff\xfe.bvh' --db '" + db_.string() + "' --json");
  EXPECT_EQ(show_bad.exit_code, 0) << show_bad.err;
  EXPECT_NO_THROW(json::parse(show_bad.out));
  const Result extract = run("extract '" + (lib_ / "bad\xff\xfe.bvh").string() + "' --json");
  EXPECT_EQ(extract.exit_code, 0) << extract.err;
  EXPECT_NO_THROW(json::parse(extract.out));

  // Tables print the escape and the invalid bytes as \xNN.
  const Result table = run("query --db '" + db_.string() + "'");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_EQ(table.out.find('\x1b'), std::string::npos);
  EXPECT_NE(table.out.find("esc\\x1B[31mred.bvh"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("bad\\xFF\\xFE.bvh"), std::string::npos) << table.out;
  const Result text = run("show 'esc\x1b[31mred.bvh' --db '" + db_.string() + "'");
  EXPECT_EQ(text.out.find('\x1b'), std::string::npos);
}

// The site of the same library: its data files are JSON too, and `browse` used to exit 4 with
// nlohmann's type_error 316 on the first name that is not UTF-8.
TEST_F(Hostile, BrowseWritesTheSiteOfNamesThatAreNotUtf8OrHoldEscapeCodes) {
  copy("cmu_mb/05_06.bvh", "good.bvh");
  copy("cmu_mb/05_06.bvh", std::string("bad\xff\xfe.bvh"));
  copy("cmu_mb/05_06.bvh", std::string("esc\x1b[31mred.bvh"));
  ASSERT_EQ(index().exit_code, 0);

  const fs::path out = dir_ / "site";
  const Result r = run("browse --db '" + db_.string() + "' --out '" + out.string() + "' --threads 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report["pages"], 3);
  EXPECT_EQ(report["playable"], 3);  // every source was found and read, whatever its name
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);

  // The library data is a script holding one JSON value: valid, with each invalid byte as
  // U+FFFD (as `query --json` prints it) and ESC escaped by JSON itself.
  const std::string prefix = "window.MKF_LIBRARY = ";
  std::string lib = mocapkf::testing::read_file(out / "data/library.js");
  ASSERT_EQ(lib.rfind(prefix, 0), 0u);
  EXPECT_EQ(lib.find('\x1b'), std::string::npos);
  lib = lib.substr(prefix.size(), lib.rfind(';') - prefix.size());
  const json data = json::parse(lib);
  std::set<std::string> paths;
  std::set<std::string> slugs;
  for (const auto& row : data["clips"]) {
    slugs.insert(row[0].get<std::string>());
    paths.insert(row[6].get<std::string>());
  }
  EXPECT_EQ(paths, (std::set<std::string>{"bad\xEF\xBF\xBD\xEF\xBF\xBD.bvh", "esc\x1b[31mred.bvh", "good.bvh"}));
  // Every clip has its page and its playback data, which is JSON after its prefix too.
  for (const std::string& slug : slugs) {
    EXPECT_TRUE(fs::exists(out / "clips" / (slug + ".html"))) << slug;
    std::string play = mocapkf::testing::read_file(out / "play" / (slug + ".js"));
    ASSERT_EQ(play.rfind("window.MKF_PLAY = ", 0), 0u) << slug;
    play = play.substr(std::string("window.MKF_PLAY = ").size());
    EXPECT_EQ(json::parse(play.substr(0, play.rfind(';')))["slug"], slug);
  }
  // A second run reads its own state file back and rewrites nothing.
  const Result again = run("browse --db '" + db_.string() + "' --out '" + out.string() + "' --threads 1 --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(json::parse(again.out)["unchanged"], 3);
}

// A clip page shows the export commands to copy. Pasted into a shell, each must run `mocapkf
// export` with exactly the clip's path, the index and the output names, whatever the names hold:
// the page used to wrap the path in single quotes without escaping the quotes inside, and left
// the output names bare, so `x'; touch pwned; '.bvh` ran `touch pwned`. Here the shown commands
// run through bash with `mocapkf` a stub that prints its arguments.
TEST_F(Hostile, TheSitesExportCommandsPassEveryNameAsItIsAndRunNothingElse) {
  const std::vector<std::string> names = {"a\"';alert(1);'.bvh", "x'; touch pwned; '.bvh", "$(touch pwned).bvh",
                                          "`touch pwned`.bvh",   "two  words.bvh",         "new\nline.bvh"};
  for (const std::string& name : names) copy("other/bandai2_run_normal_001.bvh", name);
  const fs::path db = dir_ / "it's $(db).sqlite";
  const fs::path out = dir_ / "site";
  using mocapkf::testing::run_cli;
  ASSERT_EQ(run_cli({"index", lib_.string(), "--db", db.string(), "--methods", "amplitude,uniform"}).exit_code, 0);
  const Result site = run_cli({"browse", "--db", db.string(), "--out", out.string(), "--threads", "1"});
  ASSERT_EQ(site.exit_code, 0) << site.err;

  // slug → path, from the library data.
  const std::string prefix = "window.MKF_LIBRARY = ";
  const std::string lib = mocapkf::testing::read_file(out / "data/library.js");
  const json data = json::parse(lib.substr(prefix.size(), lib.rfind(';') - prefix.size()));
  ASSERT_EQ(data["clips"].size(), names.size());
  const fs::path scratch = dir_ / "paste";
  fs::create_directories(scratch);
  std::set<std::string> seen;
  for (const auto& row : data["clips"]) {
    const std::string slug = row[0].get<std::string>(), path = row[6].get<std::string>();
    seen.insert(path);
    const std::string html = mocapkf::testing::read_file(out / "clips" / (slug + ".html"));
    const std::string open = "<pre class=\"cmd\">";
    const std::size_t from = html.find(open);
    ASSERT_NE(from, std::string::npos) << slug;
    const std::string shown =
        html_unescape(html.substr(from + open.size(), html.find("</pre>", from) - from - open.size()));

    std::string expected;
    // The outputs are named after the trial when the labels give one, else after the file.
    const std::string trial = row[1].get<std::string>();
    const std::string stem = trial.empty() ? fs::path(path).stem().string() : trial;
    for (const std::string method : {"amplitude", "uniform"})
      for (const std::string& arg :
           {std::string("export"), path, std::string("--db"), db.string(), std::string("--method"), std::string(method),
            std::string("--keyframes"), stem + "-" + method + "-keys.bvh", std::string("--reconstructed"),
            stem + "-" + method + "-rebuilt.bvh", std::string("--gltf"), stem + "-" + method + ".glb"})
        expected.append(arg).push_back('\0');
    EXPECT_EQ(argv_of(scratch, shown), expected) << shown;
  }
  EXPECT_EQ(seen, std::set<std::string>(names.begin(), names.end()));
  EXPECT_TRUE(fs::is_empty(scratch)) << "a pasted command ran something";  // no `pwned`
}

TEST_F(Hostile, ExportRefusesExistingFilesWithoutForceAndNeverOverwritesTheLibrary) {
  copy("cmu_mb/05_06.bvh", "05_06.bvh");
  ASSERT_EQ(index().exit_code, 0);
  const std::string source_before = mocapkf::testing::read_file(lib_ / "05_06.bvh");
  const fs::path out = dir_ / "keys.bvh";
  std::ofstream(out) << "precious";
  const std::string base = "export 05_06 --db '" + db_.string() + "' --keyframes ";

  Result r = run(base + "'" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("exists; pass --force to overwrite it"), std::string::npos) << r.err;
  EXPECT_EQ(mocapkf::testing::read_file(out), "precious");
  r = run(base + "'" + out.string() + "' --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(mocapkf::testing::read_file(out).rfind("HIERARCHY", 0), 0u);

  // The source clip itself, directly or through a link: refused even with --force.
  fs::create_symlink(lib_ / "05_06.bvh", dir_ / "link.bvh");
  for (const fs::path& target : {lib_ / "05_06.bvh", dir_ / "link.bvh"}) {
    r = run(base + "'" + target.string() + "' --force");
    EXPECT_EQ(r.exit_code, 1) << target;
    EXPECT_NE(r.err.find("is a file of the indexed library"), std::string::npos) << r.err;
  }
  EXPECT_EQ(mocapkf::testing::read_file(lib_ / "05_06.bvh"), source_before);
}

// A hand-made BVH whose joints `Left Arm` and `Left_Arm` are one word apart: export used to write
// `Left_Arm` twice, a file no reader accepts. Now the written names are unique, the mapping is
// on stderr and in --json, and the file reads back with the clip's motion.
TEST_F(Hostile, ExportMakesCollidingJointNamesUniqueAndTheFileReadsBack) {
  std::ostringstream bvh;
  bvh << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
         "Yrotation\n"
         "\tJOINT Left Arm\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "\t\tJOINT Left_Arm\n\t\t{\n\t\t\tOFFSET 0 10 0\n\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "\t\t\tEnd Site\n\t\t\t{\n\t\t\t\tOFFSET 0 10 0\n\t\t\t}\n\t\t}\n\t}\n}\n"
         "MOTION\nFrames: 60\nFrame Time: 0.0333333\n";
  for (int f = 0; f < 60; ++f) bvh << f << " 90 0 0 0 0 " << (f % 20) * 4 << " 0 0 " << 80 - (f % 30) * 2 << " 10 0\n";
  std::ofstream(lib_ / "names.bvh") << bvh.str();
  ASSERT_EQ(index().exit_code, 0);

  const fs::path keys = dir_ / "keys.bvh";
  const fs::path rebuilt = dir_ / "rebuilt.bvh";
  const Result r = run("export names --db '" + db_.string() + "' --json --keyframes '" + keys.string() +
                       "' --reconstructed '" + rebuilt.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  ASSERT_EQ(report["renamed_joints"].size(), 1u) << r.out;
  EXPECT_EQ(report["renamed_joints"][0]["joint"], "Left Arm");
  EXPECT_EQ(report["renamed_joints"][0]["written"], "Left_Arm_2");
  EXPECT_NE(r.err.find("joint 'Left Arm' is written as 'Left_Arm_2'"), std::string::npos) << r.err;

  // Both files read back (info exits 0 only when every file parses) with the clip's channels.
  const Result info = run("info --json '" + keys.string() + "' '" + rebuilt.string() + "'");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  std::istringstream lines(info.out);
  std::string line;
  std::vector<json> files;
  while (std::getline(lines, line)) files.push_back(json::parse(line));
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0]["channels"], 12);
  EXPECT_EQ(files[0]["frames"], report["k"]);
  EXPECT_EQ(files[1]["frames"], 60);
  const std::string text = mocapkf::testing::read_file(keys);
  EXPECT_NE(text.find("JOINT Left_Arm_2\n"), std::string::npos);
  EXPECT_NE(text.find("JOINT Left_Arm\n"), std::string::npos);

  // A clip with nothing to rename says so with an empty list.
  copy("cmu_mb/05_06.bvh", "05_06.bvh");
  ASSERT_EQ(index().exit_code, 0);
  const Result plain =
      run("export 05_06 --db '" + db_.string() + "' --json --keyframes '" + (dir_ / "plain.bvh").string() + "'");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(json::parse(plain.out)["renamed_joints"].empty());
}

// An index in a folder its reader cannot write, the database file read-only too. Readers open it
// read-only; a WAL database's first read wants to create `<db>-shm` next to it, which used to
// fail every reader with "attempt to write a readonly database". Root writes whatever the
// modes, so as root the readers run as nobody (as the unreadable-folder test does).
TEST_F(Hostile, AnIndexInAReadOnlyFolderIsQueryableByEveryReader) {
  copy("cmu_mb/05_06.bvh", "05_06.bvh");
  ASSERT_EQ(index().exit_code, 0);
  ASSERT_FALSE(fs::exists(db_.string() + "-wal"));  // the writer checkpointed and removed its log
  const bool root = ::geteuid() == 0;
  if (root && run("--version", "", true).exit_code != 0) GTEST_SKIP() << "setpriv cannot drop to nobody here";
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  fs::permissions(out, fs::perms::all);
  // Read-only for the reader: as nobody, the root-owned 0755 folder and 0644 file already are.
  fs::permissions(db_, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  if (root)
    fs::permissions(dir_.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                     fs::perms::others_read | fs::perms::others_exec);
  else
    fs::permissions(dir_.path(), fs::perms::owner_read | fs::perms::owner_exec);
  auto listing = [&] {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_.path())) names.insert(e.path().filename().string());
    return names;
  };
  const std::set<std::string> before = listing();
  const std::string db = " --db '" + db_.string() + "'";

  const Result q = run("query --json" + db, "", root);
  ASSERT_EQ(q.exit_code, 0) << q.err;
  ASSERT_EQ(json::parse(q.out).size(), 1u);
  EXPECT_EQ(json::parse(q.out)[0]["path"], "05_06.bvh");
  const Result show = run("show 05_06 --json" + db, "", root);
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_EQ(json::parse(show.out)["frames"], 885);
  const Result exported = run("export 05_06 --keyframes '" + (out / "k.bvh").string() + "'" + db, "", root);
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_TRUE(fs::exists(out / "k.bvh"));
  const Result site = run("browse --out '" + (out / "site").string() + "' --threads 1" + db, "", root);
  EXPECT_EQ(site.exit_code, 0) << site.err;
  EXPECT_TRUE(fs::exists(out / "site/index.html"));
  EXPECT_EQ(listing(), before);  // no -shm, no -wal: nothing written next to the index

  // A log left by a running or killed writer cannot be replayed read-only: said, not misread.
  if (!root) fs::permissions(dir_.path(), fs::perms::owner_all);
  std::ofstream(db_.string() + "-wal").put('x');
  if (!root) fs::permissions(dir_.path(), fs::perms::owner_read | fs::perms::owner_exec);
  const Result stale = run("query" + db, "", root);
  EXPECT_EQ(stale.exit_code, 4);
  EXPECT_NE(stale.err.find("its folder is not writable and it has a log (index.sqlite-wal)"), std::string::npos)
      << stale.err;
  fs::permissions(dir_.path(), fs::perms::owner_all);
}

// A write that fails in the OS before the schema exists, as on a full disk. `ulimit -f 64` caps
// every file at 32 KiB (SIGXFSZ ignored, so write() fails instead of killing the process): the
// write-ahead log of the schema transaction fails at its first frames. SQLite then has rolled
// the transaction back by itself, and the migration's own ROLLBACK used to fail and replace the
// cause with "cannot rollback - no transaction is active".
TEST_F(Hostile, AWriteFailureBeforeTheSchemaExistsNamesTheCause) {
  copy("cmu_mb/05_06.bvh", "05_06.bvh");
  const Result r = index("", "trap '' XFSZ; ulimit -f 64; ");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.err.find("cannot rollback"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("mocapkf index: " + db_.string() + ": ", 0), 0u) << r.err;
  const bool cause =
      r.err.find("database or disk is full") != std::string::npos || r.err.find("disk I/O error") != std::string::npos;
  EXPECT_TRUE(cause) << r.err;
  // Room again: the same database is built from scratch.
  EXPECT_EQ(index().exit_code, 0);
  EXPECT_EQ(indexed_paths(), std::set<std::string>{"05_06.bvh"});
}

// The walk and the reader name what a file is: the issue saw a link loop reported as "no such
// file" and a FIFO as "vanished or a broken link?". Through `index` into `failures`, and `info`.
TEST_F(Hostile, ALinkLoopABrokenLinkAndAFifoAreReportedForWhatTheyAre) {
  copy("cmu_mb/05_06.bvh", "good.bvh");
  fs::create_symlink("b.bvh", lib_ / "a.bvh");
  fs::create_symlink("a.bvh", lib_ / "b.bvh");
  fs::create_symlink("self.bvh", lib_ / "self.bvh");
  fs::create_symlink("nowhere.bvh", lib_ / "dangling.bvh");
  ASSERT_EQ(::mkfifo((lib_ / "pipe.bvh").c_str(), 0600), 0);
  const Result r = index();
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(json::parse(r.out)["failed"], 5);
  const std::string loop = ": a symbolic link loop (too many levels of symbolic links)";
  const std::map<std::string, std::string> expected{
      {"a.bvh", "a.bvh" + loop},
      {"b.bvh", "b.bvh" + loop},
      {"self.bvh", "self.bvh" + loop},
      {"dangling.bvh", "dangling.bvh: a broken symbolic link (its target does not exist)"},
      {"pipe.bvh", "pipe.bvh: it is a FIFO (named pipe), not a regular file (only regular files are read)"}};
  EXPECT_EQ(failures(), expected);
  const Result info = run("info '" + (lib_ / "self.bvh").string() + "' '" + (lib_ / "pipe.bvh").string() + "'");
  EXPECT_EQ(info.exit_code, 1);
  EXPECT_NE(info.err.find("self.bvh" + loop), std::string::npos) << info.err;
  EXPECT_NE(info.err.find("pipe.bvh: it is a FIFO (named pipe), not a regular file"), std::string::npos) << info.err;
}
