#pragma once
// The clip a command's CLIP argument names in the index (show, export, plot), and where its
// file lives. One place for the answer to "which clip?" and for the messages when there is none.
#include <filesystem>
#include <optional>
#include <string>

#include "db/queries.hpp"

namespace mocapkf::cli {

// The one clip CLIP names (db::IndexReader::find_clips: a path as typed, a relative path, a
// tail or a trial). Otherwise prints why on stderr, as "mocapkf COMMAND: ...": no match (or the
// recorded failure of the file), or the list of clips an ambiguous CLIP matches; returns nullopt.
std::optional<db::ClipDetail> find_one_clip(db::IndexReader& reader, const std::string& clip, const std::string& db,
                                            const std::string& command);

// The library folder a clip's path is relative to: `root` when given, else the folder its run
// indexed; empty when the index does not record it.
std::filesystem::path library_root(db::IndexReader& reader, const db::ClipDetail& clip,
                                   const std::optional<std::string>& root);

}  // namespace mocapkf::cli
