#pragma once
// An RAII transaction: BEGIN on construction, ROLLBACK on destruction unless committed. The
// rollback never throws and never replaces the error that caused it: after SQLITE_FULL, SQLITE_IOERR
// and a few others SQLite has already rolled back by itself, and a second ROLLBACK would fail
// with "cannot rollback - no transaction is active", hiding the real cause.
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

// Rolls back the connection's open transaction, if SQLite has not already done so; errors are
// ignored (the caller is reporting the error that made it roll back).
void rollback_quietly(Connection& connection) noexcept;

}  // namespace mocapkf::db
