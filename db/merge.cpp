#include "db/merge.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <system_error>

#include <sqlite3.h>

#include "db/schema.hpp"
#include "db/shards.hpp"
#include "db/transaction.hpp"

namespace mocapkf::db {

namespace fs = std::filesystem;

namespace {

std::string sql_name(std::string_view identifier) {
  std::string out = "\"";
  for (const char c : identifier) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

// How one table is copied: its columns, and which of them hold ids that move into a shard's range.
struct TablePlan {
  std::string name;
  std::vector<std::string> columns;
  std::vector<bool> shifted;  // the integer primary key, or a reference to one
};

// The single INTEGER PRIMARY KEY column of a table, if it has one.
std::optional<std::string> integer_key(Connection& connection, const std::string& table) {
  Statement info(connection, "SELECT name, type, pk FROM pragma_table_info(?1)");
  info.bind(1, table);
  std::optional<std::string> key;
  int keys = 0;
  while (info.step()) {
    if (info.integer(2) == 0) continue;
    ++keys;
    if (upper(info.text(1)) == "INTEGER") key = info.text(0);
  }
  return keys == 1 ? key : std::nullopt;
}

bool excluded_from_copy(const std::string& name) { return name == "shard" || name == "merged_shards"; }

std::vector<TablePlan> plan_tables(Connection& connection) {
  std::vector<TablePlan> plans;
  for (const std::string& table : merged_tables(connection)) {
    TablePlan plan;
    plan.name = table;
    Statement columns(connection, "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
    columns.bind(1, table);
    while (columns.step()) plan.columns.push_back(columns.text(0));
    plan.shifted.assign(plan.columns.size(), false);
    auto mark = [&](const std::string& column) {
      const auto it = std::find(plan.columns.begin(), plan.columns.end(), column);
      if (it != plan.columns.end()) plan.shifted[static_cast<std::size_t>(it - plan.columns.begin())] = true;
    };
    if (const auto key = integer_key(connection, table)) mark(*key);
    Statement refs(connection, "SELECT \"table\", \"from\", \"to\" FROM pragma_foreign_key_list(?1)");
    refs.bind(1, table);
    while (refs.step()) {
      const auto parent_key = integer_key(connection, refs.text(0));
      if (parent_key && (refs.is_null(2) || refs.text(2) == *parent_key)) mark(refs.text(1));
    }
    if (std::find(plan.shifted.begin(), plan.shifted.end(), true) == plan.shifted.end())
      throw MergeError("merge: table '" + table +
                       "' has neither an integer key nor a reference to one, so its rows "
                       "cannot be told apart by shard; give it one (db/merge.hpp)");
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::string now_utc() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

// One shard file, checked.
struct ShardFile {
  fs::path file;
  ShardInfo info;
  std::string signature;  // changes whenever the shard is re-run
  std::string host;
  std::int64_t clips = 0;
  std::int64_t failures = 0;
};

std::int64_t count_rows(Connection& connection, const std::string& table) {
  Statement stmt(connection, "SELECT count(*) FROM " + sql_name(table));
  return stmt.step() ? stmt.int64(0) : 0;
}

ShardFile check_shard(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw MergeError(file.string() + ": no such shard file");
  ShardFile shard;
  shard.file = file;
  try {
    Connection connection(file, Connection::Mode::ReadOnly);
    configure(connection, false);
    {
      Statement check(connection, "PRAGMA quick_check");
      const std::string verdict = check.step() ? check.text(0) : "no answer";
      if (verdict != "ok")
        throw MergeError(file.string() + ": the shard is corrupt (" + verdict + "); re-run its index");
    }
    const int version = schema_version(connection);
    if (version != latest_schema_version())
      throw MergeError(file.string() + ": index schema version " + std::to_string(version) +
                       ", this mocapkf merges version " + std::to_string(latest_schema_version()) +
                       (version == 0 ? " (not a mocapkf index?)" : ""));
    const auto info = read_shard_info(connection);
    if (!info) throw MergeError(file.string() + ": not a shard index (made without 'index --shard I/N')");
    shard.info = *info;
    Statement last(
        connection,
        "SELECT r.id, r.started_at, coalesce(r.finished_at, ''), s.host, s.complete, s.shard_index, s.shard_count "
        "FROM runs r JOIN shard_runs s ON s.run_id = r.id ORDER BY r.id DESC LIMIT 1");
    if (!last.step()) throw MergeError(file.string() + ": shard " + std::to_string(info->index) + " has no run");
    if (last.integer(4) == 0)
      throw MergeError(file.string() + ": the last run of shard " + std::to_string(info->index) + "/" +
                       std::to_string(info->count) + " did not complete (killed or interrupted); re-run that shard");
    shard.host = last.text(3);
    shard.clips = count_rows(connection, "clips");
    shard.failures = count_rows(connection, "failures");
    shard.signature = "run " + std::to_string(last.int64(0)) + " " + last.text(1) + " " + last.text(2) + ", " +
                      std::to_string(shard.clips) + " clips, " + std::to_string(shard.failures) + " failures";
  } catch (const MergeError&) {
    throw;
  } catch (const DbError& e) {
    throw MergeError("shard " + file.string() + " is corrupt or not a mocapkf index (" + e.what() + ")");
  }
  return shard;
}

// Checks that the shards are exactly 0..N-1 of one N, made with one set of parameters and one
// tool version. Returns them by shard index.
std::vector<ShardFile> check_shards(const std::vector<fs::path>& files) {
  if (files.empty()) throw MergeError("merge: no shard files given");
  std::vector<ShardFile> shards;
  shards.reserve(files.size());
  for (const fs::path& f : files) shards.push_back(check_shard(f));
  const ShardFile& first = shards.front();
  std::map<std::uint32_t, const ShardFile*> by_index;
  for (const ShardFile& s : shards) {
    if (s.info.count != first.info.count)
      throw MergeError("merge: " + s.file.string() + " is a shard of " + std::to_string(s.info.count) + ", but " +
                       first.file.string() + " is a shard of " + std::to_string(first.info.count));
    if (s.info.params_key != first.info.params_key)
      throw MergeError("merge: " + s.file.string() + " was indexed with other analysis parameters than " +
                       first.file.string() + " (" + s.info.params_key + " vs " + first.info.params_key + ")");
    if (s.info.tool_version != first.info.tool_version)
      throw MergeError("merge: " + s.file.string() + " was indexed by mocapkf " + s.info.tool_version + ", " +
                       first.file.string() + " by " + first.info.tool_version + "; re-run the older shards");
    const auto [it, fresh] = by_index.emplace(s.info.index, &s);
    if (!fresh)
      throw MergeError("merge: shard " + std::to_string(s.info.index) + "/" + std::to_string(s.info.count) +
                       " given twice: " + it->second->file.string() + " and " + s.file.string());
  }
  if (by_index.size() != first.info.count) {
    std::string missing;
    int listed = 0;
    for (std::uint32_t i = 0; i < first.info.count && listed < 10; ++i)
      if (!by_index.count(i)) missing += (listed++ ? ", " : "") + std::to_string(i);
    const std::size_t absent = first.info.count - by_index.size();
    throw MergeError("merge: " + std::to_string(absent) + " of " + std::to_string(first.info.count) +
                     " shards missing: " + missing + (absent > 10 ? ", ..." : ""));
  }
  std::sort(shards.begin(), shards.end(),
            [](const ShardFile& a, const ShardFile& b) { return a.info.index < b.info.index; });
  return shards;
}

struct StmtDeleter {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using RawStatement = std::unique_ptr<sqlite3_stmt, StmtDeleter>;

RawStatement prepare(Connection& connection, const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(connection.handle(), sql.c_str(), static_cast<int>(sql.size()), &stmt, nullptr) != SQLITE_OK)
    connection.fail("cannot prepare '" + sql.substr(0, 60) + "'");
  return RawStatement(stmt);
}

constexpr std::int64_t kIdsPerShard = std::int64_t{1} << kShardIdShift;

void delete_shard_rows(Connection& out, const std::vector<TablePlan>& plans, std::uint32_t index) {
  const std::string lo = std::to_string(static_cast<std::int64_t>(index) * kIdsPerShard);
  const std::string hi = std::to_string(static_cast<std::int64_t>(index) * kIdsPerShard + kIdsPerShard - 1);
  for (const TablePlan& plan : plans) {
    std::string where;
    for (std::size_t c = 0; c < plan.columns.size(); ++c)
      if (plan.shifted[c])
        where += (where.empty() ? "" : " OR ") + sql_name(plan.columns[c]) + " BETWEEN " + lo + " AND " + hi;
    out.exec("DELETE FROM " + sql_name(plan.name) + " WHERE " + where);
  }
}

void copy_shard_rows(Connection& out, const std::vector<TablePlan>& plans, const ShardFile& shard) {
  Connection in(shard.file, Connection::Mode::ReadOnly);
  configure(in, false);
  const std::int64_t offset = static_cast<std::int64_t>(shard.info.index) * kIdsPerShard;
  for (const TablePlan& plan : plans) {
    std::string columns;
    std::string values;
    for (std::size_t c = 0; c < plan.columns.size(); ++c) {
      columns += (c ? ", " : "") + sql_name(plan.columns[c]);
      values += (c ? ", ?" : "?");
    }
    RawStatement select;
    try {
      select = prepare(in, "SELECT " + columns + " FROM " + sql_name(plan.name));
    } catch (const DbError& e) {
      throw MergeError(shard.file.string() + ": lacks table '" + plan.name + "' or one of its columns (" + e.what() +
                       ")");
    }
    RawStatement insert =
        prepare(out, "INSERT INTO " + sql_name(plan.name) + " (" + columns + ") VALUES (" + values + ")");
    int rc = SQLITE_ROW;
    while ((rc = sqlite3_step(select.get())) == SQLITE_ROW) {
      for (std::size_t c = 0; c < plan.columns.size(); ++c) {
        const int column = static_cast<int>(c);
        if (plan.shifted[c] && sqlite3_column_type(select.get(), column) == SQLITE_INTEGER) {
          const std::int64_t id = sqlite3_column_int64(select.get(), column);
          if (id < 0 || id >= kIdsPerShard)
            throw MergeError(shard.file.string() + ": " + plan.name + "." + plan.columns[c] + " = " +
                             std::to_string(id) + " is outside 0..2^" + std::to_string(kShardIdShift) +
                             "-1; a merge cannot place it");
          sqlite3_bind_int64(insert.get(), column + 1, id + offset);
        } else {
          sqlite3_bind_value(insert.get(), column + 1, sqlite3_column_value(select.get(), column));
        }
      }
      if (sqlite3_step(insert.get()) != SQLITE_DONE)
        throw MergeError(shard.file.string() + ": copying " + plan.name + " into " + out.path().string() + ": " +
                         sqlite3_errmsg(out.handle()) +
                         (sqlite3_extended_errcode(out.handle()) == SQLITE_CONSTRAINT_UNIQUE ||
                                  sqlite3_extended_errcode(out.handle()) == SQLITE_CONSTRAINT_PRIMARYKEY
                              ? " (the same file is in two shards: was the library changed between shard runs? "
                                "re-run the shards, then merge)"
                              : ""));
      sqlite3_reset(insert.get());
      sqlite3_clear_bindings(insert.get());
    }
    if (rc != SQLITE_DONE) in.fail("reading " + plan.name);
  }
}

void remove_database(const fs::path& file) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(fs::path(file.string() + suffix), ec);
}

}  // namespace

std::vector<std::string> merged_tables(Connection& connection) {
  std::vector<std::string> tables;
  std::vector<std::string> virtual_tables;
  Statement stmt(connection, "SELECT name, coalesce(sql, '') FROM sqlite_master WHERE type = 'table' ORDER BY name");
  std::vector<std::pair<std::string, std::string>> all;
  while (stmt.step()) all.emplace_back(stmt.text(0), stmt.text(1));
  for (const auto& [name, sql] : all)
    if (upper(sql.substr(0, 20)).rfind("CREATE VIRTUAL TABLE", 0) == 0) virtual_tables.push_back(name);
  for (const auto& [name, sql] : all) {
    if (name.rfind("sqlite_", 0) == 0 || excluded_from_copy(name)) continue;
    // A virtual table (the FTS index) and its shadow tables are rebuilt by triggers, not copied.
    const bool is_virtual = std::any_of(virtual_tables.begin(), virtual_tables.end(),
                                        [&](const std::string& v) { return name == v || name.rfind(v + "_", 0) == 0; });
    if (!is_virtual) tables.push_back(name);
  }
  return tables;
}

MergeReport merge_shards(const fs::path& out, const std::vector<fs::path>& files) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ShardFile> shards = check_shards(files);
  const std::uint32_t count = shards.front().info.count;
  for (const ShardFile& s : shards) {
    std::error_code ec;
    if (fs::equivalent(s.file, out, ec))
      throw MergeError("merge: " + out.string() + " is one of the shards; merge into another file");
  }

  const IndexFileState before = inspect_index_file(out);
  if (before.shard) throw MergeError(out.string() + ": is a shard index; merge into a new file");
  if (before.has_rows && !before.merged)
    throw MergeError(out.string() + ": holds an index not made by 'mocapkf merge'; merge into a new file");

  MergeReport report;
  report.count = count;
  try {
    Connection connection(out, Connection::Mode::ReadWriteCreate);
    configure(connection, true);
    migrate(connection);
    Transaction transaction(connection);
    {
      // Rows arrive table by table, children possibly before parents: check references at COMMIT.
      connection.exec("PRAGMA defer_foreign_keys = ON");
      std::map<std::uint32_t, std::string> merged_signature;
      {
        Statement previous(connection, "SELECT shard_index, shard_count, params_key, signature FROM merged_shards");
        while (previous.step()) {
          if (static_cast<std::uint32_t>(previous.int64(1)) != count ||
              previous.text(2) != shards.front().info.params_key)
            throw MergeError(out.string() + ": was merged from " + std::to_string(previous.int64(1)) +
                             " shards or with other parameters; merge into a new file");
          merged_signature[static_cast<std::uint32_t>(previous.int64(0))] = previous.text(3);
        }
      }
      const std::vector<TablePlan> plans = plan_tables(connection);
      Statement record(
          connection,
          "INSERT OR REPLACE INTO merged_shards(shard_index, shard_count, params_key, tool_version, host, source, "
          "signature, merged_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
      const std::string now = now_utc();
      // Every changed shard's old rows go before any new ones come: a file may have moved
      // between two changed shards.
      std::vector<const ShardFile*> changed;
      for (const ShardFile& s : shards) {
        const auto known = merged_signature.find(s.info.index);
        if (known == merged_signature.end() || known->second != s.signature) changed.push_back(&s);
      }
      for (const ShardFile* s : changed) delete_shard_rows(connection, plans, s->info.index);
      for (const ShardFile* s : changed) {
        copy_shard_rows(connection, plans, *s);
        record.bind(1, static_cast<std::int64_t>(s->info.index)).bind(2, static_cast<std::int64_t>(count));
        record.bind(3, s->info.params_key).bind(4, s->info.tool_version).bind(5, s->host);
        record.bind(6, fs::absolute(s->file).lexically_normal().string()).bind(7, s->signature).bind(8, now).run();
      }
      for (const ShardFile& s : shards) {
        const bool copied = std::find(changed.begin(), changed.end(), &s) != changed.end();
        report.shards.push_back(MergedShard{s.file, s.info.index, copied, s.clips, s.failures, s.host});
      }
      report.clips = count_rows(connection, "clips");
      report.failures = count_rows(connection, "failures");
    }
    transaction.commit();
  } catch (...) {
    if (!before.exists) remove_database(out);
    throw;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace mocapkf::db
