#include "text/count_noun.hpp"

namespace mocapkf::text {

std::string count_noun(long long n, std::string_view noun) {
  std::string out = std::to_string(n) + " ";
  out += noun;
  if (n != 1) out += 's';
  return out;
}

}  // namespace mocapkf::text
