#include "text/shell_quote.hpp"

namespace mocapkf::text {

namespace {

bool needs_no_quotes(char c) {
  if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return true;
  switch (c) {
    case '@':
    case '%':
    case '+':
    case ',':
    case '.':
    case '/':
    case ':':
    case '_':
    case '-': return true;
    default: return false;
  }
}

}  // namespace

std::string shell_quote(std::string_view word) {
  bool bare = !word.empty();
  for (const char c : word) bare = bare && needs_no_quotes(c);
  if (bare) return std::string(word);
  std::string out;
  out.reserve(word.size() + 2);
  out.push_back('\'');
  for (const char c : word) {
    if (c == '\'')
      out.append("'\\''");
    else
      out.push_back(c);
  }
  out.push_back('\'');
  return out;
}

std::string shell_command(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out.push_back(' ');
    out.append(shell_quote(w));
  }
  return out;
}

}  // namespace mocapkf::text
