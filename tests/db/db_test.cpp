// The SQLite index: migrations, the batched writer (replace, failures, prune, fingerprints),
// crash safety, and the summary and list queries on hand-made records whose aggregates are
// worked out by hand in the comments.
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <unordered_set>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "analysis/assets.hpp"
#include "db/queries.hpp"
#include "db/schema.hpp"
#include "db/shards.hpp"
#include "db/sqlite.hpp"
#include "db/transaction.hpp"
#include "db/writer.hpp"
#include "labels/labels.hpp"
#include "support/db_fixtures.hpp"
#include "support/schema5_text.hpp"

namespace db = mocapkf::db;
namespace analysis = mocapkf::analysis;
using mocapkf::testing::ClipSpec;
using mocapkf::testing::make_failure;
using mocapkf::testing::make_record;
using mocapkf::testing::MethodSpec;
using mocapkf::testing::TempDir;

namespace {

std::int64_t scalar(const std::filesystem::path& file, const std::string& sql) {
  db::Connection c(file, db::Connection::Mode::ReadOnly);
  db::Statement s(c, sql);
  EXPECT_TRUE(s.step()) << sql;
  return s.int64(0);
}

std::string text_scalar(const std::filesystem::path& file, const std::string& sql) {
  db::Connection c(file, db::Connection::Mode::ReadOnly);
  db::Statement s(c, sql);
  EXPECT_TRUE(s.step()) << sql;
  return s.text(0);
}

ClipSpec walk_clip(const std::string& path, double amplitude_ratio = 10.0) {
  return ClipSpec{.path = path,
                  .motion_type = "walk",
                  .frames = 120,
                  .fps = 120.0,
                  .description = "walk forward",
                  .trial = "",
                  .methods = {MethodSpec{.method = "amplitude", .ratio_pct = amplitude_ratio},
                              MethodSpec{.method = "uniform", .ratio_pct = amplitude_ratio}}};
}

// "c1000.bvh" for 0 (built in steps: g++ 12 warns falsely on a chain of string operator+).
std::string numbered_clip(int i) {
  std::string name = std::to_string(1000 + i);
  name.insert(0, 1, 'c');
  name += ".bvh";
  return name;
}

// An index as the build of schema `version` wrote it: migrated that far only, holding `rows` (SQL).
void old_index(const std::filesystem::path& file, int version, const std::string& rows) {
  db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
  db::configure(c, true);
  db::migrate(c, version);
  ASSERT_EQ(db::schema_version(c), version);
  c.exec(rows);
}

// Every row of `sql`, columns joined by '|', one line each.
std::string text_rows(const std::filesystem::path& file, const std::string& sql) {
  db::Connection c(file, db::Connection::Mode::ReadOnly);
  db::Statement s(c, sql);
  std::string out;
  while (s.step()) {
    for (int i = 0; i < s.columns(); ++i) {
      if (i > 0) out += '|';  // not `"|" + text`: GCC 12 reports a false -Wrestrict on that
      out += s.text(i);
    }
    out += '\n';
  }
  return out;
}

template <typename Fn>
std::string db_error(Fn&& fn) {
  try {
    fn();
  } catch (const db::DbError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Schema, MigrationsAreIdempotent) {
  TempDir dir("db_test_migrate");
  const auto file = dir / "index.sqlite";
  { db::IndexWriter w(file); }
  EXPECT_EQ(scalar(file, "PRAGMA user_version"), db::latest_schema_version());
  // 1: the index; 2: clip_assets (browse); 3: p99, within 1 cm; 4: the blend-in count; 5: the
  // shard bookkeeping; 6: clip_assets packed
  EXPECT_EQ(db::latest_schema_version(), 6);
  const std::int64_t objects = scalar(file, "SELECT COUNT(*) FROM sqlite_master");
  EXPECT_GE(objects, 10);  // 4 tables, the FTS table and its shadows, 3 triggers, 2 views, indexes
  {
    db::IndexWriter w(file);  // second open: nothing to do
    w.begin_run({{"k", 1}}, 2);
    w.write(make_record(walk_clip("a.bvh")));
  }
  {
    db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
    db::migrate(c);  // and a third, directly
    db::migrate(c);
  }
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM sqlite_master"), objects);
  EXPECT_EQ(scalar(file, "PRAGMA user_version"), 6);
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM clips"), 1);
  EXPECT_EQ(text_scalar(file, "PRAGMA journal_mode"), "wal");
}

// An index as the schema-2 build wrote it (its keyframes columns, no p99): opening it for
// writing migrates it, its old rows read as "no value" (not 0), its clip is due for re-indexing,
// and what the writer writes next carries the new figures.
TEST(Schema, Migration3UpgradesASchema2Index) {
  TempDir dir("db_test_migrate3");
  const auto file = dir / "index.sqlite";
  old_index(file, 2,
            "INSERT INTO clips (id, path, size, mtime_ns, format, motion_type, frames, fps, height, length_unit,"
            " first_frame, analysed_frames, approximated_roles, params_key, indexed_at)"
            " VALUES (1, 'old.bvh', 10, 20, 'bvh', 'walk', 100, 100.0, 70.0, 'cm', 0, 100, '[]', 'key', 'then');"
            "INSERT INTO clip_assets VALUES (1, '[]', '[]', '', '[]', '[]', '[]');"
            "INSERT INTO keyframes (clip_id, method, params, k, ratio_pct, paper_error, paper_rmse, pos_mean, pos_max,"
            " pos_mean_pct, pos_max_pct, pos_mean_cm, pos_max_cm, frames)"
            " VALUES (1, 'amplitude', '{}', 2, 2.0, 1.0, 1.0, 0.5, 1.0, 0.7, 1.4, 0.5, 1.0, '[0,99]')");
  {
    db::IndexWriter w(file);
    EXPECT_EQ(scalar(file, "PRAGMA user_version"), db::latest_schema_version());
    const db::Fingerprints fingerprints = w.fingerprints();
    ASSERT_NE(fingerprints.find("old.bvh"), nullptr);
    EXPECT_EQ(fingerprints.find("old.bvh")->params_key, "");  // never matches: the next run re-analyses it
  }
  {
    db::IndexReader r(file);
    const auto found = r.find_clips("old.bvh");
    ASSERT_EQ(found.size(), 1u);
    const db::MethodStats& m = found[0].clip.methods.at(0);
    EXPECT_DOUBLE_EQ(m.metrics.pos_max_cm, 1.0);  // kept
    EXPECT_TRUE(std::isnan(m.metrics.pos_p99));   // no value, not 0
    EXPECT_FALSE(m.metrics.frames_within_1cm.has_value());
    const db::Summary s = r.summary();
    ASSERT_EQ(s.all_types.size(), 1u);
    EXPECT_EQ(s.all_types[0].clips, 1);
    EXPECT_FALSE(s.all_types[0].max_pos_p99_cm.has_value());
    EXPECT_FALSE(s.all_types[0].within_1cm_pct.has_value());
    EXPECT_EQ(s.all_types[0].frames_with_cm, 0);
  }
  {
    db::IndexWriter w(file);
    w.write(make_record(ClipSpec{
        .path = "old.bvh",
        .motion_type = "walk",
        .frames = 100,
        .methods = {MethodSpec{
            .method = "amplitude", .ratio_pct = 2, .pos_p99_pct = 1.0, .pos_p99_cm = 0.7, .frames_within_1cm = 90}}}));
    w.commit();
    EXPECT_NE(w.fingerprints().find("old.bvh")->params_key, "");
  }
  db::IndexReader r(file);
  const db::Summary s = r.summary();
  EXPECT_NEAR(*s.all_types.at(0).within_1cm_pct, 90.0, 1e-12);
  EXPECT_NEAR(*s.all_types.at(0).max_pos_p99_cm, 0.7, 1e-12);
}

// An index as the schema-3 build wrote it (no blend_frames): a reader refuses it with the
// upgrade message; opening it for writing migrates it in place and keeps its rows, which read
// "not known" (not 0) and are due for re-indexing; what the writer writes next has the count.
TEST(Schema, Migration4KeepsASchema3IndexsRowsAndAddsTheBlendInCount) {
  TempDir dir("db_test_migrate4");
  const auto file = dir / "index.sqlite";
  old_index(file, 3,
            "INSERT INTO clips (id, path, size, mtime_ns, format, motion_type, frames, fps, height, length_unit,"
            " first_frame, analysed_frames, approximated_roles, params_key, indexed_at)"
            " VALUES (1, 'daz.bvh', 10, 20, 'bvh', 'run', 142, 120.0, 70.0, 'in/0.45', 5, 137, '[]', 'key', 'then');"
            "INSERT INTO clip_assets VALUES (1, '[]', '[]', '', '[]', '[]', '[]');"
            "INSERT INTO keyframes (clip_id, method, params, k, ratio_pct, paper_error, paper_rmse, pos_mean, pos_max,"
            " pos_mean_pct, pos_max_pct, pos_mean_cm, pos_max_cm, frames, pos_p99, pos_p99_pct, pos_p99_cm,"
            " frames_within_1cm) VALUES (1, 'amplitude', '{}', 2, 2.0, 1.0, 1.0, 0.5, 1.0, 0.7, 1.4, 0.5, 1.0,"
            " '[0,136]', 0.9, 1.3, 0.9, 130)");
  EXPECT_NE(db_error([&] { db::IndexReader r(file); }).find("run 'mocapkf index' on it once to upgrade"),
            std::string::npos);
  {
    db::IndexWriter w(file);
    EXPECT_EQ(scalar(file, "PRAGMA user_version"), db::latest_schema_version());
    EXPECT_EQ(w.fingerprints().find("daz.bvh")->params_key, "");  // never matches: the next run re-analyses it
  }
  {
    db::IndexReader r(file);
    const auto found = r.find_clips("daz.bvh");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].clip.first_frame, 5);  // kept
    EXPECT_EQ(found[0].analysed_frames, 137);
    EXPECT_FALSE(found[0].clip.blend_frames.has_value());
    ASSERT_EQ(found[0].clip.methods.size(), 1u);
    EXPECT_EQ(found[0].clip.methods[0].metrics.frames_within_1cm, 130);
  }
  {
    db::IndexWriter w(file);
    analysis::ClipRecord record = make_record(ClipSpec{.path = "daz.bvh",
                                                       .motion_type = "run",
                                                       .frames = 137,
                                                       .methods = {MethodSpec{.method = "amplitude", .ratio_pct = 2}}});
    record.analysis->first_frame = 5;
    record.analysis->blend_frames = 4;
    w.write(record);
    w.commit();
    EXPECT_NE(w.fingerprints().find("daz.bvh")->params_key, "");
  }
  db::IndexReader r(file);
  const auto found = r.find_clips("daz.bvh");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].clip.blend_frames, 4);
  EXPECT_EQ(r.list_clips({}).at(0).blend_frames, 4);
}

