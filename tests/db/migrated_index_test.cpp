// An index written before schema 6 (clip_assets as base64 and JSON text), as a user upgrading
// would have it: `query` and `browse` read it as it is, the next `index` run migrates it in place,
// and every table and every file of the site stays what an index made by this build gives.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/assets.hpp"
#include "db/queries.hpp"
#include "db/schema.hpp"
#include "db/sqlite.hpp"
#include "support/cli.hpp"
#include "support/schema5_text.hpp"
#include "support/test_support.hpp"

namespace mocapkf {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_cli;
using testing::TempDir;

// Rewrites `file`'s clip_assets the way schema 5 stored them (its table, its text encodings)
// and marks the file schema 5: what an index from the build before the packing looks like.
void downgrade_to_schema_5(const fs::path& file) {
  const std::map<std::int64_t, analysis::ClipAssets> assets = db::IndexReader(file).all_assets();
  ASSERT_FALSE(assets.empty());
  db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
  c.exec(
      "DROP TABLE clip_assets;"
      "CREATE TABLE clip_assets (clip_id INTEGER PRIMARY KEY REFERENCES clips(id) ON DELETE CASCADE,"
      " parents TEXT NOT NULL, pose_frames TEXT NOT NULL, poses TEXT NOT NULL, curve_frames TEXT NOT NULL,"
      " curve TEXT NOT NULL, candidates TEXT NOT NULL);");
  db::Statement insert(c, "INSERT INTO clip_assets VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (const auto& [id, a] : assets) {
    insert.reset();
    insert.bind(1, id)
        .bind(2, testing::schema5_list(a.parents))
        .bind(3, testing::schema5_list(a.pose_frames))
        .bind(4, analysis::encode_int16(a.poses))
        .bind(5, testing::schema5_list(a.curve_frames))
        .bind(6, testing::schema5_curve(a.curve))
        .bind(7, testing::schema5_list(a.candidates));
    insert.run();
  }
  c.exec("PRAGMA user_version = 5");
}

std::int64_t scalar(const fs::path& file, const std::string& sql) {
  db::Connection c(file, db::Connection::Mode::ReadOnly);
  db::Statement s(c, sql);
  return s.step() ? s.int64(0) : -1;
}

// Every file of a site by its path inside it, but the state file (it records when it was written).
std::map<std::string, std::string> site_files(const fs::path& site) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(site))
    if (entry.is_regular_file() && entry.path().filename() != "site-state.json")
      files[fs::relative(entry.path(), site).string()] = read_file(entry.path());
  return files;
}

// The files of `site` that are missing, extra or different against `expected`, by name (the
// pages are too long to print whole).
std::vector<std::string> differing_files(const std::map<std::string, std::string>& site,
                                         const std::map<std::string, std::string>& expected) {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : expected)
    if (auto it = site.find(name); it == site.end() || it->second != bytes) names.push_back(name);
  for (const auto& [name, bytes] : site)
    if (!expected.contains(name)) names.push_back(name);
  return names;
}

TEST(MigratedIndex, ReadsAsItIsThenMigratesOnTheNextIndexRunWithTheSameTablesAndSite) {
  TempDir dir("migrated_index_test");
  const fs::path lib = dir / "lib";
  fs::create_directories(lib);
  for (const char* sub : {"cmu_mb", "cmu_asfamc"})
    fs::copy(fs::path(MOCAPKF_TEST_DATA) / sub, lib / sub, fs::copy_options::recursive);
  fs::remove(lib / "cmu_mb" / "rest_tpose.bvh");  // one frame: a failure, not a clip with assets
  const fs::path db = dir / "index.sqlite";
  ASSERT_EQ(run_cli({"index", lib.string(), "--db", db.string(), "--threads", "2"}).exit_code, 0);
  const auto browse = [&](const char* name) {
    const fs::path out = dir / name;
    const auto r = run_cli({"browse", "--db", db.string(), "--out", out.string(), "--threads", "2"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return site_files(out);
  };
  const auto tables = [&] {
    return run_cli({"query", "--db", db.string(), "--json"}).out +
           run_cli({"query", "--db", db.string(), "--summary"}).out;
  };
  const auto new_site = browse("site-new");
  const std::string new_tables = tables();
  ASSERT_GT(new_site.size(), 5u);
  ASSERT_NE(new_tables.find("budget"), std::string::npos);

  downgrade_to_schema_5(db);
  ASSERT_EQ(scalar(db, "PRAGMA user_version"), 5);
  ASSERT_EQ(scalar(db, "SELECT COUNT(*) FROM clip_assets WHERE typeof(poses) = 'text' AND typeof(curve) = 'text'"),
            scalar(db, "SELECT COUNT(*) FROM clips"));
  // Readers take the old encoding as it is: the same tables, the same site, the file untouched.
  EXPECT_EQ(tables(), new_tables);
  EXPECT_EQ(differing_files(browse("site-old"), new_site), std::vector<std::string>{});
  EXPECT_EQ(scalar(db, "PRAGMA user_version"), 5);

  // The next index run (nothing changed) migrates in place and analyses nothing again.
  const auto rerun = run_cli({"index", lib.string(), "--db", db.string(), "--threads", "2", "--json"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_NE(rerun.out.find("\"indexed\":0,"), std::string::npos) << rerun.out;
  EXPECT_EQ(scalar(db, "PRAGMA user_version"), db::latest_schema_version());
  EXPECT_EQ(scalar(db, "SELECT COUNT(*) FROM clip_assets WHERE typeof(poses) = 'blob' AND typeof(curve) = 'blob'"),
            scalar(db, "SELECT COUNT(*) FROM clips"));
  EXPECT_EQ(tables(), new_tables);
  EXPECT_EQ(differing_files(browse("site-migrated"), new_site), std::vector<std::string>{});
}

}  // namespace
}  // namespace mocapkf
