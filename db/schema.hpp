#pragma once
// The index schema, built by numbered migrations tracked in PRAGMA user_version: migration N
// takes a version N−1 database to version N. A database is never downgraded.
#include "db/sqlite.hpp"

namespace mocapkf::db {

// The version this build's migrations produce.
int latest_schema_version();
// The oldest version IndexReader reads as it is: the later migrations add nothing it reads, so an
// index a previous build wrote opens without being upgraded first.
int oldest_readable_schema_version();

// The database's PRAGMA user_version (0 for a new or foreign file).
int schema_version(Connection& connection);

// Applies every missing migration up to `target` (default: the latest), each in its own
// transaction; a no-op on an up-to-date index. Throws DbError for a database newer than this
// build. A lower target makes an index as an older build wrote it (the upgrade tests do).
void migrate(Connection& connection, int target = latest_schema_version());

// The connection settings every mocapkf connection uses: WAL, synchronous=NORMAL, foreign keys,
// and a busy timeout so a reader waits for a checkpointing writer instead of failing.
void configure(Connection& connection, bool writer);

}  // namespace mocapkf::db
