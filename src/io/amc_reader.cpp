// Acclaim AMC motion reader: header keywords, then for every frame its number on a line of its
// own followed by one line per animated bone, in any order. The file is read once; values go
// straight into one growing buffer (no allocation per value or per line).
#include <climits>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/asf_amc.hpp"
#include "io/asf_amc_text.hpp"
#include "io/parse_error.hpp"
#include "io/text_file.hpp"

namespace mocapkf::io {

namespace {

using Kind = ParseError::Kind;
using namespace detail;

class AmcParser {
 public:
  AmcParser(std::string_view text, std::string_view file_name, const motion::Skeleton& skeleton,
            const ReadLimits& limits)
      : text_(text),
        file_(file_name),
        skeleton_(skeleton),
        limits_(limits),
        lines_(text, '#'),
        channels_(skeleton.channel_count()),
        seen_(skeleton.joints.size(), -1) {
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
      if (!skeleton.joints[j].end_site) joint_of_.emplace(skeleton.joints[j].name, static_cast<int>(j));
  }

  motion::Clip parse() {
    check_text(text_, file_);
    // A CMU frame line holds ~14 characters per value: a close upper bound avoids regrowth.
    values_.reserve(text_.size() / 6 + static_cast<std::size_t>(channels_));
    std::string_view line;
    while (lines_.next(line)) {
      Tokens tokens(line, false);
      std::string_view first;
      if (!tokens.next(first)) continue;
      long long number = 0;
      if (first.front() == ':')
        header_keyword(first, tokens);
      else if (parse_int(first, number) && tokens.done())
        start_frame(number, tokens.column());
      else
        bone_line(first, tokens);
    }
    if (frames_ == 0)
      throw ParseError(Kind::MissingMotion, std::string(file_), 0, 0, "no frames (no frame-number line)");
    close_frame();
    return make_clip();
  }

 private:
  [[noreturn]] void fail(Kind kind, int column, const std::string& detail) const {
    throw ParseError(kind, std::string(file_), lines_.line_number(), column, detail);
  }

  void header_keyword(std::string_view word, Tokens& tokens) {
    if (frames_ > 0) fail(Kind::Syntax, tokens.column(), "keyword '" + std::string(word) + "' after the first frame");
    if (iequals(word, ":DEGREES")) {
      radians_ = false;
      angle_unit_given_ = true;
    } else if (iequals(word, ":RADIANS")) {
      radians_ = true;
      angle_unit_given_ = true;
    } else if (!iequals(word, ":FULLY-SPECIFIED")) {
      warnings_.push_back("line " + std::to_string(lines_.line_number()) + ": ignored unknown header keyword '" +
                          std::string(word) + "'");
    }
  }

  void start_frame(long long number, int column) {
    if (frames_ > 0) {
      close_frame();
      // A gap or repeat means lost or duplicated data and breaks the 1/120 s timing: refuse it.
      if (frame_number_ == LLONG_MAX || number != frame_number_ + 1)
        fail(Kind::Syntax, column,
             "frame number " + std::to_string(number) + " does not follow frame " + std::to_string(frame_number_) +
                 " (frames must be consecutive)");
    }
    frame_number_ = number;
    frame_line_ = lines_.line_number();
    if (frames_ == INT_MAX) fail(Kind::TooLarge, column, "more than " + std::to_string(INT_MAX) + " frames");
    ++frames_;
    check_joint_frames(skeleton_.joints.size(), frames_, limits_, file_);
    values_.resize(values_.size() + static_cast<std::size_t>(channels_), 0.0);
  }

  // Every bone with dofs must have had its line in the frame that just ended.
  void close_frame() const {
    for (std::size_t j = 0; j < skeleton_.joints.size(); ++j) {
      const motion::Joint& joint = skeleton_.joints[j];
      if (joint.channels.empty() || seen_[j] == frames_) continue;
      throw ParseError(Kind::MissingBone, std::string(file_), frame_line_, 0,
                       "frame " + std::to_string(frame_number_) + " has no line for bone '" + joint.name + "'");
    }
  }

  void bone_line(std::string_view name, Tokens& tokens) {
    if (frames_ == 0) fail(Kind::Syntax, tokens.column(), "'" + std::string(name) + "' before the first frame number");
    const auto it = joint_of_.find(name);
    if (it == joint_of_.end())
      fail(Kind::MissingBone, tokens.column(), "bone '" + std::string(name) + "' is not defined by the skeleton (ASF)");
    const auto j = static_cast<std::size_t>(it->second);
    const motion::Joint& joint = skeleton_.joints[j];
    if (seen_[j] == frames_)
      fail(Kind::Syntax, tokens.column(),
           "bone '" + joint.name + "' appears twice in frame " + std::to_string(frame_number_));
    seen_[j] = frames_;

    double* out = values_.data() + values_.size() - static_cast<std::size_t>(channels_) + joint.first_channel;
    const int expected = static_cast<int>(joint.channels.size());
    std::string_view token;
    int count = 0;
    while (tokens.next(token)) {
      if (count < expected) {
        double value = 0;
        bool finite = false;
        if (!parse_number(token, value, finite))
          fail(Kind::BadNumber, tokens.column(), cat("'", token, "' is not a number (bone '", joint.name, "')"));
        if (!finite)
          fail(Kind::BadNumber, tokens.column(), cat("'", token, "' is not a finite number (bone '", joint.name, "')"));
        out[count] = value;
      }
      ++count;
    }
    if (count != expected)
      fail(Kind::FrameLength, 0,
           "bone '" + joint.name + "' has " + std::to_string(count) + " values, expected " + std::to_string(expected) +
               " (its dofs) in frame " + std::to_string(frame_number_));
  }

  motion::Clip make_clip() {
    motion::Clip clip;
    clip.skeleton = skeleton_;
    clip.values = Eigen::Map<const motion::ChannelMatrix>(values_.data(), frames_, channels_);
    if (radians_) {
      for (const motion::Joint& joint : skeleton_.joints)
        for (std::size_t c = 0; c < joint.channels.size(); ++c)
          if (motion::is_rotation(joint.channels[c]))
            clip.values.col(joint.first_channel + static_cast<int>(c)) *= motion::rad_to_deg(1.0);
    }
    if (!angle_unit_given_) warnings_.push_back("no :DEGREES or :RADIANS line: angles read as degrees");
    clip.frame_time = 1.0 / 120.0;
    clip.format = motion::Format::AsfAmc;
    clip.source = std::string(file_);
    clip.warnings = std::move(warnings_);
    return clip;
  }

  std::string_view text_;
  std::string_view file_;
  const motion::Skeleton& skeleton_;
  const ReadLimits& limits_;
  LineReader lines_;
  int channels_;
  std::unordered_map<std::string_view, int> joint_of_;  // views into skeleton_ names
  std::vector<int> seen_;                               // per joint: the frame count when its line was last read
  std::vector<double> values_;
  std::vector<std::string> warnings_;
  bool radians_ = false;
  bool angle_unit_given_ = false;
  int frames_ = 0;
  long long frame_number_ = 0;
  int frame_line_ = 0;
};

}  // namespace

motion::Clip parse_amc(std::string_view text, std::string_view file_name, const motion::Skeleton& skeleton,
                       const ReadLimits& limits) {
  return AmcParser(text, file_name, skeleton, limits).parse();
}

motion::Clip read_amc(const std::filesystem::path& path, const motion::Skeleton& skeleton, const ReadLimits& limits) {
  const std::string text = read_text_file(path, limits.max_file_bytes);
  return parse_amc(text, path.string(), skeleton, limits);
}

}  // namespace mocapkf::io
