#include "io/limits.hpp"

#include <string>

#include "io/parse_error.hpp"

namespace mocapkf::io {

void check_joint_frames(std::size_t joints, std::int64_t frames, const ReadLimits& limits, std::string_view file_name) {
  const auto cells = static_cast<long double>(joints) * static_cast<long double>(frames);
  if (cells > static_cast<long double>(limits.max_joint_frames))
    throw ParseError(ParseError::Kind::TooLarge, std::string(file_name), 0, 0,
                     std::to_string(frames) + " frames × " + std::to_string(joints) +
                         " joints is more than the limit of " + std::to_string(limits.max_joint_frames) +
                         " joint positions per clip (raise it with --max-joint-frames)");
}

}  // namespace mocapkf::io
