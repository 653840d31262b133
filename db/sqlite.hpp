#pragma once
// A thin RAII layer over the SQLite C API: one connection, prepared statements, errors that name
// the database file and the statement that failed. Used by the index writer and reader only.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace mocapkf::db {

// Every failure of the index: the message names the database file and what went wrong.
class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Connection;

// A prepared statement, reset and rebound for every use. Columns and parameters are 0-based
// for columns (as SQLite) and 1-based for parameters (as SQLite).
class Statement {
 public:
  Statement(Connection& connection, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);  // NaN and infinities are stored as NULL
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, const std::string& value) { return bind(index, std::string_view(value)); }
  Statement& bind_null(int index);
  Statement& bind_blob(int index, std::string_view bytes);  // a BLOB (an empty one is not NULL)
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }

  // Steps once: true while a row is available. Throws DbError on failure.
  bool step();
  // Runs a statement that returns no rows (or ignores them), then resets it.
  void run();
  // Clears bindings and rewinds, ready for the next use.
  void reset();

  bool is_null(int column) const;
  std::int64_t int64(int column) const;
  int integer(int column) const { return static_cast<int>(int64(column)); }
  double real(int column) const;       // NULL → NaN
  std::string text(int column) const;  // NULL → ""
  std::string blob(int column) const;  // the bytes of any value; NULL → ""
  bool is_blob(int column) const;
  int columns() const;  // columns in the result
  std::optional<double> optional_real(int column) const;

 private:
  [[noreturn]] void fail(std::string_view what) const;

  Connection* connection_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;  // for error messages
};

class Connection {
 public:
  enum class Mode { ReadWriteCreate, ReadOnly };
  // ReadOnly never creates or writes a file: a missing database is a DbError naming the path.
  // A WAL database in a folder we cannot write (where SQLite cannot create `<db>-shm`) is read
  // as immutable when it has no `-wal` file, and is a DbError saying why when it has one.
  Connection(const std::filesystem::path& path, Mode mode);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Runs one or more statements without results (schema, pragmas, BEGIN/COMMIT).
  void exec(std::string_view sql);
  std::int64_t last_insert_rowid() const;
  int changes() const;  // rows changed by the last statement
  bool in_transaction() const;

  const std::filesystem::path& path() const { return path_; }
  sqlite3* handle() const { return db_; }
  // A DbError whose message names the file, `what` and SQLite's own message.
  [[noreturn]] void fail(std::string_view what) const;

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

}  // namespace mocapkf::db
