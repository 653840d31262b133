#include "io/amc_writer.hpp"

#include <charconv>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/text_file.hpp"

namespace mocapkf::io {

namespace {

// A name the AMC reader takes as a bone name: one token, not a keyword, comment or frame number.
bool readable_bone_name(const std::string& name) {
  if (name.empty() || name.front() == ':') return false;
  bool all_digits = true;
  for (char c : name) {
    if (static_cast<unsigned char>(c) <= ' ' || c == '#') return false;
    all_digits = all_digits && c >= '0' && c <= '9';
  }
  return !(all_digits || ((name.front() == '-' || name.front() == '+') && name.size() > 1 &&
                          name.find_first_not_of("0123456789", 1) == std::string::npos));
}

void append_value(std::string& out, double value, int decimals) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) result = std::to_chars(buffer, buffer + sizeof buffer, value);  // huge: shortest
  char* begin = buffer;
  // "-0.000000" reads back as 0 anyway; write it without the sign.
  if (*begin == '-' && std::string_view(begin + 1, result.ptr).find_first_not_of("0.") == std::string_view::npos)
    ++begin;
  out.append(begin, result.ptr);
}

}  // namespace

void write_amc(const motion::Clip& clip, std::ostream& out, const AmcWriteOptions& options) {
  if (options.decimals < 0 || options.decimals > 12) throw std::invalid_argument("write_amc: decimals must be 0–12");
  if (clip.values.cols() != clip.skeleton.channel_count())
    throw std::invalid_argument("write_amc: the clip has " + std::to_string(clip.values.cols()) +
                                " value columns but its skeleton " + std::to_string(clip.skeleton.channel_count()) +
                                " channels");
  std::vector<const motion::Joint*> animated;
  for (const motion::Joint& joint : clip.skeleton.joints) {
    if (joint.channels.empty()) continue;
    if (!readable_bone_name(joint.name))
      throw std::invalid_argument("write_amc: joint '" + joint.name + "' cannot be named in an AMC file");
    animated.push_back(&joint);
  }

  std::string text = ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 0; f < clip.frames(); ++f) {
    text += std::to_string(static_cast<long long>(options.first_frame) + f);
    text += '\n';
    const double* values = clip.values.row(f).data();
    for (const motion::Joint* joint : animated) {
      text += joint->name;
      for (std::size_t c = 0; c < joint->channels.size(); ++c) {
        text += ' ';
        append_value(text, values[joint->first_channel + static_cast<int>(c)], options.decimals);
      }
      text += '\n';
    }
    if (text.size() > (1u << 20)) {  // write in ~1 MB pieces: bounded memory for long clips
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("write_amc: the output stream failed");
}

void write_amc_file(const motion::Clip& clip, const std::filesystem::path& path, const AmcWriteOptions& options) {
  write_text_file(path, [&](std::ostream& out) { write_amc(clip, out, options); });
}

}  // namespace mocapkf::io
