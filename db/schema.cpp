#include "db/schema.hpp"

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "db/assets_row.hpp"
#include "db/columns.hpp"
#include "db/transaction.hpp"

namespace mocapkf::db {

namespace {

// What a migration adds to the summary views: columns of each joined row (each starting
// ",\n"), and aggregates over them (likewise). Empty: the views as migration 1 made them.
struct ViewAdditions {
  std::string_view inputs;
  std::string_view aggregates;
};

// Aggregates of keyframes joined to clips, grouped by `group_columns`. The median uses the window
// rank of each row in its group: the middle one (odd counts) or the mean of the middle two.
std::string summary_view(std::string_view name, std::string_view group_columns, std::string_view select_columns,
                         ViewAdditions additions = {}) {
  const std::string g(group_columns);
  std::string sql = "CREATE VIEW " + std::string(name) +
                    " AS\nWITH r AS (\n  SELECT c.motion_type, k.method,"
                    " c.frames, c.fps, k.ratio_pct, k.paper_error,\n"
                    "         k.pos_mean_pct, k.pos_max_pct, k.pos_mean_cm, k.pos_max_cm" +
                    std::string(additions.inputs) +
                    ",\n"
                    "         ROW_NUMBER() OVER (PARTITION BY " +
                    g +
                    " ORDER BY k.ratio_pct) AS rn,\n"
                    "         COUNT(*) OVER (PARTITION BY " +
                    g +
                    ") AS n\n"
                    "  FROM keyframes k JOIN clips c ON c.id = k.clip_id)\n"
                    "SELECT " +
                    std::string(select_columns) +
                    ",\n"
                    "       COUNT(*) AS clips,\n"
                    "       SUM(frames) AS frames,\n"
                    "       SUM(frames / fps) / 3600.0 AS hours,\n"
                    "       AVG(ratio_pct) AS mean_ratio_pct,\n"
                    "       AVG(CASE WHEN rn IN ((n + 1) / 2, (n + 2) / 2) THEN ratio_pct END) AS median_ratio_pct,\n"
                    "       AVG(paper_error) AS mean_paper_error,\n"
                    "       AVG(pos_mean_pct) AS mean_pos_mean_pct,\n"
                    "       MAX(pos_max_pct) AS max_pos_max_pct,\n"
                    "       AVG(pos_mean_cm) AS mean_pos_mean_cm,\n"
                    "       MAX(pos_max_cm) AS max_pos_max_cm,\n"
                    "       COUNT(pos_mean_cm) AS clips_with_cm" +
                    std::string(additions.aggregates) +
                    "\n"
                    "FROM r GROUP BY " +
                    g + ";\n";
  return sql;
}

std::string migration_1() {
  std::string sql = R"sql(
CREATE TABLE runs (
  id           INTEGER PRIMARY KEY,
  started_at   TEXT NOT NULL,
  finished_at  TEXT,
  tool_version TEXT NOT NULL,
  params       TEXT NOT NULL,
  threads      INTEGER NOT NULL,
  seen         INTEGER,
  indexed      INTEGER,
  skipped      INTEGER,
  failed       INTEGER
);
CREATE TABLE clips (
  id                 INTEGER PRIMARY KEY,
  path               TEXT NOT NULL UNIQUE,
  size               INTEGER NOT NULL,
  mtime_ns           INTEGER NOT NULL,
  format             TEXT NOT NULL,
  asf_path           TEXT,
  subject            TEXT,
  trial              TEXT,
  description        TEXT,
  motion_type        TEXT NOT NULL,
  frames             INTEGER NOT NULL,
  fps                REAL,
  joints             INTEGER,
  channels           INTEGER,
  height             REAL,
  length_unit        TEXT,
  first_frame        INTEGER NOT NULL,
  analysed_frames    INTEGER NOT NULL,
  explained_variance REAL,
  approximated_roles TEXT NOT NULL,
  params_key         TEXT NOT NULL,
  indexed_at         TEXT NOT NULL,
  run_id             INTEGER REFERENCES runs(id)
);
CREATE INDEX clips_trial ON clips(trial);
CREATE INDEX clips_motion_type ON clips(motion_type);
CREATE TABLE keyframes (
  clip_id      INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE,
  method       TEXT NOT NULL,
  params       TEXT NOT NULL,
  k            INTEGER NOT NULL,
  ratio_pct    REAL NOT NULL,
  paper_error  REAL,
  paper_rmse   REAL,
  pos_mean     REAL,
  pos_max      REAL,
  pos_mean_pct REAL,
  pos_max_pct  REAL,
  pos_mean_cm  REAL,
  pos_max_cm   REAL,
  frames       TEXT NOT NULL,
  PRIMARY KEY (clip_id, method)
) WITHOUT ROWID;
CREATE INDEX keyframes_method ON keyframes(method);
CREATE TABLE failures (
  path       TEXT PRIMARY KEY,
  error      TEXT NOT NULL,
  size       INTEGER NOT NULL,
  mtime_ns   INTEGER NOT NULL,
  params_key TEXT NOT NULL,
  run_id     INTEGER REFERENCES runs(id),
  at         TEXT NOT NULL
);
CREATE VIRTUAL TABLE clips_fts USING fts5(
  description, motion_type, path, trial,
  content = 'clips', content_rowid = 'id', tokenize = 'unicode61');
CREATE TRIGGER clips_fts_insert AFTER INSERT ON clips BEGIN
  INSERT INTO clips_fts(rowid, description, motion_type, path, trial)
  VALUES (new.id, new.description, new.motion_type, new.path, new.trial);
END;
CREATE TRIGGER clips_fts_delete AFTER DELETE ON clips BEGIN
  INSERT INTO clips_fts(clips_fts, rowid, description, motion_type, path, trial)
  VALUES ('delete', old.id, old.description, old.motion_type, old.path, old.trial);
END;
CREATE TRIGGER clips_fts_update AFTER UPDATE ON clips BEGIN
  INSERT INTO clips_fts(clips_fts, rowid, description, motion_type, path, trial)
  VALUES ('delete', old.id, old.description, old.motion_type, old.path, old.trial);
  INSERT INTO clips_fts(rowid, description, motion_type, path, trial)
  VALUES (new.id, new.description, new.motion_type, new.path, new.trial);
END;
)sql";
  sql += summary_view("type_summary", "motion_type, method", "motion_type, method");
  sql += summary_view("method_summary", "method", "method");
  return sql;
}

// What `browse` draws without the library files (see analysis/assets.hpp). One row per clip,
// keyed like `keyframes`, so merged indexes carry it as plain rows. Clips indexed before this
// migration have no row; the writer's fingerprints treat them as changed, so the next index run
// fills it in.
std::string migration_2() {
  return R"sql(
CREATE TABLE clip_assets (
  clip_id      INTEGER PRIMARY KEY REFERENCES clips(id) ON DELETE CASCADE,
  parents      TEXT NOT NULL,
  pose_frames  TEXT NOT NULL,
  poses        TEXT NOT NULL,
  curve_frames TEXT NOT NULL,
  curve        TEXT NOT NULL,
  candidates   TEXT NOT NULL
);
)sql";
}

