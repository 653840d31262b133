#include "io/parse_error.hpp"

namespace mocapkf::io {

namespace {
std::string format_message(const std::string& file, int line, int column, const std::string& detail) {
  std::string out = file;
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  return out + ": " + detail;
}
}  // namespace

ParseError::ParseError(Kind kind, std::string file, int line, int column, std::string detail)
    : std::runtime_error(format_message(file, line, column, detail)),
      kind_(kind),
      file_(std::move(file)),
      line_(line),
      column_(column),
      detail_(std::move(detail)) {}

std::string_view to_string(ParseError::Kind kind) {
  using K = ParseError::Kind;
  switch (kind) {
    case K::Unreadable: return "unreadable";
    case K::Empty: return "empty";
    case K::Binary: return "binary";
    case K::Syntax: return "syntax";
    case K::MissingMotion: return "missing-motion";
    case K::Truncated: return "truncated";
    case K::FrameLength: return "frame-length";
    case K::BadNumber: return "bad-number";
    case K::TooLarge: return "too-large";
    case K::UnknownChannel: return "unknown-channel";
    case K::DuplicateJoint: return "duplicate-joint";
    case K::MultipleRoots: return "multiple-roots";
    case K::MissingSkeleton: return "missing-skeleton";
    case K::MissingBone: return "missing-bone";
    case K::UnknownFormat: return "unknown-format";
  }
  return "unknown";
}

}  // namespace mocapkf::io
