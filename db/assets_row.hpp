#pragma once
// A clip_assets row (analysis::ClipAssets) as the index stores it: the poses, curve and frame
// lists packed as BLOBs (analysis/assets.hpp, analysis/pack.hpp; the poses then zstd), the
// parents as a JSON array. Rows written before
// schema 6 hold base64 and JSON text instead; reading accepts both, so migration 6 and readers of
// an index not yet migrated share one decoder.
#include <cstdint>
#include <filesystem>

#include "analysis/assets.hpp"
#include "db/sqlite.hpp"

namespace mocapkf::db {

// Binds every column of kClipAssets in insert_sql(kClipAssets)'s statement `insert`.
void bind_assets(Statement& insert, std::int64_t clip_id, const analysis::ClipAssets& assets);

// The row `select` is on (select_list(kClipAssets), from column 0). Throws DbError naming `db`,
// the clip and the column for a malformed value or sizes that do not agree.
analysis::ClipAssets read_assets(const Statement& select, const std::filesystem::path& db);

}  // namespace mocapkf::db
