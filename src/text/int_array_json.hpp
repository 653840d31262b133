#pragma once
// A list of ints as a compact JSON array ("[0,17,42]"), the form the index keeps frame lists in.
#include <string>
#include <vector>

namespace mocapkf::text {

// Replaces `out` with the array (a reused buffer keeps its capacity).
void write_int_array_json(std::string& out, const std::vector<int>& values);

}  // namespace mocapkf::text