// Each method's 99th-percentile frame error and its frames within 1 cm (eval::Metrics), and the
// library figures in the summary views. Rows written before this migration hold NULL there; the
// writer's fingerprints treat their clips as changed, so the next index run fills them in.
//
// Per-clip percentiles do not combine into the library's exactly, so the views give two honest
// figures instead: max_pos_p99_* (the worst clip's p99: an upper bound on the p99 over all the
// group's frames, since no clip has more than 1 % of its frames above it) and
// frame_mean_pos_p99_* (the mean of the clips' p99s weighted by analysed frames). The share of
// frames within 1 cm is exact: Σ frames within / Σ analysed frames, over clips with a known unit.
std::string migration_3() {
  std::string sql = R"sql(
ALTER TABLE keyframes ADD COLUMN pos_p99 REAL;
ALTER TABLE keyframes ADD COLUMN pos_p99_pct REAL;
ALTER TABLE keyframes ADD COLUMN pos_p99_cm REAL;
ALTER TABLE keyframes ADD COLUMN frames_within_1cm INTEGER;
DROP VIEW type_summary;
DROP VIEW method_summary;
)sql";
  const ViewAdditions additions{
      ",\n         c.analysed_frames, k.pos_p99_pct, k.pos_p99_cm, k.frames_within_1cm",
      ",\n       MAX(pos_p99_pct) AS max_pos_p99_pct,\n"
      "       SUM(pos_p99_pct * analysed_frames) / SUM(CASE WHEN pos_p99_pct IS NOT NULL THEN analysed_frames END)"
      " AS frame_mean_pos_p99_pct,\n"
      "       MAX(pos_p99_cm) AS max_pos_p99_cm,\n"
      "       SUM(pos_p99_cm * analysed_frames) / SUM(CASE WHEN pos_p99_cm IS NOT NULL THEN analysed_frames END)"
      " AS frame_mean_pos_p99_cm,\n"
      "       SUM(frames_within_1cm) AS frames_within_1cm,\n"
      "       SUM(CASE WHEN frames_within_1cm IS NOT NULL THEN analysed_frames END) AS frames_with_cm,\n"
      "       100.0 * SUM(frames_within_1cm) / SUM(CASE WHEN frames_within_1cm IS NOT NULL THEN analysed_frames END)"
      " AS within_1cm_pct"};
  sql += summary_view("type_summary", "motion_type, method", "motion_type, method", additions);
  sql += summary_view("method_summary", "method", "method", additions);
  return sql;
}

// The blend-in on its own: first_frame counts the inserted T-pose and the frames that blend out
// of it (motion/clip.hpp, detect_inserted_pose); blend_frames is the second part. Rows written
// before this migration hold NULL; the writer's fingerprints treat their clips as changed, so the
// next index run fills it in.
std::string migration_4() {
  return R"sql(
ALTER TABLE clips ADD COLUMN blend_frames INTEGER;
)sql";
}

