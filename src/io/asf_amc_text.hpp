#pragma once
// Text scanning shared by the ASF and AMC readers (private to src/io): the whole file read
// once, line by line, with tokens that point into it. Nothing here allocates per token.
#include <filesystem>
#include <string>
#include <string_view>

namespace mocapkf::io::detail {

// Throws ParseError(Empty) for zero bytes / only whitespace and ParseError(Binary) for NUL or
// other control bytes (tab, CR, LF, FF, VT are text), naming the line of the first bad byte.
void check_text(std::string_view text, std::string_view file_name);

// One line at a time; strips the '\n' and a trailing '\r', and cuts the line at `comment`
// (pass '\0' to keep everything).
class LineReader {
 public:
  LineReader(std::string_view text, char comment) : text_(text), comment_(comment) {}
  bool next(std::string_view& line);                // false at the end of the text
  int line_number() const { return line_number_; }  // 1-based number of the last line returned

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
  char comment_;
};

// Whitespace-separated tokens of one line. With `acclaim_separators`, commas and parentheses
// are whitespace too (the ASF rule, so `limits (-10.0 170.0)` gives two numbers).
class Tokens {
 public:
  Tokens(std::string_view line, bool acclaim_separators) : line_(line), acclaim_(acclaim_separators) {}
  bool next(std::string_view& token);     // false when the line has no more tokens
  int column() const { return column_; }  // 1-based column of the last token returned
  bool done();                            // true when only separators remain

 private:
  bool is_separator(char c) const;
  std::string_view line_;
  std::size_t pos_ = 0;
  int column_ = 0;
  bool acclaim_;
};

// Whole-token number parse (std::from_chars, a leading '+' allowed). False if the token is not
// a number or has trailing characters; `finite` is false for nan/inf spellings.
bool parse_number(std::string_view token, double& value, bool& finite);
bool parse_int(std::string_view token, long long& value);

// Concatenates string pieces (messages; sidesteps a GCC 12 -Wrestrict false positive on
// "literal" + std::string).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
}

// ASCII case-insensitive equality.
bool iequals(std::string_view a, std::string_view b);

}  // namespace mocapkf::io::detail
