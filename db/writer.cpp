#include "db/writer.hpp"

#include <stdexcept>
#include <vector>

#include "db/assets_row.hpp"
#include "db/columns.hpp"
#include "db/schema.hpp"
#include "db/sqlite.hpp"
#include "db/transaction.hpp"
#include "text/int_array_json.hpp"
#include "text/json_text.hpp"

namespace mocapkf::db {

namespace {

constexpr std::string_view kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

std::string with_now(std::string_view before, std::string_view after) {
  return std::string(before) + std::string(kNow) + std::string(after);
}

std::optional<std::string> non_empty(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return s;
}

}  // namespace

// ---- IndexWriter ----------------------------------------------------------------------------

struct IndexWriter::Impl {
  explicit Impl(const std::filesystem::path& path)
      : connection(path, Connection::Mode::ReadWriteCreate),
        // The schema must exist before the statements below are prepared against it.
        migrated((configure(connection, true), migrate(connection), true)),
        begin(connection, "BEGIN IMMEDIATE"),
        commit(connection, "COMMIT"),
        delete_clip(connection, "DELETE FROM clips WHERE path = ?1"),
        delete_failure(connection, "DELETE FROM failures WHERE path = ?1"),
        insert_clip(connection, insert_sql(kClips, {{"indexed_at", kNow}})),
        insert_keyframes(connection, insert_sql(kKeyframes)),
        insert_assets(connection, insert_sql(kClipAssets)),
        insert_failure(connection, insert_sql(kFailures, {{"at", kNow}}, "INSERT OR REPLACE")) {}

  void ensure_transaction() {
    if (!connection.in_transaction()) {
      begin.run();
      pending = 0;
    }
  }
  void commit_open() {
    if (connection.in_transaction()) commit.run();
    pending = 0;
  }
  void write_clip(const analysis::ClipRecord& record);
  void write_failure(const analysis::ClipRecord& record);
  void write_assets(std::int64_t clip_id, const analysis::ClipAssets& assets);

