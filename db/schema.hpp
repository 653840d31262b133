#pragma once
// The index schema, built by numbered migrations tracked in PRAGMA user_version: migration N
// takes a version N−1 database to version N. A database is never downgraded.
#include "db/sqlite.hpp"

namespace mocapkf::db {

// The version this build's migrations produce.
int latest_schema_version();

// The database's PRAGMA user_version (0 for a new or foreign file).
int schema_version(Connection& connection);

// Applies every missing migration, each in its own transaction; a no-op on an up-to-date index.
// Throws DbError for a database newer than this build.
void migrate(Connection& connection);

// The connection settings every mocapkf connection uses: WAL, synchronous=NORMAL, foreign keys,
// and a busy timeout so a reader waits for a checkpointing writer instead of failing.
void configure(Connection& connection, bool writer);

}  // namespace mocapkf::db
