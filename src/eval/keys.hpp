#pragma once
// The rules every key-frame list given to eval must follow.
#include <vector>

namespace mocapkf::eval {

// Throws std::invalid_argument unless `keys` is sorted, unique, starts at 0 and ends at
// frames − 1; the message names the first offending entry.
void check_keys(const std::vector<int>& keys, int frames);

}  // namespace mocapkf::eval