// A shard file as the schema-4 build wrote it: its bookkeeping tables made outside the
// migrations (the SQL below is that build's db/shards.cpp). A reader opens it as it is (migration
// 5 adds nothing a reader reads); opening it for writing migrates it to 5 with its rows kept and
// its tables as a fresh index has them, and it is still the same shard.
TEST(Schema, Migration5AdoptsTheShardTablesOfASchema4Shard) {
  TempDir dir("db_test_migrate5");
  const auto file = dir / "shard-1.sqlite";
  old_index(file, 4,
            "INSERT INTO runs (id, started_at, tool_version, params, threads) VALUES (1, 'then', '0.1.0', '{}', 2);"
            "INSERT INTO clips (id, path, size, mtime_ns, format, motion_type, frames, fps, height, length_unit,"
            " first_frame, analysed_frames, approximated_roles, params_key, indexed_at, run_id, blend_frames)"
            " VALUES (1, 'a.bvh', 10, 20, 'bvh', 'walk', 100, 100.0, 70.0, 'cm', 0, 100, '[]', 'key', 'then', 1, 0);"
            "CREATE TABLE IF NOT EXISTS shard (\n  id           INTEGER PRIMARY KEY CHECK (id = 1),\n"
            "  shard_index  INTEGER NOT NULL,\n  shard_count  INTEGER NOT NULL,\n  params_key   TEXT NOT NULL,\n"
            "  tool_version TEXT NOT NULL\n);"
            "CREATE TABLE IF NOT EXISTS shard_runs (\n  run_id      INTEGER PRIMARY KEY REFERENCES runs(id),\n"
            "  shard_index INTEGER NOT NULL,\n  shard_count INTEGER NOT NULL,\n  host        TEXT NOT NULL,\n"
            "  complete    INTEGER NOT NULL DEFAULT 0\n);"
            "INSERT INTO shard VALUES (1, 1, 3, 'key', '0.1.0');"
            "INSERT INTO shard_runs VALUES (1, 1, 3, 'node7', 1);");
  {
    db::IndexReader r(file);  // no upgrade needed to read it
    EXPECT_EQ(r.find_clips("a.bvh").size(), 1u);
  }
  EXPECT_EQ(scalar(file, "PRAGMA user_version"), 4);
  { db::IndexWriter w(file); }
  EXPECT_EQ(scalar(file, "PRAGMA user_version"), 6);
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM shard_runs WHERE host = 'node7' AND complete = 1"), 1);
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM merged_shards"), 0);
  const db::IndexFileState state = db::inspect_index_file(file);
  ASSERT_TRUE(state.shard.has_value());
  EXPECT_EQ(state.shard->index, 1u);
  EXPECT_EQ(state.shard->count, 3u);
  EXPECT_FALSE(state.merged);
  // The same tables, column for column, as an index that was made at schema 5.
  const auto fresh = dir / "fresh.sqlite";
  { db::IndexWriter w(fresh); }
  const std::string tables =
      "SELECT m.name, p.cid, p.name, p.type, p.\"notnull\", coalesce(p.dflt_value, ''), p.pk FROM sqlite_master m,"
      " pragma_table_info(m.name) p WHERE m.name IN ('shard', 'shard_runs', 'merged_shards') ORDER BY 1, 2";
  EXPECT_EQ(text_rows(file, tables), text_rows(fresh, tables));
  EXPECT_EQ(
      text_rows(fresh, "SELECT COUNT(*) FROM sqlite_master WHERE name IN ('shard', 'shard_runs', 'merged_shards')"),
      "3\n");
  // A plain index of schema 4 gains the tables empty, and is neither a shard nor merged.
  const auto plain = dir / "plain.sqlite";
  old_index(plain, 4, "");
  { db::IndexWriter w(plain); }
  const db::IndexFileState plain_state = db::inspect_index_file(plain);
  EXPECT_FALSE(plain_state.shard.has_value());
  EXPECT_FALSE(plain_state.merged);
}