// The shard bookkeeping (db/shards.hpp): which shard a shard file is, where each of its runs ran
// and whether it completed, and which shards a merged index holds. Builds before this migration
// created these tables outside the migrations, only in shard files and merged indexes, with the
// same definitions: hence IF NOT EXISTS, so such an index migrates with its rows as they are.
std::string migration_5() {
  return R"sql(
CREATE TABLE IF NOT EXISTS shard (
  id           INTEGER PRIMARY KEY CHECK (id = 1),
  shard_index  INTEGER NOT NULL,
  shard_count  INTEGER NOT NULL,
  params_key   TEXT NOT NULL,
  tool_version TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS shard_runs (
  run_id      INTEGER PRIMARY KEY REFERENCES runs(id),
  shard_index INTEGER NOT NULL,
  shard_count INTEGER NOT NULL,
  host        TEXT NOT NULL,
  complete    INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE IF NOT EXISTS merged_shards (
  shard_index  INTEGER PRIMARY KEY,
  shard_count  INTEGER NOT NULL,
  params_key   TEXT NOT NULL,
  tool_version TEXT NOT NULL,
  host         TEXT NOT NULL,
  source       TEXT NOT NULL,
  signature    TEXT NOT NULL,
  merged_at    TEXT NOT NULL
);
)sql";
}

// The browse assets packed (db/assets_row.hpp): the poses as bone vectors predicted from the
// previous pose and bit-packed, the curve as quantised int16, the frame lists as packed gaps,
// each a BLOB instead of base64 or JSON text (about a sixth of the bytes). The table is rebuilt
// with BLOB columns and every row rewritten by the C++ step, decoded as it was and encoded anew.
std::string migration_6() {
  return R"sql(
CREATE TABLE clip_assets_packed (
  clip_id      INTEGER PRIMARY KEY REFERENCES clips(id) ON DELETE CASCADE,
  parents      TEXT NOT NULL,
  pose_frames  BLOB NOT NULL,
  poses        BLOB NOT NULL,
  curve_frames BLOB NOT NULL,
  curve        BLOB NOT NULL,
  candidates   BLOB NOT NULL
);
)sql";
}

void migration_6_step(Connection& connection) {
  {
    Statement select(connection, "SELECT " + select_list(kClipAssets) + " FROM clip_assets");
    Statement insert(connection,
                     insert_sql("clip_assets_packed", std::span<const std::string_view>(kClipAssets.names)));
    while (select.step()) {
      bind_assets(insert, select.int64(kClipAssets["clip_id"]), read_assets(select, connection.path()));
      insert.run();
    }
  }
  connection.exec("DROP TABLE clip_assets; ALTER TABLE clip_assets_packed RENAME TO clip_assets;");
}

// A migration: its SQL, then (when given) a C++ step that rewrites rows SQL cannot; `vacuum`
// when it frees most of the file (the pages of the rows it rewrote), which VACUUM gives back.
struct Migration {
  std::string sql;
  void (*step)(Connection&) = nullptr;
  bool vacuum = false;
};

// Append migration N+1 here; never edit a migration that has shipped.
const std::vector<Migration>& migrations() {
  static const std::vector<Migration> all{{migration_1()}, {migration_2()}, {migration_3()},
                                          {migration_4()}, {migration_5()}, {migration_6(), migration_6_step, true}};
  return all;
}

}  // namespace

int latest_schema_version() { return static_cast<int>(migrations().size()); }

// Migration 5 adds only the shard bookkeeping, which no reader reads; migration 6 changes only
// how clip_assets is encoded, and the reader decodes both encodings (db/assets_row.hpp).
int oldest_readable_schema_version() { return 4; }

int schema_version(Connection& connection) {
  Statement stmt(connection, "PRAGMA user_version");
  return stmt.step() ? stmt.integer(0) : 0;
}

void migrate(Connection& connection, int target) {
  const int latest = latest_schema_version();
  int version = schema_version(connection);
  if (version > latest)
    throw DbError(connection.path().string() + ": index schema version " + std::to_string(version) +
                  " is newer than this mocapkf supports (" + std::to_string(latest) + ")");
  bool vacuum = false;
  for (; version < std::min(target, latest); ++version) {
    // IMMEDIATE takes the write lock first, so two processes cannot apply the same migration.
    // A failure rolls back without masking its cause (a full disk, not "cannot rollback").
    Transaction transaction(connection, Transaction::Kind::Immediate);
    if (schema_version(connection) == version) {
      const Migration& m = migrations()[static_cast<std::size_t>(version)];
      connection.exec(m.sql);
      if (m.step) m.step(connection);
      vacuum = vacuum || m.vacuum;
      connection.exec("PRAGMA user_version = " + std::to_string(version + 1));
    }
    transaction.commit();
  }
  // Outside any transaction (VACUUM cannot run in one), after the migrations committed.
  if (vacuum) connection.exec("VACUUM");
}

void configure(Connection& connection, bool writer) {
  connection.exec("PRAGMA busy_timeout = 5000");
  if (writer) connection.exec("PRAGMA journal_mode = WAL");
  connection.exec("PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON");
}

}  // namespace mocapkf::db