  Connection connection;
  bool migrated;
  Statement begin, commit;
  Statement delete_clip, delete_failure, insert_clip, insert_keyframes, insert_assets, insert_failure;
  std::optional<RunId> run;
  std::size_t pending = 0;
  std::string frames_json;  // reused buffer
};

void IndexWriter::Impl::write_clip(const analysis::ClipRecord& record) {
  const analysis::ClipMeta& m = record.meta;
  const analysis::ClipAnalysis& a = *record.analysis;
  delete_clip.bind(1, m.path).run();
  delete_failure.bind(1, m.path).run();

  const nlohmann::json roles = a.approximated_roles;
  insert_clip.bind(kClips.param("path"), m.path)
      .bind(kClips.param("size"), m.size)
      .bind(kClips.param("mtime_ns"), m.mtime_ns)
      .bind(kClips.param("format"), m.format)
      .bind(kClips.param("asf_path"), non_empty(m.asf_path))
      .bind(kClips.param("subject"), non_empty(m.subject))
      .bind(kClips.param("trial"), non_empty(m.trial))
      .bind(kClips.param("description"), non_empty(m.description))
      .bind(kClips.param("motion_type"), m.motion_type.empty() ? std::string("unknown") : m.motion_type)
      .bind(kClips.param("frames"), m.frames)
      .bind(kClips.param("fps"), m.fps)
      .bind(kClips.param("joints"), m.joints)
      .bind(kClips.param("channels"), m.channels)
      .bind(kClips.param("height"), a.height > 0.0 ? a.height : m.height)
      .bind(kClips.param("length_unit"), non_empty(m.length_unit))
      .bind(kClips.param("first_frame"), a.first_frame)
      .bind(kClips.param("analysed_frames"), a.frames)
      .bind(kClips.param("explained_variance"), a.explained_variance)
      .bind(kClips.param("approximated_roles"), text::json_text(roles))
      .bind(kClips.param("params_key"), record.params_key)
      .bind(kClips.param("run_id"), run)
      .bind(kClips.param("blend_frames"), a.blend_frames)
      .run();
  const std::int64_t clip_id = connection.last_insert_rowid();

  for (const analysis::MethodResult& method : a.methods) {
    const eval::Metrics& x = method.metrics;
    text::write_int_array_json(frames_json, method.keyframes);
    insert_keyframes.bind(kKeyframes.param("clip_id"), clip_id)
        .bind(kKeyframes.param("method"), method.method)
        .bind(kKeyframes.param("params"), text::json_text(method.params))
        .bind(kKeyframes.param("frames"), frames_json);
    eval::Metrics::fields(x, [&](auto field) {
      if (!field.column.empty()) insert_keyframes.bind(kKeyframes.index_of(field.column) + 1, field.value);
    });
    insert_keyframes.run();
  }
  write_assets(clip_id, a.assets);  // always a row: a missing one means "indexed before schema 2"
}

void IndexWriter::Impl::write_assets(std::int64_t clip_id, const analysis::ClipAssets& assets) {
  bind_assets(insert_assets, clip_id, assets);
  insert_assets.run();
}

void IndexWriter::Impl::write_failure(const analysis::ClipRecord& record) {
  const analysis::ClipMeta& m = record.meta;
  // A file that now fails is not indexed any more: its old rows go.
  delete_clip.bind(1, m.path).run();
  insert_failure.bind(kFailures.param("path"), m.path)
      .bind(kFailures.param("error"), *record.error)
      .bind(kFailures.param("size"), m.size)
      .bind(kFailures.param("mtime_ns"), m.mtime_ns)
      .bind(kFailures.param("params_key"), record.params_key)
      .bind(kFailures.param("run_id"), run)
      .run();
}

IndexWriter::IndexWriter(const std::filesystem::path& db_path) : impl_(std::make_unique<Impl>(db_path)) {}

IndexWriter::~IndexWriter() {
  try {
    impl_->commit_open();
  } catch (...) {
    // A destructor cannot report; what was not committed is lost as a whole, as after a crash.
  }
}

const std::filesystem::path& IndexWriter::path() const { return impl_->connection.path(); }

RunId IndexWriter::begin_run(const nlohmann::json& params, int threads) {
  impl_->commit_open();
  Statement insert(impl_->connection, insert_sql(kRuns, {{"started_at", kNow}}));
  insert.bind(kRuns.param("tool_version"), MOCAPKF_VERSION)
      .bind(kRuns.param("params"), text::json_text(params))
      .bind(kRuns.param("threads"), threads)
      .run();
  impl_->run = impl_->connection.last_insert_rowid();
  return *impl_->run;
}

void IndexWriter::write(const analysis::ClipRecord& record) {
  if (record.analysis.has_value() == record.error.has_value())
    throw std::invalid_argument("index record for '" + record.meta.path +
                                "' must carry either an analysis or an error");
  if (record.meta.path.empty()) throw std::invalid_argument("index record without a path");
  impl_->ensure_transaction();
  // A failing record undoes only itself (or, after a full disk, SQLite has undone the batch);
  // either way its own error is what the caller sees.
  Savepoint this_record(impl_->connection, "clip");
  if (record.error)
    impl_->write_failure(record);
  else
    impl_->write_clip(record);
  this_record.release();
  ++impl_->pending;
}

void IndexWriter::commit() { impl_->commit_open(); }

std::size_t IndexWriter::pending() const { return impl_->pending; }

void IndexWriter::finish_run(const RunCounts& counts) {
  impl_->commit_open();
  if (!impl_->run) throw std::logic_error("finish_run() without begin_run()");
  Statement update(
      impl_->connection,
      with_now("UPDATE runs SET seen = ?1, indexed = ?2, skipped = ?3, failed = ?4, finished_at = ", " WHERE id = ?5"));
  update.bind(1, counts.seen)
      .bind(2, counts.indexed)
      .bind(3, counts.skipped)
      .bind(4, counts.failed)
      .bind(5, *impl_->run)
      .run();
  impl_->run.reset();
}

Fingerprints IndexWriter::fingerprints() {
  Fingerprints out;
  Statement select(impl_->connection,
                   // A clip without browse assets (indexed before schema 2), with a method row
                   // without its p99 (before schema 3; written for every row since), or without
                   // its blend-in count (before schema 4) gets an empty params key, so the next
                   // run re-indexes it.
                   "SELECT path, size, mtime_ns,"
                   " CASE WHEN blend_frames IS NOT NULL"
                   " AND EXISTS (SELECT 1 FROM clip_assets a WHERE a.clip_id = clips.id)"
                   " AND NOT EXISTS (SELECT 1 FROM keyframes k WHERE k.clip_id = clips.id AND k.pos_p99 IS NULL)"
                   " THEN params_key ELSE '' END, 0 FROM clips"
                   " UNION ALL SELECT path, size, mtime_ns, params_key, 1 FROM failures");
  while (select.step())
    out.add(select.text(0), Fingerprint{select.int64(1), select.int64(2), select.text(3), select.int64(4) != 0});
  return out;
}

void IndexWriter::forget_folder_failures() {
  impl_->ensure_transaction();
  Statement(impl_->connection, "DELETE FROM failures WHERE substr(path, -1) = '/'").run();
}

std::size_t IndexWriter::prune(const std::unordered_set<std::string>& existing,
                               const std::function<bool(std::string_view)>& keep) {
  impl_->commit_open();
  std::vector<std::string> gone;
  {
    Statement select(impl_->connection, "SELECT path FROM clips UNION SELECT path FROM failures");
    while (select.step()) {
      std::string path = select.text(0);
      if (!existing.contains(path) && !(keep && keep(path))) gone.push_back(std::move(path));
    }
  }
  if (gone.empty()) return 0;
  impl_->ensure_transaction();
  for (const std::string& path : gone) {
    impl_->delete_clip.bind(1, path).run();
    impl_->delete_failure.bind(1, path).run();
  }
  impl_->commit_open();
  return gone.size();
}

IndexCounts IndexWriter::counts() {
  Statement select(impl_->connection,
                   "SELECT (SELECT COUNT(*) FROM runs), (SELECT COUNT(*) FROM clips),"
                   " (SELECT COUNT(*) FROM keyframes), (SELECT COUNT(*) FROM failures)");
  select.step();
  return IndexCounts{select.int64(0), select.int64(1), select.int64(2), select.int64(3)};
}

}  // namespace mocapkf::db
