// End to end: `mocapkf index --shard I/N` and `mocapkf merge`. The merged index equals a
// one-machine index (apart from run ids and timestamps) for N = 1, 3, 7 on the real test clips
// and on a synthetic library; every table is copied; re-merging copies only what changed; every
// bad input is a clear error that leaves the merged index as it was.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <sstream>

#include <sqlite3.h>
#include <nlohmann/json.hpp>

#include "db/merge.hpp"
#include "db/schema.hpp"
#include "db/sqlite.hpp"
#include "db/writer.hpp"
#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kData = MOCAPKF_TEST_DATA;

struct CommandResult {
  int code = -1;
  std::string out;
  std::string err;
};

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

class MergeTest : public ::testing::Test {
 protected:
  mocapkf::testing::TempDir dir_{"mocapkf_merge"};

  CommandResult run(const std::string& args) const {
    mocapkf::testing::CliResult r = mocapkf::testing::run_cli_line(args);
    return {r.exit_code, std::move(r.out), std::move(r.err)};
  }

  // Indexes every shard of `lib` into dir/<tag>/shard-I.sqlite; returns the files.
  std::vector<fs::path> index_shards(const fs::path& lib, std::uint32_t n, const std::string& tag,
                                     const std::string& extra = "") const {
    std::vector<fs::path> files;
    fs::create_directories(dir_ / tag);
    for (std::uint32_t i = 0; i < n; ++i) {
      files.push_back(dir_ / tag / ("shard-" + std::to_string(i) + ".sqlite"));
      const CommandResult r = run("index " + q(lib) + " --threads 2 --shard " + std::to_string(i) + "/" +
                                  std::to_string(n) + " --db " + q(files.back()) + " " + extra);
      EXPECT_TRUE(r.code == 0 || r.code == 3) << r.err;
    }
    return files;
  }

  CommandResult merge(const fs::path& out, const std::vector<fs::path>& shards) const {
    std::string args = "merge --json --db " + q(out);
    for (const fs::path& s : shards) {
      args += ' ';  // not `" " + q(s)`: GCC 12 reports a false -Wrestrict on that
      args += q(s);
    }
    return run(args);
  }
};

// Rows as text, reals to 12 digits (a view's averages may sum in another order).
std::string dump(mocapkf::db::Connection& c, const std::string& sql) {
  mocapkf::db::Statement stmt(c, sql);
  std::string out;
  while (stmt.step()) {
    for (int i = 0; i < stmt.columns(); ++i) {
      if (stmt.is_null(i)) {
        out += "NULL";
      } else {
        const std::string text = stmt.text(i);
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end && *end == '\0' && text.find('.') != std::string::npos) {
          char buffer[64];
          std::snprintf(buffer, sizeof buffer, "%.12g", value);
          out += buffer;
        } else {
          out += text;
        }
      }
      out += '|';
    }
    out += '\n';
  }
  return out;
}

// Every column of `table` but ids, run ids and timestamps.
std::string content_columns(mocapkf::db::Connection& c, const std::string& table, const std::string& alias) {
  mocapkf::db::Statement stmt(c, "SELECT name FROM pragma_table_info('" + table + "') ORDER BY cid");
  std::string out;
  while (stmt.step()) {
    const std::string name = stmt.text(0);
    if (name == "id" || name == "run_id" || name == "clip_id" || name == "indexed_at" || name == "at") continue;
    out += (out.empty() ? "" : ", ") + alias + "." + name;
  }
  return out;
}

// What the equality is about: clips, key frames, metrics, failures, descriptions, motion types,
// the views and the full-text index.
std::string content_of(const fs::path& db) {
  mocapkf::db::Connection c(db, mocapkf::db::Connection::Mode::ReadOnly);
  std::string out;
  out += "clips\n" + dump(c, "SELECT " + content_columns(c, "clips", "c") + " FROM clips c ORDER BY c.path");
  out += "keyframes\n" + dump(c, "SELECT c.path, " + content_columns(c, "keyframes", "k") +
                                     " FROM keyframes k JOIN clips c ON c.id = k.clip_id ORDER BY c.path, k.method");
  out += "failures\n" + dump(c, "SELECT " + content_columns(c, "failures", "f") + " FROM failures f ORDER BY f.path");
  out += "type_summary\n" + dump(c, "SELECT * FROM type_summary ORDER BY motion_type, method");
  out += "method_summary\n" + dump(c, "SELECT * FROM method_summary ORDER BY method");
  out += "fts\n" + dump(c,
                        "SELECT c.path FROM clips_fts JOIN clips c ON c.id = clips_fts.rowid "
                        "WHERE clips_fts MATCH 'walk OR jump OR run OR unknown' ORDER BY c.path");
  return out;
}