// A shard task killed right after its run began (scancel, a node lost) must stay re-runnable as
// the same shard. Its run row alone would make the file look like a one-machine index, which a
// shard run refuses (exit 4); so the shard row goes in first (cmd_index's WriterStore).
TEST(Shards, AShardKilledRightAfterItsRunBeganIsReRunAsTheSameShard) {
  TempDir dir("db_test_shard_kill");
  const db::ShardInfo info{2, 4, "key", "0.1.0"};
  const auto file = dir / "shard-2-of-4.sqlite";
  {
    db::IndexWriter w(file);
    db::record_shard(file, info);
    w.begin_run({{"k", 1}}, 2);  // killed here, before begin_shard_run
  }
  const db::IndexFileState state = db::inspect_index_file(file);
  EXPECT_TRUE(state.has_rows);
  ASSERT_TRUE(state.shard.has_value());
  EXPECT_EQ(state.shard->index, 2u);
  EXPECT_EQ(state.shard->count, 4u);
  EXPECT_EQ(db::index_target_problem(file, state, info), std::nullopt);
  // The re-run records its own run as the shard's.
  {
    db::IndexWriter w(file);
    db::record_shard(file, info);
    const db::RunId run = w.begin_run({{"k", 1}}, 2);
    db::begin_shard_run(file, info, run, "node7");
    db::complete_shard_run(file, run);
  }
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM shard_runs WHERE shard_index = 2 AND complete = 1"), 1);
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM runs"), 2);

  // The order matters: the run row without the shard row is what a one-machine index holds.
  const auto other = dir / "run-first.sqlite";
  {
    db::IndexWriter w(other);
    w.begin_run({{"k", 1}}, 2);
  }
  const auto problem = db::index_target_problem(other, db::inspect_index_file(other), info);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("made without --shard"), std::string::npos) << *problem;
}

// An index as the schema-5 build wrote it: clip_assets as base64 and JSON text. Readers read it
// as it is; opening it for writing rewrites every row packed (BLOBs), and every asset decodes as
// before: the poses and frame lists exactly, the curve within its quantisation step.
TEST(Schema, Migration6PacksTheAssetsOfASchema5IndexInPlace) {
  TempDir dir("db_test_migrate6");
  const auto file = dir / "index.sqlite";
  analysis::ClipAssets a;
  a.parents = {-1, 0, 1, 0, 3};
  a.pose_frames = {0, 7, 19, 40, 41, 300};
  for (std::size_t p = 0; p < a.pose_frames.size(); ++p)
    for (std::size_t v = 0; v < 3 * a.parents.size(); ++v)
      a.poses.push_back(static_cast<std::int16_t>(
          p + 1 == a.pose_frames.size() ? (v % 2 ? 32767 : -32768) : static_cast<int>(37 * p + 11 * v) % 900 - 450));
  for (int f = 0; f <= 300; f += 20) a.curve_frames.push_back(f);
  for (std::size_t i = 0; i < a.curve_frames.size(); ++i) a.curve.push_back(0.25f * static_cast<float>(i % 5) - 0.3f);
  a.candidates = {20, 140, 280};
  const auto json = [](const auto& values) { return mocapkf::testing::schema5_list(values); };
  const std::string curve = mocapkf::testing::schema5_curve(a.curve);
  old_index(file, 5,
            "INSERT INTO clips (id, path, size, mtime_ns, format, motion_type, frames, fps, height, length_unit,"
            " first_frame, analysed_frames, approximated_roles, params_key, indexed_at, blend_frames)"
            " VALUES (1, 'a.bvh', 10, 20, 'bvh', 'walk', 301, 100.0, 70.0, 'cm', 0, 301, '[]', 'key', 'then', 0),"
            " (2, 'b.bvh', 10, 20, 'bvh', 'walk', 1, 100.0, 70.0, 'cm', 0, 1, '[]', 'key', 'then', 0);"
            "INSERT INTO clip_assets VALUES (1, '" +
                json(a.parents) + "', '" + json(a.pose_frames) + "', '" + analysis::encode_int16(a.poses) + "', '" +
                json(a.curve_frames) + "', '" + curve + "', '" + json(a.candidates) +
                "'), (2, '[]', '[]', '', '[]', '[]', '[]');");
  const auto before = db::IndexReader(file).all_assets();  // read as it is, no upgrade needed
  ASSERT_EQ(before.size(), 2u);
  EXPECT_EQ(before.at(1).poses, a.poses);
  EXPECT_EQ(before.at(1).pose_frames, a.pose_frames);
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM clip_assets WHERE typeof(poses) = 'text'"), 2);
  { db::IndexWriter w(file); }
  EXPECT_EQ(scalar(file, "PRAGMA user_version"), 6);
  EXPECT_EQ(scalar(file,
                   "SELECT COUNT(*) FROM clip_assets WHERE typeof(poses) = 'blob' AND typeof(curve) = 'blob'"
                   " AND typeof(pose_frames) = 'blob' AND typeof(curve_frames) = 'blob'"
                   " AND typeof(candidates) = 'blob'"),
            2);
  const auto after = db::IndexReader(file).all_assets();
  ASSERT_EQ(after.size(), 2u);
  for (const auto& [id, old] : before) {
    const analysis::ClipAssets& now = after.at(id);
    EXPECT_EQ(now.parents, old.parents);
    EXPECT_EQ(now.pose_frames, old.pose_frames);
    EXPECT_EQ(now.poses, old.poses);
    EXPECT_EQ(now.curve_frames, old.curve_frames);
    EXPECT_EQ(now.candidates, old.candidates);
    EXPECT_EQ(now.curve, old.curve);  // the same 4 decimals, the same floats: the same drawing
  }
  EXPECT_EQ(after.at(1).curve.at(1), -0.05f);  // 0.25·1 − 0.3, to 4 decimals
  // The same clip_assets columns, type for type, as an index made at schema 6; the clip's
  // fingerprint is kept (the assets are the same, nothing to re-index).
  const auto fresh = dir / "fresh.sqlite";
  { db::IndexWriter w(fresh); }
  const std::string columns =
      "SELECT p.cid, p.name, p.type, p.\"notnull\", p.pk FROM pragma_table_info('clip_assets') p";
  EXPECT_EQ(text_rows(file, columns), text_rows(fresh, columns));
  EXPECT_EQ(db::IndexWriter(file).fingerprints().find("a.bvh")->params_key, "key");
}

