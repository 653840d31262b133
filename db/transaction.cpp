#include "db/transaction.hpp"

#include <sqlite3.h>

namespace mocapkf::db {

Transaction::Transaction(Connection& connection, Kind kind) : connection_(connection) {
  connection_.exec(kind == Kind::Immediate ? "BEGIN IMMEDIATE" : "BEGIN");
}

Transaction::~Transaction() {
  if (open_) rollback_quietly(connection_);
}

void Transaction::commit() {
  connection_.exec("COMMIT");
  open_ = false;
}

void rollback_quietly(Connection& connection) noexcept {
  if (connection.in_transaction()) sqlite3_exec(connection.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

}  // namespace mocapkf::db
