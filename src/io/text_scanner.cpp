#include "io/text_scanner.hpp"

#include <algorithm>
#include <cstdio>

namespace mocapkf::io {

namespace {
constexpr char to_lower_ascii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }
constexpr bool is_brace(char c) { return c == '{' || c == '}'; }
}  // namespace

bool equals_ignore_case(std::string_view text, std::string_view keyword) {
  if (text.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (to_lower_ascii(text[i]) != to_lower_ascii(keyword[i])) return false;
  return true;
}

TextCursor::TextCursor(std::string_view text, std::string_view file_name)
    : pos_(text.data()), end_(text.data() + text.size()), line_start_(text.data()), file_(file_name) {}

void TextCursor::skip_line_break() {
  if (pos_ == end_) return;
  if (*pos_ == '\r') {
    ++pos_;
    if (pos_ != end_ && *pos_ == '\n') ++pos_;
  } else if (*pos_ == '\n') {
    ++pos_;
  } else {
    return;
  }
  ++line_;
  line_start_ = pos_;
}

void TextCursor::skip_space() {
  while (pos_ != end_) {
    if (is_inline_space(*pos_))
      ++pos_;
    else if (is_line_break(*pos_))
      skip_line_break();
    else
      break;
  }
}

std::string_view TextCursor::word() {
  const char* start = pos_;
  if (pos_ != end_ && is_brace(*pos_)) {
    ++pos_;
  } else {
    while (pos_ != end_ && !is_space(*pos_) && !is_brace(*pos_)) ++pos_;
  }
  return {start, static_cast<std::size_t>(pos_ - start)};
}

bool TextCursor::consume_keyword(std::string_view prefix) {
  if (remaining() < prefix.size() || !equals_ignore_case({pos_, prefix.size()}, prefix)) return false;
  pos_ += prefix.size();
  return true;
}

void TextCursor::fail_at(TextPosition at, ParseError::Kind kind, std::string detail) const {
  throw ParseError(kind, file_, at.line, at.column, std::move(detail));
}

std::string_view check_text_content(std::string_view text, std::string_view file_name) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t probe = std::min<std::size_t>(text.size(), 1024);
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < probe; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    } else if ((c < 0x20 && !is_space(static_cast<char>(c))) || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw ParseError(ParseError::Kind::Binary, std::string(file_name), line, static_cast<int>(i - line_start) + 1,
                       "control byte " + std::string(hex) + " at byte offset " + std::to_string(i) +
                           ": this is binary data, not a text motion file");
    }
  }
  if (std::all_of(text.begin(), text.end(), is_space))
    throw ParseError(ParseError::Kind::Empty, std::string(file_name), 0, 0,
                     text.empty() ? "the file is empty (0 bytes)" : "the file contains only whitespace");
  return text;
}

std::string quote_token(std::string_view token) {
  if (token.empty()) return "end of file";
  std::string out = "'";
  const std::size_t shown = std::min<std::size_t>(token.size(), 40);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (shown < token.size()) out += "...";
  return out + "'";
}

}  // namespace mocapkf::io
