#pragma once
// Hand-written scanning over a text buffer in memory: a cursor that knows its line and column (for
// error messages), whitespace skipping, whitespace-delimited words and finite numbers. The number
// and whitespace helpers are inline because motion readers call them once per value.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

#include "io/parse_error.hpp"

namespace mocapkf::io {

// Space, tab, vertical tab and form feed: whitespace that does not end a line.
constexpr bool is_inline_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
constexpr bool is_line_break(char c) { return c == '\n' || c == '\r'; }
constexpr bool is_space(char c) { return is_inline_space(c) || is_line_break(c); }

// Parses a finite decimal number (optional sign, digits with optional '.', optional exponent) that
// starts at `p` and must end at `end` or at whitespace. Rejects nan, inf, hex, out-of-range
// values and trailing junk ("1.5abc", "1,5"). On success advances `p` past the number.
//
// Mocap files are almost all plain decimals of few digits ("-12.3456"), so those take a fast
// path: up to 15 digits form an exact integer m < 2^53 and the value is m / 10^k, one correctly
// rounded IEEE division of two exact doubles (Clinger's fast path) — bit for bit what from_chars
// returns. Anything else (exponents, longer mantissas) goes to std::from_chars.
inline bool parse_finite_number(const char*& p, const char* end, double& out) {
  const char* first = p;
  if (first != end && *first == '+') ++first;  // from_chars does not take a leading '+'
  const bool negative = first != end && *first == '-';
  const char* digit = negative ? first + 1 : first;
  // from_chars also accepts "nan", "inf" and "infinity": only a digit or '.' may start a number.
  if (digit == end || !((*digit >= '0' && *digit <= '9') || *digit == '.')) return false;

  static constexpr double kPowersOfTen[16] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                              1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const char* q = digit;
  std::uint64_t mantissa = 0;
  int digits = 0;
  while (q != end && *q >= '0' && *q <= '9' && digits < 16)
    mantissa = mantissa * 10 + static_cast<unsigned>(*q++ - '0'), ++digits;
  int fraction = 0;
  if (q != end && *q == '.') {
    ++q;
    while (q != end && *q >= '0' && *q <= '9' && digits < 16) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*q++ - '0');
      ++digits;
      ++fraction;
    }
  }
  if (digits > 0 && digits <= 15 && (q == end || is_space(*q))) {
    const double magnitude = static_cast<double>(mantissa) / kPowersOfTen[fraction];
    out = negative ? -magnitude : magnitude;
    p = q;
    return true;
  }
  const auto [next, ec] = std::from_chars(first, end, out);
  if (ec != std::errc() || (next != end && !is_space(*next))) return false;
  p = next;
  return true;
}

struct TextPosition {
  int line = 1;    // 1-based
  int column = 1;  // 1-based, in bytes
};

// A cursor over the whole text of one file. Counts lines as it skips line breaks (LF, CRLF, or a
// lone CR), so every token it returns carries its position.
class TextCursor {
 public:
  TextCursor(std::string_view text, std::string_view file_name);

  const char* pos() const { return pos_; }
  const char* end() const { return end_; }
  bool at_end() const { return pos_ == end_; }
  bool at_line_end() const { return pos_ == end_ || is_line_break(*pos_); }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - pos_); }
  const std::string& file() const { return file_; }

  TextPosition position() const { return {line_, static_cast<int>(pos_ - line_start_) + 1}; }
  int line() const { return line_; }

  // Skips all whitespace, line breaks included.
  void skip_space();
  // Skips spaces and tabs, stopping at a line break.
  void skip_inline_space() {
    while (pos_ != end_ && is_inline_space(*pos_)) ++pos_;
  }
  // Consumes one line break (CRLF counts as one) if the cursor is at one.
  void skip_line_break();
  // Skips the rest of the current line (not the break).
  void skip_to_line_end() {
    while (pos_ != end_ && !is_line_break(*pos_)) ++pos_;
  }
  // Moves the cursor to `p`, which lies on the current line at or after pos().
  void advance_on_line(const char* p) { pos_ = p; }

  // After skip_space(): the next word, ending at whitespace or a brace; a brace is a word of its
  // own. Empty at the end of the text.
  std::string_view word();
  // Case-insensitive: does the text at the cursor start with `prefix`? Advances past it if so.
  bool consume_keyword(std::string_view prefix);

  [[noreturn]] void fail(ParseError::Kind kind, std::string detail) const {
    fail_at(position(), kind, std::move(detail));
  }
  [[noreturn]] void fail_at(TextPosition at, ParseError::Kind kind, std::string detail) const;

 private:
  const char* pos_;
  const char* end_;
  const char* line_start_;
  int line_ = 1;
  std::string file_;
};

// Throws Empty for a text with nothing but whitespace, Binary for NUL or other control bytes in
// the first kilobyte. Returns the text without a leading UTF-8 byte-order mark.
std::string_view check_text_content(std::string_view text, std::string_view file_name);

// A token for a message: at most 40 bytes of it, control bytes as \xNN; "end of file" if empty.
std::string quote_token(std::string_view token);

// `text` case-insensitively equal to `keyword` (ASCII).
bool equals_ignore_case(std::string_view text, std::string_view keyword);

}  // namespace mocapkf::io