// Every connection this process opens on a file named "capped-<pages>.sqlite" may not grow past
// <pages> pages (PRAGMA max_page_count): the file meets a full disk there, and SQLite answers
// SQLITE_FULL as for a real one. sqlite3_auto_extension passes no context, hence the limit in the name.
int cap_capped_files(sqlite3* db, char**, const sqlite3_api_routines*) {
  const char* file = sqlite3_db_filename(db, "main");
  int pages = 0;
  if (file != nullptr && std::sscanf(fs::path(file).filename().c_str(), "capped-%d.sqlite", &pages) == 1)
    sqlite3_exec(db, ("PRAGMA max_page_count = " + std::to_string(pages)).c_str(), nullptr, nullptr, nullptr);
  return SQLITE_OK;
}
// sqlite3_auto_extension's own type for an entry point (void (*)(void) matches any function).
auto capped_files_entry() { return reinterpret_cast<void (*)()>(&cap_capped_files); }

std::int64_t rows(const fs::path& db, const std::string& table) {
  mocapkf::db::Connection c(db, mocapkf::db::Connection::Mode::ReadOnly);
  mocapkf::db::Statement stmt(c, "SELECT count(*) FROM \"" + table + "\"");
  return stmt.step() ? stmt.int64(0) : -1;
}

void expect_equal_to_one_machine(const MergeTest& t, const CommandResult& merged, const fs::path& one,
                                 const fs::path& out) {
  ASSERT_EQ(merged.code, 0) << merged.err;
  const std::string expected = content_of(one);
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(content_of(out), expected);
  (void)t;
}

class MergeEquality : public MergeTest {
 protected:
  void check_library(const fs::path& lib) {
    const fs::path one = dir_ / "one.sqlite";
    const CommandResult r = run("index " + q(lib) + " --db " + q(one));
    ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err;
    for (const std::uint32_t n : {1u, 3u, 7u}) {
      SCOPED_TRACE("N = " + std::to_string(n));
      const std::vector<fs::path> shards = index_shards(lib, n, "n" + std::to_string(n));
      const fs::path out = dir_ / ("merged-" + std::to_string(n) + ".sqlite");
      std::vector<fs::path> reversed(shards.rbegin(), shards.rend());  // any order
      expect_equal_to_one_machine(*this, merge(out, reversed), one, out);
      // Every table of the schema arrives: each merged table holds the sum of its shards' rows.
      mocapkf::db::Connection c(out, mocapkf::db::Connection::Mode::ReadOnly);
      const std::vector<std::string> tables = mocapkf::db::merged_tables(c);
      for (const std::string t : {"runs", "clips", "keyframes", "failures", "shard_runs"})
        EXPECT_NE(std::find(tables.begin(), tables.end(), t), tables.end()) << t;
      for (const std::string& table : tables) {
        std::int64_t sum = 0;
        for (const fs::path& s : shards) sum += rows(s, table);
        EXPECT_EQ(rows(out, table), sum) << table;
      }
      EXPECT_EQ(rows(out, "merged_shards"), n);
    }
  }
};

TEST_F(MergeEquality, RealClipsMergeToTheOneMachineIndex) { check_library(kData); }

TEST_F(MergeEquality, SyntheticLibraryMergesToTheOneMachineIndex) {
  const fs::path lib = dir_ / "synth";
  const CommandResult r = run("synth --data " + q(MOCAPKF_TEST_DATA) + " --out " + q(lib) +
                              " --clips 30 --frames-total 15000 --asfamc 0.3 --skeletons mixed --seed 3");
  ASSERT_EQ(r.code, 0) << r.err;
  check_library(lib);
}

