#include "text/int_array_json.hpp"

#include <charconv>

namespace mocapkf::text {

void write_int_array_json(std::string& out, const std::vector<int>& values) {
  out.clear();
  out.push_back('[');
  char buffer[16];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out.push_back(',');
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, values[i]);
    out.append(buffer, end);
  }
  out.push_back(']');
}

}  // namespace mocapkf::text