TEST(Schema, RefusesNewerAndForeignDatabases) {
  TempDir dir("db_test_versions");
  const auto newer = dir / "newer.sqlite";
  {
    db::Connection c(newer, db::Connection::Mode::ReadWriteCreate);
    c.exec("CREATE TABLE t(x); PRAGMA user_version = 7");
  }
  EXPECT_EQ(db_error([&] { db::IndexWriter w(newer); }),
            newer.string() + ": index schema version 7 is newer than this mocapkf supports (6)");
  EXPECT_EQ(db_error([&] { db::IndexReader r(newer); }),
            newer.string() + ": index schema version 7 is newer than this mocapkf supports (6)");
  const auto foreign = dir / "foreign.sqlite";
  {
    db::Connection c(foreign, db::Connection::Mode::ReadWriteCreate);
    c.exec("CREATE TABLE t(x)");
  }
  EXPECT_EQ(db_error([&] { db::IndexReader r(foreign); }),
            foreign.string() + ": not a mocapkf index (no schema version; build one with 'mocapkf index')");
}

// No room before the schema exists, as SQLite's max_page_count makes it: SQLITE_FULL ("database or
// disk is full") at the first page. Here SQLite rolls back the statement only and the migration's
// guard the rest; the case where SQLite has already rolled back the whole transaction (a write
// that fails in the OS, which made the old code say "cannot rollback - no transaction is
// active") is Hostile.AWriteFailureBeforeTheSchemaExistsNamesTheCause.
TEST(Schema, ADiskFullBeforeTheSchemaExistsSaysSo) {
  TempDir dir("db_test_full");
  const auto file = dir / "index.sqlite";
  db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
  db::configure(c, true);
  c.exec("PRAGMA max_page_count = 2");
  const std::string error = db_error([&] { db::migrate(c); });
  EXPECT_NE(error.find("database or disk is full"), std::string::npos) << error;
  EXPECT_EQ(error.find("cannot rollback"), std::string::npos) << error;
  EXPECT_EQ(error.rfind(file.string() + ": ' CREATE TABLE runs (", 0), 0u)
      << error;  // names the file and the statement
  EXPECT_FALSE(c.in_transaction());
  EXPECT_EQ(db::schema_version(c), 0);  // nothing half-made
  // Room again: the same connection migrates.
  c.exec("PRAGMA max_page_count = 1000000");
  db::migrate(c);
  EXPECT_EQ(db::schema_version(c), db::latest_schema_version());
}

// The same for a transaction that is still open when its statement fails (no automatic rollback):
// the guard rolls back, and the statement's error is what the caller sees.
TEST(Transaction, RollsBackUnlessCommittedAndNeverMasksTheError) {
  TempDir dir("db_test_tx");
  const auto file = dir / "t.sqlite";
  db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
  c.exec("CREATE TABLE t(x INTEGER PRIMARY KEY)");
  const std::string error = db_error([&] {
    db::Transaction tx(c);
    c.exec("INSERT INTO t VALUES (1)");
    c.exec("INSERT INTO t VALUES (1)");  // constraint failure: the transaction stays open
    tx.commit();
  });
  EXPECT_NE(error.find("UNIQUE constraint failed: t.x"), std::string::npos) << error;
  EXPECT_FALSE(c.in_transaction());
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM t"), 0);  // rolled back, first insert included
  {
    db::Transaction tx(c);
    c.exec("INSERT INTO t VALUES (2)");
    tx.commit();
  }
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM t"), 1);
}

// A savepoint keeps what it released and undoes the rest, inside the transaction around it.
TEST(Savepoint, ReleaseKeepsAndTheDestructorUndoesOnlyItsOwnPart) {
  TempDir dir("db_test_savepoint");
  const auto file = dir / "t.sqlite";
  db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
  c.exec("CREATE TABLE t(x INTEGER PRIMARY KEY)");
  {
    db::Transaction tx(c);
    c.exec("INSERT INTO t VALUES (1)");
    {
      db::Savepoint kept(c, "kept");
      c.exec("INSERT INTO t VALUES (2)");
      kept.release();
    }
    const std::string error = db_error([&] {
      db::Savepoint undone(c, "undone");
      c.exec("INSERT INTO t VALUES (3)");
      c.exec("INSERT INTO t VALUES (3)");  // constraint failure: the transaction stays open
      undone.release();
    });
    EXPECT_NE(error.find("UNIQUE constraint failed: t.x"), std::string::npos) << error;
    EXPECT_TRUE(c.in_transaction());  // only the savepoint's part was undone
    tx.commit();
  }
  EXPECT_EQ(text_rows(file, "SELECT group_concat(x) FROM (SELECT x FROM t ORDER BY x)"), "1,2\n");
  EXPECT_THROW(db::Savepoint(c, "no; DROP TABLE t"), std::invalid_argument);
}

// A full disk inside a savepoint: SQLite rolls back the whole transaction by itself (an INSERT
// with no statement journal), so no savepoint is left. The destructor neither throws nor says
// "no such savepoint"; the caller sees SQLITE_FULL.
TEST(Savepoint, AfterSQLiteRolledBackEverythingTheDiskErrorIsWhatIsSeen) {
  TempDir dir("db_test_savepoint_full");
  const auto file = dir / "t.sqlite";
  db::Connection c(file, db::Connection::Mode::ReadWriteCreate);
  db::configure(c, true);
  c.exec("CREATE TABLE t(x TEXT NOT NULL)");
  c.exec("PRAGMA max_page_count = " + std::to_string(scalar(file, "PRAGMA page_count") + 1));
  const std::string error = db_error([&] {
    db::Transaction tx(c);
    db::Savepoint part(c, "part");
    for (int i = 0; i < 100; ++i) c.exec("INSERT INTO t VALUES (printf('%.3000c', 'x'))");
    part.release();
    tx.commit();
  });
  EXPECT_NE(error.find("database or disk is full"), std::string::npos) << error;
  EXPECT_FALSE(c.in_transaction());
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM t"), 0);
}