TEST_F(MergeTest, KeepsProvenanceAndServesQueryShowExportBrowse) {
  const fs::path one = dir_ / "one.sqlite";
  run("index " + q(kData) + " --db " + q(one));
  const std::vector<fs::path> shards = index_shards(kData, 3, "s");
  const fs::path out = dir_ / "merged.sqlite";
  ASSERT_EQ(merge(out, shards).code, 0);
  {
    // Every run and every failure says which shard and which host it came from.
    mocapkf::db::Connection c(out, mocapkf::db::Connection::Mode::ReadOnly);
    EXPECT_EQ(
        dump(c, "SELECT count(*) FROM failures f LEFT JOIN shard_runs s ON s.run_id = f.run_id WHERE s.host IS NULL"),
        "0|\n");
    EXPECT_EQ(dump(c, "SELECT group_concat(DISTINCT shard_index) FROM (SELECT shard_index FROM shard_runs ORDER BY 1)"),
              "0,1,2|\n");
    EXPECT_EQ(dump(c, "SELECT count(*) FROM runs r JOIN shard_runs s ON s.run_id = r.id AND s.complete = 1"), "3|\n");
    // A row's shard is its id >> 40.
    EXPECT_EQ(dump(c,
                   "SELECT count(*) FROM clips c JOIN shard_runs s ON s.run_id = c.run_id "
                   "WHERE (c.id >> 40) != s.shard_index"),
              "0|\n");
  }
  for (const std::string args :
       {"query --json", "query --summary --json", "query --failures --json", "query --search walk --json",
        "show cmu_mb/01_01.bvh --json", "show cmu_asfamc/09_06-run.amc --json"}) {
    const CommandResult a = run(args + " --db " + q(one));
    const CommandResult b = run(args + " --db " + q(out));
    EXPECT_EQ(a.code, b.code) << args;
    // Ids and timestamps are the only things allowed to differ.
    auto strip = [](json j) {
      std::function<void(json&)> walk = [&](json& v) {
        if (v.is_object()) {
          for (const char* k : {"id", "clip_id", "run_id", "indexed_at", "at"}) v.erase(k);
          for (auto& [k, x] : v.items()) walk(x);
        } else if (v.is_array()) {
          for (auto& x : v) walk(x);
        }
      };
      walk(j);
      return j;
    };
    EXPECT_EQ(strip(json::parse(a.out)), strip(json::parse(b.out))) << args;
  }
  // The blend-in count travels with its clip: DAZ 09_06's T-pose and 4-frame blend.
  const json daz = json::parse(run("show cmu_daz/09_06.bvh --json --db " + q(out)).out);
  EXPECT_EQ(daz["first_frame"], 5);
  EXPECT_EQ(daz["blend_frames"], 4);
  const CommandResult e1 = run("export cmu_mb/01_01.bvh --db " + q(one) + " --keyframes " + q(dir_ / "a.bvh"));
  const CommandResult e2 = run("export cmu_mb/01_01.bvh --db " + q(out) + " --keyframes " + q(dir_ / "b.bvh"));
  ASSERT_EQ(e1.code, 0) << e1.err;
  ASSERT_EQ(e2.code, 0) << e2.err;
  EXPECT_EQ(mocapkf::testing::read_file(dir_ / "a.bvh"), mocapkf::testing::read_file(dir_ / "b.bvh"));
  EXPECT_GT(mocapkf::testing::read_file(dir_ / "a.bvh").size(), 1000u);

  // browse: the same site, file for file. The library page and its data differ only in the
  // index's name; key-pose thumbnails not at all (clip pages also show run ids and times).
  auto site_of = [&](const fs::path& db, const fs::path& site) {
    const CommandResult b = run("browse --db " + q(db) + " --out " + q(site));
    EXPECT_EQ(b.code, 0) << b.err;
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(site))
      if (e.is_regular_file()) files[fs::relative(e.path(), site).string()] = mocapkf::testing::read_file(e.path());
    return files;
  };
  const auto site_one = site_of(one, dir_ / "site-one");
  const auto site_merged = site_of(out, dir_ / "site-merged");
  std::vector<std::string> names_one, names_merged;
  for (const auto& [name, text] : site_one) names_one.push_back(name);
  for (const auto& [name, text] : site_merged) names_merged.push_back(name);
  EXPECT_EQ(names_merged, names_one);
  auto renamed = [&](std::string text) {
    for (const std::string& from : {out.string(), out.filename().string()})
      for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
        text.replace(at, from.size(), from == out.string() ? one.string() : one.filename().string());
    return text;
  };
  int thumbs = 0;
  for (const auto& [name, text] : site_one) {
    if (!site_merged.count(name)) continue;
    if (name == "index.html" || name == "data/library.js") {
      EXPECT_EQ(renamed(site_merged.at(name)), text) << name;
    }
    if (name.rfind("thumbs/", 0) == 0) {
      ++thumbs;
      EXPECT_EQ(site_merged.at(name), text) << name;
    }
  }
  EXPECT_GT(thumbs, 5);
}

