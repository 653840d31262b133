#pragma once
// The one exception motion readers throw: it names the file, the position and what was wrong.
#include <stdexcept>
#include <string>
#include <string_view>

namespace mocapkf::io {

class ParseError : public std::runtime_error {
 public:
  // One kind per error class, so callers and tests can tell them apart without parsing text.
  enum class Kind {
    Unreadable,       // cannot open or read the file
    Empty,            // zero bytes, or only whitespace
    Binary,           // NUL or other control bytes: not a text motion file
    Syntax,           // a keyword, brace or token other than the one expected
    MissingMotion,    // BVH without a MOTION section
    Truncated,        // fewer values than the header promises (Frames × channels)
    FrameLength,      // one frame line with too many or too few values
    BadNumber,        // NaN, inf, or a token that is not a number where one is expected
    TooLarge,         // declared sizes that the file cannot possibly hold
    UnknownChannel,   // a channel name that is not X/Y/Z position/rotation (or ASF dof)
    DuplicateJoint,   // two joints (bones) with the same name
    MultipleRoots,    // more than one ROOT
    MissingSkeleton,  // AMC without a usable ASF
    MissingBone,      // AMC frame that lacks a bone, or names one the ASF does not define
    UnknownFormat,    // neither .bvh nor .amc/.asf
  };

  // line and column are 1-based; 0 means "not applicable" (e.g. an unreadable file).
  ParseError(Kind kind, std::string file, int line, int column, std::string detail);

  Kind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& detail() const { return detail_; }

 private:
  Kind kind_;
  std::string file_;
  int line_;
  int column_;
  std::string detail_;
};

std::string_view to_string(ParseError::Kind kind);  // "truncated", "bad-number", ...

}  // namespace mocapkf::io