TEST(Reader, MissingDatabaseIsAnErrorAndIsNotCreated) {
  TempDir dir("db_test_missing");
  const auto file = dir / "none.sqlite";
  const std::string message = db_error([&] { db::IndexReader r(file); });
  EXPECT_NE(message.find(file.string() + ": no index database here"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(Writer, WritesAndReadsBackAClip) {
  TempDir dir("db_test_roundtrip");
  const auto file = dir / "i.sqlite";
  db::IndexWriter w(file);
  const db::RunId run = w.begin_run({{"methods", {"amplitude", "uniform"}}}, 4);
  ClipSpec spec{.path = "cmu/01_01.bvh",
                .motion_type = "jump",
                .frames = 2752,
                .fps = 120.0,
                .description = "playground - forward jumps, turn around",
                .trial = "01_01",
                .methods = {MethodSpec{.method = "amplitude",
                                       .ratio_pct = 5.0,
                                       .paper_error = 2.5,
                                       .pos_mean_pct = 0.8,
                                       .pos_max_pct = 3.0,
                                       .pos_mean_cm = 1.2,
                                       .pos_max_cm = 4.5,
                                       .pos_p99_pct = 2.5,
                                       .pos_p99_cm = 3.75,
                                       .frames_within_1cm = 2000,
                                       .keyframes = {0, 17, 42, 2751}},
                            MethodSpec{.method = "uniform", .ratio_pct = 5.0, .paper_error = 9.0}}};
  auto record = make_record(spec);
  record.analysis->approximated_roles = {"left_toe"};
  w.write(record);
  EXPECT_EQ(w.pending(), 1u);
  w.commit();
  EXPECT_EQ(w.pending(), 0u);

  db::IndexReader r(file);
  const auto found = r.find_clips("cmu/01_01.bvh");
  ASSERT_EQ(found.size(), 1u);
  const db::ClipDetail& d = found[0];
  EXPECT_EQ(d.clip.trial, "01_01");
  EXPECT_EQ(d.clip.motion_type, "jump");
  EXPECT_EQ(d.clip.description, "playground - forward jumps, turn around");
  EXPECT_EQ(d.clip.format, "bvh");
  EXPECT_EQ(d.clip.frames, 2752);
  EXPECT_DOUBLE_EQ(d.clip.fps, 120.0);
  EXPECT_EQ(d.size, 1000);
  EXPECT_EQ(d.mtime_ns, 1'700'000'000'000'000'000);
  EXPECT_EQ(d.asf_path, "");
  EXPECT_EQ(d.length_unit, "in/0.45");
  EXPECT_DOUBLE_EQ(d.height, 70.0);
  EXPECT_DOUBLE_EQ(d.explained_variance, 0.75);
  EXPECT_EQ(d.approximated_roles, std::vector<std::string>{"left_toe"});
  EXPECT_EQ(d.params_key, R"({"methods":["amplitude","uniform"]})");
  EXPECT_EQ(d.run_id, run);
  EXPECT_EQ(d.indexed_at.size(), 24u);  // 2024-01-02T03:04:05.678Z
  ASSERT_EQ(d.clip.methods.size(), 2u);
  const db::MethodStats& a = d.clip.methods[0];
  EXPECT_EQ(a.method, "amplitude");
  EXPECT_EQ(a.metrics.k, 138);  // round(5 % of 2752)
  EXPECT_EQ(a.metrics.frames, d.analysed_frames);
  EXPECT_DOUBLE_EQ(a.metrics.ratio_pct, 5.0);
  EXPECT_DOUBLE_EQ(a.metrics.paper_error, 2.5);
  EXPECT_DOUBLE_EQ(a.metrics.pos_max_cm, 4.5);
  EXPECT_DOUBLE_EQ(a.metrics.pos_p99, 2.5 * 0.7);
  EXPECT_DOUBLE_EQ(a.metrics.pos_p99_pct, 2.5);
  EXPECT_DOUBLE_EQ(a.metrics.pos_p99_cm, 3.75);
  EXPECT_EQ(a.metrics.frames_within_1cm, 2000);
  EXPECT_EQ(a.frames, (std::vector<int>{0, 17, 42, 2751}));
  EXPECT_EQ(a.params, (nlohmann::json{{"interp", "linear"}}));
  const db::MethodStats& u = d.clip.methods[1];
  EXPECT_EQ(u.method, "uniform");
  EXPECT_TRUE(std::isnan(u.metrics.pos_mean_cm));  // NaN (unit unknown) is stored as NULL, read as NaN
  EXPECT_TRUE(std::isnan(u.metrics.pos_p99_cm));
  EXPECT_FALSE(u.metrics.frames_within_1cm.has_value());
  EXPECT_EQ(u.frames, (std::vector<int>{0, 2751}));
  // The key frames are a JSON array the sqlite3 shell can read.
  EXPECT_EQ(text_scalar(file, "SELECT frames FROM keyframes WHERE method = 'amplitude'"), "[0,17,42,2751]");
  EXPECT_EQ(scalar(file, "SELECT json_array_length(frames) FROM keyframes WHERE method = 'amplitude'"), 4);
}

TEST(Writer, RewritingAClipReplacesItsRows) {
  TempDir dir("db_test_replace");
  const auto file = dir / "i.sqlite";
  db::IndexWriter w(file);
  w.begin_run({}, 1);
  w.write(make_record(walk_clip("a.bvh", 10.0)));
  w.write(make_record(walk_clip("b.bvh", 20.0)));
  w.commit();
  ClipSpec again = walk_clip("a.bvh", 33.0);
  again.description = "a very different description";
  again.methods.pop_back();  // amplitude only this time
  w.write(make_record(again));
  w.commit();
  const db::IndexCounts n = w.counts();
  EXPECT_EQ(n.clips, 2);
  EXPECT_EQ(n.keyframes, 3);  // a: amplitude; b: amplitude, uniform
  db::IndexReader r(file);
  const auto a = r.find_clips("a.bvh");
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(a[0].clip.methods.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].clip.methods[0].metrics.ratio_pct, 33.0);
  // The full-text index follows the replacement: the new words are found, the old are gone.
  EXPECT_EQ(r.list_clips({.search = "different"}).size(), 1u);
  const auto walking = r.list_clips({.search = "forward"});
  ASSERT_EQ(walking.size(), 1u);
  EXPECT_EQ(walking[0].path, "b.bvh");
}

TEST(Writer, FailuresReplaceClipsAndAreClearedBySuccess) {
  TempDir dir("db_test_failures");
  const auto file = dir / "i.sqlite";
  db::IndexWriter w(file);
  const db::RunId run = w.begin_run({}, 1);
  w.write(make_record(walk_clip("a.bvh")));
  w.commit();
  w.write(make_failure("a.bvh", "a.bvh:12: expected 96 values, found 95", 501, 43));
  w.write(make_failure("bad.bvh", "bad.bvh:1: first error"));
  w.write(make_failure("bad.bvh", "bad.bvh:3: latest error"));
  w.commit();
  db::IndexCounts n = w.counts();
  EXPECT_EQ(n.clips, 0);
  EXPECT_EQ(n.keyframes, 0);  // cascaded
  EXPECT_EQ(n.failures, 2);
  {
    db::IndexReader r(file);
    EXPECT_TRUE(r.find_clips("a.bvh").empty());
    EXPECT_TRUE(r.list_clips({.search = "walk"}).empty());  // gone from the FTS index too
    const auto f = r.failures();
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].path, "a.bvh");
    EXPECT_EQ(f[0].error, "a.bvh:12: expected 96 values, found 95");
    EXPECT_EQ(f[0].size, 501);
    EXPECT_EQ(f[0].mtime_ns, 43);
    EXPECT_EQ(f[0].run_id, run);
    EXPECT_EQ(f[1].error, "bad.bvh:3: latest error");  // one row per path: the latest
    EXPECT_EQ(r.find_failures("bad.bvh").size(), 1u);
  }
  w.write(make_record(walk_clip("a.bvh")));
  w.commit();
  n = w.counts();
  EXPECT_EQ(n.clips, 1);
  EXPECT_EQ(n.failures, 1);
}