TEST_F(MergeTest, ReMergeCopiesOnlyTheShardThatRanAgain) {
  const fs::path lib = dir_ / "lib";
  ASSERT_EQ(
      run("synth --data " + q(MOCAPKF_TEST_DATA) + " --out " + q(lib) + " --clips 24 --frames-total 8000 --seed 5")
          .code,
      0);
  const std::vector<fs::path> shards = index_shards(lib, 3, "s");
  const fs::path out = dir_ / "merged.sqlite";
  ASSERT_EQ(merge(out, shards).code, 0);
  auto ids_of_shard = [&](int i) {
    mocapkf::db::Connection c(out, mocapkf::db::Connection::Mode::ReadOnly);
    return dump(c, "SELECT id, path, indexed_at FROM clips WHERE (id >> 40) = " + std::to_string(i) + " ORDER BY id");
  };
  const std::string shard0 = ids_of_shard(0);
  const std::string shard2 = ids_of_shard(2);
  EXPECT_FALSE(shard0.empty());

  // A clip of shard 1 changes (same size, new mtime: the partition stays as it is); only shard 1
  // re-runs, and only shard 1 is copied again.
  std::string victim;
  {
    mocapkf::db::Connection c(shards[1], mocapkf::db::Connection::Mode::ReadOnly);
    mocapkf::db::Statement stmt(c, "SELECT path FROM clips ORDER BY path LIMIT 1");
    ASSERT_TRUE(stmt.step());
    victim = stmt.text(0);
  }
  fs::last_write_time(lib / victim, fs::last_write_time(lib / victim) + std::chrono::seconds(5));
  const CommandResult rerun = run("index " + q(lib) + " --shard 1/3 --prune --json --db " + q(shards[1]));
  ASSERT_TRUE(rerun.code == 0 || rerun.code == 3) << rerun.err;
  EXPECT_EQ(json::parse(rerun.out)["indexed"], 1);
  const CommandResult again = merge(out, shards);
  ASSERT_EQ(again.code, 0) << again.err;
  const json report = json::parse(again.out);
  EXPECT_EQ(report["copied"], 1);
  EXPECT_EQ(report["per_shard"][1]["copied"], true);
  EXPECT_EQ(report["per_shard"][0]["copied"], false);
  EXPECT_EQ(ids_of_shard(0), shard0);  // untouched, same ids, same timestamps
  EXPECT_EQ(ids_of_shard(2), shard2);
  EXPECT_NE(ids_of_shard(1), "");
  // The merged row of the changed clip is the re-run's.
  mocapkf::db::Connection c(out, mocapkf::db::Connection::Mode::ReadOnly);
  mocapkf::db::Connection s1(shards[1], mocapkf::db::Connection::Mode::ReadOnly);
  const std::string sql = "SELECT mtime_ns, indexed_at FROM clips WHERE path = '" + victim + "'";
  EXPECT_EQ(dump(c, sql), dump(s1, sql));
  EXPECT_EQ(dump(c, "SELECT count(*) FROM clips"),
            std::to_string(rows(shards[0], "clips") + rows(shards[1], "clips") + rows(shards[2], "clips")) + "|\n");
}

