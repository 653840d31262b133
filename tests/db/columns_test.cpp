// db/columns.hpp against the schema the migrations build: each list is its table's columns in
// PRAGMA table_info order, every table of the index has a list, and the statements built from
// the lists are the ones the writer and reader run.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "db/columns.hpp"
#include "db/merge.hpp"
#include "db/schema.hpp"
#include "db/sqlite.hpp"
#include "support/test_support.hpp"

namespace db = mocapkf::db;
using mocapkf::testing::TempDir;

namespace {

std::vector<std::string> table_info(db::Connection& c, const std::string& table) {
  db::Statement s(c, "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
  s.bind(1, table);
  std::vector<std::string> names;
  while (s.step()) names.push_back(s.text(0));
  return names;
}

template <std::size_t N>
std::vector<std::string> listed(const db::Columns<N>& columns, std::vector<std::string> before = {}) {
  for (const std::string_view name : columns.names) before.emplace_back(name);
  return before;
}

class Columns : public ::testing::Test {
 protected:
  void SetUp() override { db::migrate(connection); }
  TempDir dir{"columns_test"};
  db::Connection connection{dir / "index.sqlite", db::Connection::Mode::ReadWriteCreate};
};

}  // namespace

TEST_F(Columns, EachListIsItsTableInSchemaOrder) {
  EXPECT_EQ(listed(db::kRuns), table_info(connection, "runs"));
  EXPECT_EQ(listed(db::kClips), table_info(connection, "clips"));
  EXPECT_EQ(listed(db::kKeyframes), table_info(connection, "keyframes"));
  EXPECT_EQ(listed(db::kFailures), table_info(connection, "failures"));
  EXPECT_EQ(listed(db::kClipAssets), table_info(connection, "clip_assets"));
  EXPECT_EQ(listed(db::kShard), table_info(connection, "shard"));
  EXPECT_EQ(listed(db::kShardRuns), table_info(connection, "shard_runs"));
  EXPECT_EQ(listed(db::kMergedShards), table_info(connection, "merged_shards"));
  EXPECT_EQ(listed(db::kSummaryAggregates, {"motion_type", "method"}), table_info(connection, "type_summary"));
  EXPECT_EQ(listed(db::kSummaryAggregates, {"method"}), table_info(connection, "method_summary"));
}

TEST_F(Columns, EveryTableOfTheIndexHasAList) {
  // The tables a merge copies are every table of the index but the FTS index and a shard's and a
  // merged index's own bookkeeping (db/merge.hpp).
  const std::vector<std::string> tables = db::merged_tables(connection);
  std::set<std::string> with_list{std::string(db::kRuns.table),       std::string(db::kClips.table),
                                  std::string(db::kKeyframes.table),  std::string(db::kFailures.table),
                                  std::string(db::kClipAssets.table), std::string(db::kShardRuns.table)};
  EXPECT_EQ(std::set<std::string>(tables.begin(), tables.end()), with_list);
  with_list.insert({std::string(db::kShard.table), std::string(db::kMergedShards.table)});
  std::set<std::string> all;  // every table but the FTS index and its shadow tables
  db::Statement s(connection,
                  "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'clips_fts%'"
                  " AND name NOT LIKE 'sqlite_%'");
  while (s.step()) all.insert(s.text(0));
  EXPECT_EQ(all, with_list);
}

TEST_F(Columns, NamesArePositionsAndParametersFollowThem) {
  static_assert(db::kClips["id"] == 0);
  static_assert(db::kClips["path"] == 1);
  static_assert(db::kClips.param("path") == 2);
  static_assert(db::kKeyframes["frames_within_1cm"] == db::kKeyframes.size() - 1);
  EXPECT_EQ(db::select_list(db::kFailures, "f"), "f.path, f.error, f.size, f.mtime_ns, f.params_key, f.run_id, f.at");
  EXPECT_EQ(db::insert_sql(db::kFailures, {{"at", "now()"}}, "INSERT OR REPLACE"),
            "INSERT OR REPLACE INTO failures (path, error, size, mtime_ns, params_key, run_id, at)"
            " VALUES (?1, ?2, ?3, ?4, ?5, ?6, now())");
  EXPECT_THROW(db::insert_sql(db::kFailures, {{"no_such", "1"}}), std::logic_error);
}

TEST_F(Columns, AnInsertLeavingTheKeyUnboundGetsANewId) {
  db::Statement insert(connection, db::insert_sql(db::kRuns, {{"started_at", "'then'"}}));
  insert.bind(db::kRuns.param("tool_version"), "t")
      .bind(db::kRuns.param("params"), "{}")
      .bind(db::kRuns.param("threads"), 2)
      .run();
  insert.bind(db::kRuns.param("tool_version"), "t")
      .bind(db::kRuns.param("params"), "{}")
      .bind(db::kRuns.param("threads"), 3)
      .run();
  db::Statement s(connection, "SELECT " + db::select_list(db::kRuns) + " FROM runs ORDER BY id");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.int64(db::kRuns["id"]), 1);
  EXPECT_EQ(s.text(db::kRuns["started_at"]), "then");
  EXPECT_TRUE(s.is_null(db::kRuns["finished_at"]));
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.int64(db::kRuns["id"]), 2);
  EXPECT_EQ(s.int64(db::kRuns["threads"]), 3);
}