TEST(Writer, InvalidRecordsAreRefused) {
  TempDir dir("db_test_invalid");
  db::IndexWriter w(dir / "i.sqlite");
  analysis::ClipRecord neither;
  neither.meta.path = "x.bvh";
  EXPECT_THROW(w.write(neither), std::invalid_argument);
  auto both = make_record(walk_clip("x.bvh"));
  both.error = "also failed";
  EXPECT_THROW(w.write(both), std::invalid_argument);
  EXPECT_EQ(w.pending(), 0u);
}

TEST(Writer, AFailingRecordLeavesTheBatchIntact) {
  TempDir dir("db_test_atomic");
  const auto file = dir / "i.sqlite";
  db::IndexWriter w(file);
  w.write(make_record(walk_clip("a.bvh", 10.0)));
  w.commit();
  w.write(make_record(walk_clip("b.bvh", 20.0)));  // pending, must survive the failure below
  ClipSpec broken = walk_clip("a.bvh", 99.0);
  broken.methods.push_back(broken.methods[0]);  // the same method twice: primary key violation
  EXPECT_THROW(w.write(make_record(broken)), db::DbError);
  EXPECT_EQ(w.pending(), 1u);
  w.commit();
  db::IndexReader r(file);
  const auto a = r.find_clips("a.bvh");
  ASSERT_EQ(a.size(), 1u);  // the old version, not deleted by the failed replacement
  ASSERT_EQ(a[0].clip.methods.size(), 2u);
  EXPECT_DOUBLE_EQ(a[0].clip.methods[0].metrics.ratio_pct, 10.0);
  EXPECT_EQ(r.find_clips("b.bvh").size(), 1u);
}

TEST(Writer, FingerprintsAndPrune) {
  TempDir dir("db_test_prune");
  const auto file = dir / "i.sqlite";
  db::IndexWriter w(file);
  ClipSpec a = walk_clip("d/a.bvh");
  a.size = 111;
  a.mtime_ns = 222;
  w.write(make_record(a));
  w.write(make_record(walk_clip("d/b.bvh")));
  w.write(make_failure("d/bad.bvh", "broken", 5, 6));
  w.write(make_failure("d/gone.bvh", "broken"));
  const db::Fingerprints fp = w.fingerprints();  // sees the uncommitted batch too
  EXPECT_EQ(fp.size(), 4u);
  const db::Fingerprint* fa = fp.find("d/a.bvh");
  ASSERT_NE(fa, nullptr);
  EXPECT_EQ(fa->size, 111);
  EXPECT_EQ(fa->mtime_ns, 222);
  EXPECT_EQ(fa->params_key, R"({"methods":["amplitude","uniform"]})");
  EXPECT_FALSE(fa->failed);
  EXPECT_TRUE(fp.unchanged("d/a.bvh", 111, 222, R"({"methods":["amplitude","uniform"]})"));
  EXPECT_FALSE(fp.unchanged("d/a.bvh", 112, 222, R"({"methods":["amplitude","uniform"]})"));
  EXPECT_FALSE(fp.unchanged("d/a.bvh", 111, 223, R"({"methods":["amplitude","uniform"]})"));
  EXPECT_FALSE(fp.unchanged("d/a.bvh", 111, 222, R"({"methods":["amplitude"]})"));
  EXPECT_TRUE(fp.find("d/bad.bvh")->failed);
  EXPECT_TRUE(fp.unchanged("d/bad.bvh", 5, 6, R"({"methods":["amplitude","uniform"]})"));
  EXPECT_EQ(fp.find("d/new.bvh"), nullptr);
  EXPECT_FALSE(fp.unchanged("d/new.bvh", 5, 6, ""));

  EXPECT_EQ(w.prune({"d/a.bvh", "d/bad.bvh", "d/new.bvh"}), 2u);  // b.bvh and gone.bvh
  const db::IndexCounts n = w.counts();
  EXPECT_EQ(n.clips, 1);
  EXPECT_EQ(n.keyframes, 2);
  EXPECT_EQ(n.failures, 1);
  EXPECT_EQ(w.prune({"d/a.bvh", "d/bad.bvh"}), 0u);
}

TEST(Writer, RunsRecordParamsAndCounts) {
  TempDir dir("db_test_runs");
  const auto file = dir / "i.sqlite";
  {
    db::IndexWriter w(file);
    const db::RunId first = w.begin_run({{"methods", {"amplitude"}}}, 8);
    w.finish_run({.seen = 10, .indexed = 7, .skipped = 2, .failed = 1});
    const db::RunId second = w.begin_run({}, 1);
    EXPECT_EQ(second, first + 1);
  }
  EXPECT_EQ(text_scalar(file, "SELECT params FROM runs WHERE id = 1"), R"({"methods":["amplitude"]})");
  EXPECT_EQ(scalar(file, "SELECT threads FROM runs WHERE id = 1"), 8);
  EXPECT_EQ(scalar(file, "SELECT seen * 1000 + indexed * 100 + skipped * 10 + failed FROM runs WHERE id = 1"), 10721);
  EXPECT_EQ(text_scalar(file, "SELECT tool_version FROM runs WHERE id = 1"), MOCAPKF_VERSION);
  EXPECT_EQ(scalar(file, "SELECT finished_at IS NOT NULL FROM runs WHERE id = 1"), 1);
  EXPECT_EQ(scalar(file, "SELECT finished_at IS NULL FROM runs WHERE id = 2"), 1);  // never finished
}

// Another connection sees only what was committed, as would a process started after a crash.
TEST(Crash, UncommittedBatchIsInvisible) {
  TempDir dir("db_test_uncommitted");
  const auto file = dir / "i.sqlite";
  db::IndexWriter w(file);
  w.write(make_record(walk_clip("a.bvh")));
  w.commit();
  w.write(make_record(walk_clip("b.bvh")));
  w.write(make_failure("a.bvh", "now broken"));
  db::IndexReader r(file);
  EXPECT_EQ(r.find_clips("a.bvh").size(), 1u);
  EXPECT_TRUE(r.find_clips("b.bvh").empty());
  EXPECT_TRUE(r.failures().empty());
}