// Adding or removing files moves the cuts of the partition: some files change shard. Re-running
// every shard (incremental: cheap) drops the rows that moved out — without --prune too — and
// indexes those that moved in; the merge then equals a one-machine index again.
TEST_F(MergeTest, ALibraryChangeIsMergedAfterEveryShardReRan) {
  const fs::path lib = dir_ / "lib";
  ASSERT_EQ(
      run("synth --data " + q(MOCAPKF_TEST_DATA) + " --out " + q(lib) + " --clips 40 --frames-total 12000 --seed 9")
          .code,
      0);
  std::vector<fs::path> shards = index_shards(lib, 4, "s");
  const fs::path out = dir_ / "merged.sqlite";
  ASSERT_EQ(merge(out, shards).code, 0);
  const fs::path one = dir_ / "one.sqlite";
  auto expect_equal_after_rerun = [&](const std::string& extra) {
    int moved = 0;
    for (std::uint32_t i = 0; i < 4; ++i) {
      const CommandResult r = run("index " + q(lib) + " --shard " + std::to_string(i) + "/4 --json --stats " + extra +
                                  " --db " + q(shards[i]));
      ASSERT_EQ(r.code, 0) << r.err;
      moved += json::parse(r.out)["moved_to_other_shards"].get<int>();
    }
    EXPECT_GT(moved, 0) << extra;
    const CommandResult again = merge(out, shards);
    ASSERT_EQ(again.code, 0) << again.err;
    fs::remove(one);
    run("index " + q(lib) + " --db " + q(one));
    EXPECT_EQ(content_of(out), content_of(one)) << extra;
  };
  // Five large clips more.
  ASSERT_EQ(run("synth --data " + q(MOCAPKF_TEST_DATA) + " --out " + q(dir_ / "extra") +
                " --clips 5 --frames-total 6000 --seed 11")
                .code,
            0);
  fs::copy(dir_ / "extra", lib / "extra", fs::copy_options::recursive);
  expect_equal_after_rerun("");
  // The largest clip gone.
  std::string victim;
  {
    mocapkf::db::Connection c(out, mocapkf::db::Connection::Mode::ReadOnly);
    mocapkf::db::Statement stmt(c, "SELECT path FROM clips ORDER BY size DESC LIMIT 1");
    ASSERT_TRUE(stmt.step());
    victim = stmt.text(0);
  }
  fs::remove(lib / victim);
  expect_equal_after_rerun("--prune");
}

