#include "db/shards.hpp"

#include <system_error>

#include <unistd.h>

#include "db/columns.hpp"
#include "db/schema.hpp"

namespace mocapkf::db {

namespace fs = std::filesystem;

namespace {

bool has_table(Connection& connection, std::string_view name) {
  Statement stmt(connection, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1");
  stmt.bind(1, name);
  return stmt.step();
}

bool table_has_rows(Connection& connection, std::string_view table) {
  if (!has_table(connection, table)) return false;
  Statement stmt(connection, "SELECT EXISTS (SELECT 1 FROM " + std::string(table) + ")");
  return stmt.step() && stmt.integer(0) != 0;
}

}  // namespace

std::optional<ShardInfo> read_shard_info(Connection& connection) {
  if (!has_table(connection, "shard")) return std::nullopt;
  Statement stmt(connection, "SELECT " + select_list(kShard) + " FROM shard WHERE id = 1");
  if (!stmt.step()) return std::nullopt;
  ShardInfo info;
  info.index = static_cast<std::uint32_t>(stmt.int64(kShard["shard_index"]));
  info.count = static_cast<std::uint32_t>(stmt.int64(kShard["shard_count"]));
  info.params_key = stmt.text(kShard["params_key"]);
  info.tool_version = stmt.text(kShard["tool_version"]);
  return info;
}

IndexFileState inspect_index_file(const fs::path& path) {
  IndexFileState state;
  std::error_code ec;
  state.exists = fs::exists(path, ec);
  if (!state.exists) return state;
  Connection connection(path, Connection::Mode::ReadOnly);
  configure(connection, false);
  state.has_rows = table_has_rows(connection, "clips") || table_has_rows(connection, "failures") ||
                   table_has_rows(connection, "runs");
  state.shard = read_shard_info(connection);
  state.merged = table_has_rows(connection, "merged_shards");  // every index has the table (migration 5)
  return state;
}

std::optional<std::string> index_target_problem(const fs::path& path, const IndexFileState& state,
                                                const std::optional<ShardInfo>& wanted) {
  const std::string name = path.string();
  if (state.merged)
    return name + " is a merged index (mocapkf merge); index shards into their own files and merge again";
  if (!wanted) {
    if (state.shard)
      return name + " is shard " + std::to_string(state.shard->index) + "/" + std::to_string(state.shard->count) +
             "; pass --shard " + std::to_string(state.shard->index) + "/" + std::to_string(state.shard->count) +
             ", or merge the shards with mocapkf merge";
    return std::nullopt;
  }
  const std::string as = std::to_string(wanted->index) + "/" + std::to_string(wanted->count);
  if (!state.shard) {
    if (state.has_rows) return name + " is an index made without --shard; give shard " + as + " its own --db file";
    return std::nullopt;
  }
  const std::string is = std::to_string(state.shard->index) + "/" + std::to_string(state.shard->count);
  if (state.shard->count != wanted->count || state.shard->index != wanted->index)
    return name + " is shard " + is + ", not " + as + "; each shard needs its own file, and a new N new files";
  if (state.shard->params_key != wanted->params_key)
    return name + " (shard " + is + ") was indexed with other analysis parameters (" + state.shard->params_key +
           "); every shard must use the same ones, or start new files";
  return std::nullopt;
}

void record_shard(const fs::path& path, const ShardInfo& info) {
  Connection connection(path, Connection::Mode::ReadWriteCreate);
  configure(connection, true);
  Statement shard(
      connection,
      "INSERT INTO shard(id, shard_index, shard_count, params_key, tool_version) VALUES (1, ?1, ?2, ?3, ?4) "
      "ON CONFLICT(id) DO UPDATE SET shard_index = excluded.shard_index, shard_count = excluded.shard_count, "
      "params_key = excluded.params_key, tool_version = excluded.tool_version");
  shard.bind(1, static_cast<std::int64_t>(info.index)).bind(2, static_cast<std::int64_t>(info.count));
  shard.bind(3, info.params_key).bind(4, info.tool_version).run();
}

void begin_shard_run(const fs::path& path, const ShardInfo& info, std::int64_t run_id, const std::string& host) {
  Connection connection(path, Connection::Mode::ReadWriteCreate);
  configure(connection, true);
  Statement run(connection, "INSERT INTO shard_runs(run_id, shard_index, shard_count, host) VALUES (?1, ?2, ?3, ?4)");
  run.bind(1, run_id).bind(2, static_cast<std::int64_t>(info.index)).bind(3, static_cast<std::int64_t>(info.count));
  run.bind(4, host).run();
}

void complete_shard_run(const fs::path& path, std::int64_t run_id) {
  Connection connection(path, Connection::Mode::ReadWriteCreate);
  configure(connection, true);
  Statement stmt(connection, "UPDATE shard_runs SET complete = 1 WHERE run_id = ?1");
  stmt.bind(1, run_id).run();
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

}  // namespace mocapkf::db
