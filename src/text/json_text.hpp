#pragma once
// The one way a JSON value becomes text, wherever a name from the user's disk can reach it.
// File and joint names are bytes and may be invalid UTF-8; nlohmann's plain dump() throws
// type_error 316 on such a string, which failed a whole `query --json` or `browse` over one bad
// name. Here each invalid byte becomes U+FFFD instead: the output is always valid JSON, and
// valid UTF-8 (every other name) is kept byte for byte.
#include <string>

#include <nlohmann/json.hpp>

namespace mocapkf::text {

// `value.dump(indent)` with invalid UTF-8 replaced by U+FFFD instead of throwing.
std::string json_text(const nlohmann::json& value, int indent = -1);
std::string json_text(const nlohmann::ordered_json& value, int indent = -1);

}  // namespace mocapkf::text