TEST_F(MergeTest, BadShardSetsAreClearErrorsAndLeaveTheMergedIndexAsItWas) {
  const std::vector<fs::path> shards = index_shards(kData / "cmu_mb", 3, "s");
  const std::vector<fs::path> other_n = index_shards(kData / "cmu_mb", 2, "n2");
  const std::vector<fs::path> other_params = index_shards(kData / "cmu_mb", 3, "p", "--tau 0.7");
  const fs::path fresh = dir_ / "fresh.sqlite";
  const fs::path out = dir_ / "merged.sqlite";
  ASSERT_EQ(merge(out, shards).code, 0);
  const std::string before = content_of(out);

  auto expect_error = [&](const std::vector<fs::path>& set, const std::string& words) {
    for (const fs::path& target : {out, fresh}) {
      const CommandResult r = merge(target, set);
      EXPECT_EQ(r.code, 4) << words;
      EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(fresh)) << words;
    EXPECT_EQ(content_of(out), before) << words;
  };
  expect_error({shards[0], shards[2]}, "1 of 3 shards missing: 1");
  expect_error({shards[0], shards[1], shards[2], shards[1]}, "shard 1/3 given twice");
  expect_error({shards[0], shards[1], other_n[1]}, "is a shard of 2, but");
  expect_error({shards[0], shards[1], other_params[2]}, "other analysis parameters");

  const fs::path corrupt = dir_ / "corrupt.sqlite";
  fs::copy_file(shards[2], corrupt);
  {
    std::fstream f(corrupt, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(0);
    f << "this is no longer an SQLite header";
  }
  expect_error({shards[0], shards[1], corrupt}, "is corrupt or not a mocapkf index");

  // A shard whose last run was killed is incomplete.
  const fs::path killed = dir_ / "killed.sqlite";
  fs::copy_file(shards[2], killed);
  {
    mocapkf::db::Connection c(killed, mocapkf::db::Connection::Mode::ReadWriteCreate);
    c.exec("UPDATE shard_runs SET complete = 0");
  }
  expect_error({shards[0], shards[1], killed}, "did not complete (killed or interrupted)");

  // A one-machine index is not a merge target, and not a shard.
  const fs::path plain = dir_ / "plain.sqlite";
  run("index " + q(kData / "cmu_mb") + " --db " + q(plain));
  const CommandResult into_plain = merge(plain, shards);
  EXPECT_EQ(into_plain.code, 4);
  EXPECT_NE(into_plain.err.find("not made by 'mocapkf merge'"), std::string::npos);
  expect_error({shards[0], shards[1], plain}, "not a shard index");
}

// A full disk while the rows are copied: SQLite rolls back the merge's whole transaction by
// itself (SQLITE_FULL on an INSERT without a statement journal), and the error reported is the
// disk's, not "cannot rollback - no transaction is active" from a second ROLLBACK; the new file is
// removed. With room, the same shards merge.
TEST_F(MergeTest, AFullDiskReportsTheDiskErrorNotARollbackError) {
  const std::vector<fs::path> shards = index_shards(kData / "cmu_mb", 2, "s");
  const fs::path empty = dir_ / "empty.sqlite";
  { mocapkf::db::IndexWriter w(empty); }
  auto pages_of = [](const fs::path& db) {
    mocapkf::db::Connection c(db, mocapkf::db::Connection::Mode::ReadOnly);
    mocapkf::db::Statement stmt(c, "PRAGMA page_count");
    return stmt.step() ? stmt.int64(0) : -1;
  };
  const std::int64_t schema_pages = pages_of(empty);  // room for the schema and one page more
  std::string capped = "capped-";
  capped += std::to_string(schema_pages + 1);
  capped += ".sqlite";
  const fs::path out = dir_ / capped;
  ASSERT_EQ(sqlite3_auto_extension(capped_files_entry()), SQLITE_OK);
  std::string error = "(no error)";
  try {
    mocapkf::db::merge_shards(out, shards);
  } catch (const std::exception& e) {
    error = e.what();
  }
  sqlite3_cancel_auto_extension(capped_files_entry());
  EXPECT_NE(error.find("database or disk is full"), std::string::npos) << error;
  EXPECT_NE(error.find(": copying "), std::string::npos) << error;  // while the rows were copied
  EXPECT_EQ(error.find("rollback"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(out));
  const fs::path roomy = dir_ / "roomy.sqlite";
  const mocapkf::db::MergeReport report = mocapkf::db::merge_shards(roomy, shards);
  EXPECT_EQ(report.clips, rows(shards[0], "clips") + rows(shards[1], "clips"));
  EXPECT_GT(pages_of(roomy), schema_pages + 1);
}

TEST_F(MergeTest, IndexShardRejectsBadSpecsAndForeignFilesWritingNothing) {
  const fs::path db = dir_ / "s.sqlite";
  for (const std::string spec : {"3/3", "0/0", "1/65537", "x/2", "slurm/4"}) {
    const CommandResult r = run("index " + q(kData / "cmu_mb") + " --shard " + spec + " --db " + q(db));
    EXPECT_EQ(r.code, 2) << spec << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(db)) << spec;
  }
  EXPECT_EQ(run("index " + q(kData / "cmu_mb") + " --shard 0/2").code, 2);  // no --db

  ASSERT_EQ(run("index " + q(kData / "cmu_mb") + " --shard 0/2 --db " + q(db)).code, 0);
  const std::string bytes = mocapkf::testing::read_file(db);
  const auto unchanged = [&] { return mocapkf::testing::read_file(db) == bytes; };  // not EXPECT_EQ: binary
  for (const std::string& args : {std::string("--shard 1/2"), std::string("--shard 0/3"),
                                  std::string("--shard 0/2 --tau 0.7"), std::string("")}) {
    const CommandResult r = run("index " + q(kData / "cmu_mb") + " " + args + " --db " + q(db));
    EXPECT_EQ(r.code, 4) << args;
    EXPECT_NE(r.err.find("shard 0/2"), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(unchanged()) << args;
  }
  // A re-run of the same shard is incremental.
  const CommandResult again = run("index " + q(kData / "cmu_mb") + " --shard 0/2 --json --db " + q(db));
  ASSERT_EQ(again.code, 0) << again.err;
  const json j = json::parse(again.out);
  EXPECT_EQ(j["indexed"], 0);
  EXPECT_EQ(j["skipped"], j["seen"]);
}

}  // namespace