// A writer killed with SIGKILL in the middle of a batch: the committed batches are all there,
// the open one is lost as a whole, and the index opens and passes an integrity check.
TEST(Crash, KillNineLosesOnlyTheOpenBatch) {
  TempDir dir("db_test_kill");
  const auto file = dir / "i.sqlite";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    db::IndexWriter w(file);
    w.begin_run({}, 1);
    for (int i = 0; i < 300; ++i) {
      w.write(make_record(walk_clip(numbered_clip(i))));
      if ((i + 1) % 100 == 0) w.commit();  // batches of 100: committed 0..99, 100..199, 200..299
    }
    w.write(make_failure("c1000.bvh", "would replace a committed clip"));
    for (int i = 300; i < 350; ++i) w.write(make_record(walk_clip(numbered_clip(i))));
    std::raise(SIGKILL);
    std::_Exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  {
    db::IndexWriter w(file);  // recovers the WAL
    const db::IndexCounts n = w.counts();
    EXPECT_EQ(n.clips, 300);
    EXPECT_EQ(n.keyframes, 600);
    EXPECT_EQ(n.failures, 0);
    EXPECT_EQ(n.runs, 1);
  }
  EXPECT_EQ(text_scalar(file, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM clips WHERE path = 'c1000.bvh'"), 1);
  EXPECT_EQ(scalar(file, "SELECT COUNT(*) FROM clips WHERE path = 'c1300.bvh'"), 0);
}

// Summary over hand-made records. walk: 4 clips, run: 3 clips; amplitude on all, uniform on w1.
//   walk amplitude ratios 10, 20, 40, 90 → mean 40, median (20 + 40) / 2 = 30
//   run  amplitude ratios  5, 50,  8     → mean 21, median 8 (the middle of 5, 8, 50)
//   all  amplitude 5, 8, 10, 20, 40, 50, 90 → mean 223 / 7, median 20
//   walk frames 120@120 + 240@120 + 360@60 + 600@30 = 1320 frames, 1 + 2 + 6 + 20 = 29 s
TEST(Queries, SummaryMatchesHandComputedAggregates) {
  TempDir dir("db_test_summary");
  const auto file = dir / "i.sqlite";
  {
    db::IndexWriter w(file);
    auto clip = [](std::string path, std::string type, int frames, double fps, std::vector<MethodSpec> m) {
      return make_record(ClipSpec{.path = std::move(path),
                                  .motion_type = std::move(type),
                                  .frames = frames,
                                  .fps = fps,
                                  .methods = std::move(m)});
    };
    w.write(clip("w1.bvh", "walk", 120, 120.0,
                 {{.method = "amplitude",
                   .ratio_pct = 10,
                   .paper_error = 1,
                   .pos_mean_pct = 0.5,
                   .pos_max_pct = 2,
                   .pos_mean_cm = 1.0,
                   .pos_max_cm = 4.0,
                   .pos_p99_pct = 1.5,
                   .pos_p99_cm = 3.0,
                   .frames_within_1cm = 100},
                  {.method = "uniform", .ratio_pct = 7, .paper_error = 8, .pos_mean_pct = 3, .pos_max_pct = 9}}));
    w.write(clip("w2.bvh", "walk", 240, 120.0,
                 {{.method = "amplitude",
                   .ratio_pct = 20,
                   .paper_error = 2,
                   .pos_mean_pct = 1.0,
                   .pos_max_pct = 5,
                   .pos_mean_cm = 2.0,
                   .pos_max_cm = 6.0,
                   .pos_p99_pct = 4,
                   .pos_p99_cm = 5.0,
                   .frames_within_1cm = 60}}));
    w.write(clip("w3.bvh", "walk", 360, 60.0,
                 {{.method = "amplitude",
                   .ratio_pct = 40,
                   .paper_error = 3,
                   .pos_mean_pct = 1.5,
                   .pos_max_pct = 3,
                   .pos_p99_pct = 2}}));
    w.write(clip("w4.bvh", "walk", 600, 30.0,
                 {{.method = "amplitude",
                   .ratio_pct = 90,
                   .paper_error = 6,
                   .pos_mean_pct = 1.0,
                   .pos_max_pct = 4,
                   .pos_p99_pct = 3}}));
    w.write(clip("r1.bvh", "run", 100, 100.0, {{.method = "amplitude", .ratio_pct = 5, .paper_error = 4}}));
    w.write(clip("r2.bvh", "run", 100, 100.0, {{.method = "amplitude", .ratio_pct = 50, .paper_error = 4}}));
    w.write(clip("r3.bvh", "run", 100, 100.0, {{.method = "amplitude", .ratio_pct = 8, .paper_error = 1}}));
    w.write(make_failure("broken.bvh", "not counted"));
    w.commit();
  }
  db::IndexReader r(file);
  const db::Summary s = r.summary();
  ASSERT_EQ(s.by_type.size(), 3u);  // run/amplitude, walk/amplitude, walk/uniform
  const db::SummaryRow& run = s.by_type[0];
  EXPECT_EQ(run.motion_type, "run");
  EXPECT_EQ(run.method, "amplitude");
  EXPECT_EQ(run.clips, 3);
  EXPECT_EQ(run.frames, 300);
  EXPECT_NEAR(run.hours, 3.0 / 3600.0, 1e-12);
  EXPECT_NEAR(run.mean_ratio_pct, 21.0, 1e-12);
  EXPECT_NEAR(run.median_ratio_pct, 8.0, 1e-12);
  EXPECT_NEAR(*run.mean_paper_error, 3.0, 1e-12);
  EXPECT_FALSE(run.mean_pos_mean_cm.has_value());  // no run clip has a known unit
  EXPECT_EQ(run.clips_with_cm, 0);
  EXPECT_FALSE(run.within_1cm_pct.has_value());
  EXPECT_EQ(run.frames_with_cm, 0);

  const db::SummaryRow& walk = s.by_type[1];
  EXPECT_EQ(walk.motion_type, "walk");
  EXPECT_EQ(walk.method, "amplitude");
  EXPECT_EQ(walk.clips, 4);
  EXPECT_EQ(walk.frames, 1320);
  EXPECT_NEAR(walk.hours, 29.0 / 3600.0, 1e-12);
  EXPECT_NEAR(walk.mean_ratio_pct, 40.0, 1e-12);
  EXPECT_NEAR(walk.median_ratio_pct, 30.0, 1e-12);
  EXPECT_NEAR(*walk.mean_paper_error, 3.0, 1e-12);   // (1 + 2 + 3 + 6) / 4
  EXPECT_NEAR(*walk.mean_pos_mean_pct, 1.0, 1e-12);  // (0.5 + 1 + 1.5 + 1) / 4
  EXPECT_NEAR(*walk.max_pos_max_pct, 5.0, 1e-12);
  EXPECT_NEAR(*walk.mean_pos_mean_cm, 1.5, 1e-12);  // over the 2 clips with cm
  EXPECT_NEAR(*walk.max_pos_max_cm, 6.0, 1e-12);
  EXPECT_EQ(walk.clips_with_cm, 2);
  // p99: the worst clip's, and the clips' weighted by frames: (1.5·120 + 4·240 + 2·360 + 3·600) / 1320.
  EXPECT_NEAR(*walk.max_pos_p99_pct, 4.0, 1e-12);
  EXPECT_NEAR(*walk.frame_mean_pos_p99_pct, 3660.0 / 1320.0, 1e-12);
  EXPECT_NEAR(*walk.max_pos_p99_cm, 5.0, 1e-12);
  EXPECT_NEAR(*walk.frame_mean_pos_p99_cm, (3.0 * 120 + 5.0 * 240) / 360.0, 1e-12);  // the 2 clips with cm
  // Within 1 cm: (100 + 60) of the 120 + 240 frames whose unit is known.
  EXPECT_EQ(walk.frames_within_1cm, 160);
  EXPECT_EQ(walk.frames_with_cm, 360);
  EXPECT_NEAR(*walk.within_1cm_pct, 100.0 * 160 / 360, 1e-12);

  const db::SummaryRow& uniform = s.by_type[2];
  EXPECT_EQ(uniform.method, "uniform");
  EXPECT_EQ(uniform.clips, 1);
  EXPECT_NEAR(uniform.median_ratio_pct, 7.0, 1e-12);

  ASSERT_EQ(s.all_types.size(), 2u);
  const db::SummaryRow& all = s.all_types[0];
  EXPECT_EQ(all.motion_type, "");
  EXPECT_EQ(all.method, "amplitude");
  EXPECT_EQ(all.clips, 7);
  EXPECT_EQ(all.frames, 1620);
  EXPECT_NEAR(all.mean_ratio_pct, 223.0 / 7.0, 1e-12);
  EXPECT_NEAR(all.median_ratio_pct, 20.0, 1e-12);
  EXPECT_NEAR(*all.frame_mean_pos_p99_pct, 3660.0 / 1620.0, 1e-12);  // the run clips' p99 is 0
  EXPECT_NEAR(*all.within_1cm_pct, 100.0 * 160 / 360, 1e-12);        // run clips: no unit, not counted

  const db::Summary runs_only = r.summary(std::string("run"));
  ASSERT_EQ(runs_only.by_type.size(), 1u);
  EXPECT_EQ(runs_only.by_type[0].motion_type, "run");
  EXPECT_TRUE(runs_only.all_types.empty());
  EXPECT_TRUE(r.summary(std::string("swim")).by_type.empty());
}

TEST(Queries, ListClipsFilters) {
  TempDir dir("db_test_list");
  const auto file = dir / "i.sqlite";
  {
    db::IndexWriter w(file);
    auto clip = [](std::string path, std::string type, int frames, std::string description) {
      return make_record(
          ClipSpec{.path = std::move(path),
                   .motion_type = std::move(type),
                   .frames = frames,
                   .description = std::move(description),
                   .methods = {{.method = "amplitude", .ratio_pct = 4}, {.method = "uniform", .ratio_pct = 4}}});
    };
    w.write(clip("cmu/02_01.bvh", "walk", 300, "walk"));
    w.write(clip("cmu/01_01.bvh", "jump", 2752, "playground - forward jumps, turn around"));
    w.write(clip("cmu/09_06.bvh", "run", 141, "run"));
    w.write(clip("cmu/16_15.bvh", "walk", 500, "walk/wander"));
    ClipSpec only_amp{.path = "x/solo.bvh",
                      .motion_type = "walk",
                      .frames = 50,
                      .methods = {{.method = "amplitude", .ratio_pct = 10}}};
    w.write(make_record(only_amp));
    w.commit();
  }
  db::IndexReader r(file);
  const auto all = r.list_clips({});
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[0].path, "cmu/01_01.bvh");  // ordered by path
  EXPECT_EQ(all[4].path, "x/solo.bvh");
  ASSERT_EQ(all[0].methods.size(), 2u);
  EXPECT_EQ(all[0].methods[0].method, "amplitude");
  EXPECT_EQ(all[0].methods[0].metrics.k, 110);  // round(4 % of 2752)

  EXPECT_EQ(r.list_clips({.motion_type = "walk"}).size(), 3u);
  EXPECT_EQ(r.list_clips({.min_frames = 300}).size(), 3u);
  EXPECT_EQ(r.list_clips({.motion_type = "walk", .min_frames = 301}).size(), 1u);
  EXPECT_EQ(r.list_clips({.limit = 2}).size(), 2u);
  // FTS: whole words, or prefixes with '*' ("jump*" finds "jumps"), in descriptions and paths.
  EXPECT_EQ(r.list_clips({.search = "jumps"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "JUMPS"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "arou"}).size(), 0u);
  EXPECT_EQ(r.list_clips({.search = "arou*"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "jump"}).size(), 1u);  // the motion type is indexed too
  EXPECT_EQ(r.list_clips({.search = "play*"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "forward turn"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "forward swim"}).size(), 0u);
  EXPECT_EQ(r.list_clips({.search = "wander"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "solo"}).size(), 1u);
  EXPECT_EQ(r.list_clips({.search = "walk/wander"}).size(), 1u);  // punctuation is no syntax error
  EXPECT_EQ(r.list_clips({.search = "   "}).size(), 5u);          // no words: no filter
  const auto uniform = r.list_clips({.method = "uniform"});
  ASSERT_EQ(uniform.size(), 4u);  // solo.bvh has no uniform row
  for (const auto& c : uniform) {
    ASSERT_EQ(c.methods.size(), 1u);
    EXPECT_EQ(c.methods[0].method, "uniform");
  }
}

TEST(Queries, FindClipsByPathTrialOrSuffix) {
  TempDir dir("db_test_find");
  const auto file = dir / "i.sqlite";
  {
    db::IndexWriter w(file);
    for (const char* path : {"cmu_mb/01_01.bvh", "cmu_asfamc/01_01.amc", "cmu_daz/09_06.bvh"}) {
      ClipSpec s = walk_clip(path);
      s.trial = mocapkf::labels::cmu_trial_from_path(path);
      w.write(make_record(s));
    }
    w.commit();
  }
  db::IndexReader r(file);
  EXPECT_EQ(r.find_clips("cmu_mb/01_01.bvh").size(), 1u);
  EXPECT_EQ(r.find_clips("01_01").size(), 2u);  // ambiguous: a BVH and an AMC
  const auto by_suffix = r.find_clips("09_06.bvh");
  ASSERT_EQ(by_suffix.size(), 1u);
  EXPECT_EQ(by_suffix[0].clip.path, "cmu_daz/09_06.bvh");
  EXPECT_EQ(r.find_clips("09_06").size(), 1u);
  EXPECT_TRUE(r.find_clips("6.bvh").empty());  // a suffix must start at a '/'
  EXPECT_TRUE(r.find_clips("nothing").empty());
}

TEST(Queries, FtsQueryQuotesEveryWord) {
  EXPECT_EQ(db::fts_query("walk"), "\"walk\"");
  EXPECT_EQ(db::fts_query("  run/jog  fast "), "\"run/jog\" \"fast\"");
  EXPECT_EQ(db::fts_query("jump*"), "\"jump\"*");
  EXPECT_EQ(db::fts_query("say \"hi"), "\"say\" \"\"\"hi\"");
  EXPECT_EQ(db::fts_query("AND OR"), "\"AND\" \"OR\"");
  EXPECT_EQ(db::fts_query(""), "");
}
