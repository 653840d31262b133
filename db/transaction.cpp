#include "db/transaction.hpp"

#include <sqlite3.h>

#include <stdexcept>
#include <utility>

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

namespace {

bool is_identifier(const std::string& name) {
  if (name.empty() || (name[0] >= '0' && name[0] <= '9')) return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

}  // namespace

Savepoint::Savepoint(Connection& connection, std::string name) : connection_(connection), name_(std::move(name)) {
  if (!is_identifier(name_)) throw std::invalid_argument("savepoint name '" + name_ + "' is not a plain identifier");
  connection_.exec("SAVEPOINT " + name_);
}

Savepoint::~Savepoint() {
  // Not in a transaction: SQLite has rolled it all back already, savepoint included.
  if (!open_ || !connection_.in_transaction()) return;
  const std::string undo = "ROLLBACK TO " + name_ + "; RELEASE " + name_;
  if (sqlite3_exec(connection_.handle(), undo.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
    rollback_quietly(connection_);
}

void Savepoint::release() {
  connection_.exec("RELEASE " + name_);
  open_ = false;
}

void rollback_quietly(Connection& connection) noexcept {
  if (connection.in_transaction()) sqlite3_exec(connection.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

}  // namespace mocapkf::db
