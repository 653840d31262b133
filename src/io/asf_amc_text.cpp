#include "io/asf_amc_text.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>

#include "io/parse_error.hpp"

namespace mocapkf::io::detail {

void check_text(std::string_view text, std::string_view file_name) {
  int line = 1;
  bool blank = true;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      ++line;
    } else if (c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
      throw ParseError(ParseError::Kind::Binary, std::string(file_name), line, 0,
                       "control byte 0x" + std::string(1, "0123456789abcdef"[c >> 4]) +
                           std::string(1, "0123456789abcdef"[c & 15]) + ": not a text motion file");
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
      blank = false;
    }
  }
  if (blank) throw ParseError(ParseError::Kind::Empty, std::string(file_name), 0, 0, "the file is empty");
}

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(pos_, end - pos_);
  pos_ = end + 1;
  ++line_number_;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (comment_ != '\0') {
    const std::size_t hash = line.find(comment_);
    if (hash != std::string_view::npos) line = line.substr(0, hash);
  }
  return true;
}

bool Tokens::is_separator(char c) const {
  if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') return true;
  return acclaim_ && (c == ',' || c == '(' || c == ')');
}

bool Tokens::done() {
  while (pos_ < line_.size() && is_separator(line_[pos_])) ++pos_;
  return pos_ >= line_.size();
}

bool Tokens::next(std::string_view& token) {
  if (done()) return false;
  const std::size_t start = pos_;
  while (pos_ < line_.size() && !is_separator(line_[pos_])) ++pos_;
  token = line_.substr(start, pos_ - start);
  column_ = static_cast<int>(start) + 1;
  return true;
}

bool parse_number(std::string_view token, double& value, bool& finite) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ptr != end) return false;
  // Out-of-range values (1e999) come back as result_out_of_range: treat them as not finite.
  finite = ec == std::errc() && std::isfinite(value);
  return ec == std::errc() || ec == std::errc::result_out_of_range;
}

bool parse_int(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool iequals(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

}  // namespace mocapkf::io::detail
