#pragma once
// An RAII transaction: BEGIN on construction, ROLLBACK on destruction unless committed. The
// rollback never throws and never replaces the error that caused it: after SQLITE_FULL, SQLITE_IOERR
// and a few others SQLite has already rolled back by itself, and a second ROLLBACK would fail
// with "cannot rollback - no transaction is active", hiding the real cause. Savepoint is the
// same for a part of a transaction. Write transactions through these two, never with a bare
// exec("ROLLBACK") in a catch block.
#include <string>

#include "db/sqlite.hpp"

namespace mocapkf::db {

class Transaction {
 public:
  enum class Kind { Deferred, Immediate };  // Immediate takes the write lock at BEGIN
  explicit Transaction(Connection& connection, Kind kind = Kind::Immediate);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  // COMMIT; throws DbError (and the destructor then rolls back what is left).
  void commit();

 private:
  Connection& connection_;
  bool open_ = true;
};

// An RAII savepoint, SQLiteCpp's Savepoint as the model: SAVEPOINT on construction; release()
// keeps what was done since (RELEASE); the destructor of one not released undoes it (ROLLBACK TO,
// then RELEASE) and never throws. When SQLite has already rolled back the whole transaction
// (after SQLITE_FULL, SQLITE_IOERR, ...) there is no savepoint left to roll back to, so it does
// nothing; when the undo itself fails it rolls back the whole transaction. Either way the error
// that unwound the caller is the one the caller sees.
class Savepoint {
 public:
  // `name`: letters, digits and '_' (throws std::invalid_argument otherwise).
  Savepoint(Connection& connection, std::string name);
  ~Savepoint();
  Savepoint(const Savepoint&) = delete;
  Savepoint& operator=(const Savepoint&) = delete;

  // RELEASE; throws DbError (and the destructor then undoes what is left).
  void release();

 private:
  Connection& connection_;
  std::string name_;
  bool open_ = true;
};

// Rolls back the connection's open transaction, if SQLite has not already done so; errors are
// ignored (the caller is reporting the error that made it roll back).
void rollback_quietly(Connection& connection) noexcept;

}  // namespace mocapkf::db
