#include "db/sqlite.hpp"

#include <cmath>
#include <utility>

#include <sqlite3.h>

namespace mocapkf::db {

namespace {

std::string excerpt(std::string_view sql) {
  constexpr std::size_t kMax = 60;
  std::string out(sql.substr(0, kMax));
  for (char& c : out)
    if (c == '\n') c = ' ';
  if (sql.size() > kMax) out += "...";
  return out;
}

// `path` as an SQLite URI filename: '%', '?' and '#' (and anything outside printable ASCII)
// percent-encoded so that the query string is ours.
std::string file_uri(const std::filesystem::path& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "file:";
  for (const char ch : std::filesystem::absolute(path).string()) {
    const auto c = static_cast<unsigned char>(ch);
    if (c <= ' ' || c >= 0x7F || c == '%' || c == '?' || c == '#') {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    } else {
      out += ch;
    }
  }
  return out;
}

sqlite3* open_or_throw(const std::filesystem::path& path, const char* filename, int flags) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(filename, &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    throw DbError(path.string() + ": cannot open the index database: " + message);
  }
  sqlite3_extended_result_codes(db, 1);
  return db;
}

// True when reading fails only because SQLite cannot create the WAL's shared-memory file next to
// the database (a read-only folder): the first read of a WAL database needs `<db>-shm`.
bool cannot_open_wal_index(sqlite3* db) {
  const int rc = sqlite3_exec(db, "SELECT 1 FROM sqlite_schema LIMIT 1", nullptr, nullptr, nullptr);
  const int primary = sqlite3_extended_errcode(db) & 0xFF;
  return rc != SQLITE_OK && (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN);
}

// A file that is not SQLite at all (a .bvh given as --db): say what it is, not which statement noticed.
DbError not_an_index(const std::filesystem::path& path) {
  return DbError(path.string() + ": not a mocapkf index (not an SQLite database; build one with 'mocapkf index')");
}

}  // namespace

// ---- Connection -----------------------------------------------------------------------------

Connection::Connection(const std::filesystem::path& path, Mode mode) : path_(path) {
  if (mode == Mode::ReadWriteCreate) {
    db_ = open_or_throw(path, path.c_str(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    return;
  }
  db_ = open_or_throw(path, path.c_str(), SQLITE_OPEN_READONLY);
  if (!cannot_open_wal_index(db_)) return;
  sqlite3_close(db_);
  db_ = nullptr;
  // A WAL index in a folder we cannot write. Without a `-wal` file every commit is in the
  // database file itself (the last writer checkpointed and removed it on close), so it can be
  // read as immutable: no -shm, no locks. With one, a writer is running or was killed, and its
  // commits are only in the log, which a reader can neither replay nor ignore.
  for (const char* log : {"-wal", "-journal"}) {
    std::error_code ec;
    const std::filesystem::path file = path.string() + log;
    if (std::filesystem::exists(file, ec))
      throw DbError(path.string() + ": cannot read the index: its folder is not writable and it has a log (" +
                    file.filename().string() +
                    ") from a run that is still going or was killed; let it finish, or run "
                    "'mocapkf index' once as a user who can write there");
  }
  // Immutable takes no locks: a writer that starts meanwhile is not seen (docs/reliability.md).
  db_ = open_or_throw(path, (file_uri(path) + "?immutable=1").c_str(), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
}

Connection::~Connection() {
  // Statements are owned by their users and finalised before this; close_v2 tolerates stragglers.
  sqlite3_close_v2(db_);
}

void Connection::exec(std::string_view sql) {
  const std::string statement(sql);
  if (sqlite3_exec(db_, statement.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) fail("'" + excerpt(sql) + "'");
}

std::int64_t Connection::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }

int Connection::changes() const { return sqlite3_changes(db_); }

bool Connection::in_transaction() const { return sqlite3_get_autocommit(db_) == 0; }

void Connection::fail(std::string_view what) const {
  if ((sqlite3_extended_errcode(db_) & 0xFF) == SQLITE_NOTADB) throw not_an_index(path_);
  throw DbError(path_.string() + ": " + std::string(what) + ": " + sqlite3_errmsg(db_));
}

// ---- Statement ------------------------------------------------------------------------------

Statement::Statement(Connection& connection, std::string_view sql) : connection_(&connection), sql_(excerpt(sql)) {
  if (sqlite3_prepare_v3(connection.handle(), sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT,
                         &stmt_, nullptr) != SQLITE_OK)
    connection.fail("cannot prepare '" + sql_ + "'");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : connection_(other.connection_), stmt_(std::exchange(other.stmt_, nullptr)), sql_(std::move(other.sql_)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    connection_ = other.connection_;
    stmt_ = std::exchange(other.stmt_, nullptr);
    sql_ = std::move(other.sql_);
  }
  return *this;
}

void Statement::fail(std::string_view what) const { connection_->fail(std::string(what) + " '" + sql_ + "'"); }

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) fail("cannot bind to");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  if (!std::isfinite(value)) return bind_null(index);
  if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK) fail("cannot bind to");
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  if (sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8) != SQLITE_OK)
    fail("cannot bind to");
  return *this;
}

Statement& Statement::bind_blob(int index, std::string_view bytes) {
  // A non-null pointer even for no bytes: sqlite3_bind_blob64 binds NULL for a null pointer.
  static const char kNone = 0;
  if (sqlite3_bind_blob64(stmt_, index, bytes.empty() ? &kNone : bytes.data(), bytes.size(), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    fail("cannot bind to");
  return *this;
}

Statement& Statement::bind_null(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) fail("cannot bind to");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // Rewind before throwing so the statement is usable again and holds no locks.
  const bool not_a_database = (sqlite3_extended_errcode(connection_->handle()) & 0xFF) == SQLITE_NOTADB;
  std::string message = std::string("cannot run '") + sql_ + "': " + sqlite3_errmsg(connection_->handle());
  sqlite3_reset(stmt_);
  if (not_a_database) throw not_an_index(connection_->path());
  throw DbError(connection_->path().string() + ": " + message);
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }

std::int64_t Statement::int64(int column) const { return sqlite3_column_int64(stmt_, column); }

double Statement::real(int column) const {
  return is_null(column) ? std::nan("") : sqlite3_column_double(stmt_, column);
}

std::optional<double> Statement::optional_real(int column) const {
  if (is_null(column)) return std::nullopt;
  return sqlite3_column_double(stmt_, column);
}

int Statement::columns() const { return sqlite3_column_count(stmt_); }

std::string Statement::text(int column) const {
  const auto* data = sqlite3_column_text(stmt_, column);
  if (data == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(data),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

std::string Statement::blob(int column) const {
  const void* data = sqlite3_column_blob(stmt_, column);
  if (data == nullptr) return {};
  return std::string(static_cast<const char*>(data), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

bool Statement::is_blob(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_BLOB; }

}  // namespace mocapkf::db
