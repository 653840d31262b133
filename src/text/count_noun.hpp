#pragma once
// "1 clip", "2 clips": a count with its noun, for every message and page that states one.
#include <string>
#include <string_view>

namespace mocapkf::text {

// `n` and `noun`, plus "s" unless n is 1 (regular plurals only: clip, file, failure, shard...).
std::string count_noun(long long n, std::string_view noun);

}  // namespace mocapkf::text
