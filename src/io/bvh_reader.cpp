// BVH reader: a hand-written scanner over the whole file in memory. The hierarchy is parsed token
// by token (any whitespace, any line breaks); the motion section line by line, one frame per
// line, straight into a T × C matrix allocated once after its declared size was checked against
// the bytes left in the file.
#include <charconv>
#include <climits>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "io/bvh.hpp"
#include "io/parse_error.hpp"
#include "io/text_file.hpp"
#include "io/text_scanner.hpp"

namespace mocapkf::io {

namespace {

using Kind = ParseError::Kind;
using motion::ChannelKind;
using motion::Joint;
using motion::Skeleton;

struct Token {
  std::string_view text;
  TextPosition at;
};

Token next_token(TextCursor& in) {
  in.skip_space();
  const TextPosition at = in.position();
  return {in.word(), at};
}

struct BvhHeader {
  Skeleton skeleton;
  int frames = 0;
  double frame_time = 0.0;
  TextPosition frames_at;  // where the frame count was written
};

// Case-insensitive channel name: Xposition ... Zrotation.
bool parse_channel_name(std::string_view name, ChannelKind& out) {
  for (int i = 0; i < 6; ++i) {
    const auto kind = static_cast<ChannelKind>(i);
    if (equals_ignore_case(name, motion::to_string(kind))) {
      out = kind;
      return true;
    }
  }
  return false;
}

// Builds the skeleton while the hierarchy is read. Joints are appended in file (depth-first) order.
class HierarchyParser {
 public:
  HierarchyParser(TextCursor& in, const ReadLimits& limits) : in_(in), limits_(limits) {}

  Skeleton parse() {
    const Token first = next_token(in_);
    if (!equals_ignore_case(first.text, "HIERARCHY"))
      in_.fail_at(first.at, Kind::Syntax,
                  "expected HIERARCHY at the start of a BVH file, found " + quote_token(first.text));
    const Token root = next_token(in_);
    if (!equals_ignore_case(root.text, "ROOT"))
      in_.fail_at(root.at, Kind::Syntax, "expected ROOT after HIERARCHY, found " + quote_token(root.text));
    open_joint(root, -1);
    while (!open_.empty()) statement();
    check_after_hierarchy();
    skeleton_.assign_channel_columns();
    return std::move(skeleton_);
  }

 private:
  struct OpenJoint {
    int joint;
    TextPosition opened_at;
    bool has_offset = false;
    bool has_channels = false;
  };

  Joint& current() { return skeleton_.joints[static_cast<std::size_t>(open_.back().joint)]; }

  std::string joint_label(const Joint& joint) const {
    if (!joint.end_site) return "joint " + joint.name;
    return "the End Site of " + skeleton_.joints[static_cast<std::size_t>(joint.parent)].name;
  }

  // After ROOT or JOINT: the name is the rest of the line up to '{' (names may hold ':' or spaces).
  void open_joint(const Token& keyword, int parent) {
    in_.skip_inline_space();
    const TextPosition name_at = in_.position();
    const char* start = in_.pos();
    const char* p = start;
    while (p != in_.end() && !is_line_break(*p) && *p != '{' && *p != '}') ++p;
    const char* stop = p;
    while (stop != start && is_inline_space(stop[-1])) --stop;
    const std::string_view name(start, static_cast<std::size_t>(stop - start));
    in_.advance_on_line(p);
    if (name.empty())
      in_.fail_at(
          name_at, Kind::Syntax,
          "expected a joint name after " + std::string(keyword.text) + ", found " + quote_token(next_token(in_).text));
    if (name.size() > limits_.max_name_bytes)
      in_.fail_at(name_at, Kind::TooLarge,
                  "joint name of " + std::to_string(name.size()) + " bytes (" + quote_token(name) +
                      ") is longer than the limit of " + std::to_string(limits_.max_name_bytes) +
                      " bytes (raise it with --max-name-bytes)");
    if (!names_.insert(std::string(name)).second)
      in_.fail_at(name_at, Kind::DuplicateJoint,
                  "joint name '" + std::string(name) + "' is used twice (first at line " +
                      std::to_string(first_line_of(name)) + ")");
    Joint joint;
    joint.name = std::string(name);
    joint.parent = parent;
    push(std::move(joint), name_at, "after " + std::string(keyword.text) + " " + std::string(name));
  }

  void open_end_site(const Token& end_keyword) {
    in_.skip_inline_space();
    const TextPosition site_at = in_.position();
    const std::string_view site = in_.word();
    if (!equals_ignore_case(site, "Site"))
      in_.fail_at(site_at, Kind::Syntax, "expected 'Site' after 'End', found " + quote_token(site));
    const Joint& parent = current();
    if (parent.end_site) in_.fail_at(end_keyword.at, Kind::Syntax, "an End Site cannot contain another End Site");
    // End sites are named after their joint; a second tip of the same joint gets a number.
    std::string name = parent.name + "_End";
    for (int k = 2; names_.count(name) != 0 || end_names_.count(name) != 0; ++k)
      name = parent.name + "_End" + std::to_string(k);
    end_names_.insert(name);
    Joint tip;
    tip.name = std::move(name);
    tip.parent = open_.back().joint;
    tip.end_site = true;
    push(std::move(tip), end_keyword.at, "after End Site");
  }

  void push(Joint joint, TextPosition at, const std::string& context) {
    const Token brace = next_token(in_);
    if (brace.text != "{")
      in_.fail_at(brace.at, Kind::Syntax, "expected '{' " + context + ", found " + quote_token(brace.text));
    if (static_cast<std::int64_t>(skeleton_.joints.size()) >= limits_.max_joints)
      in_.fail_at(at, Kind::TooLarge,
                  "more than " + std::to_string(limits_.max_joints) +
                      " joints (End Sites included): over the limit (raise it with --max-joints)");
    line_of_.push_back(at.line);
    skeleton_.joints.push_back(std::move(joint));
    open_.push_back({static_cast<int>(skeleton_.joints.size()) - 1, at});
  }

  int first_line_of(std::string_view name) const {
    const int index = skeleton_.find(name);
    return index < 0 ? 0 : line_of_[static_cast<std::size_t>(index)];
  }

  void statement() {
    const Token t = next_token(in_);
    OpenJoint& open = open_.back();
    const Joint& joint = current();
    if (equals_ignore_case(t.text, "OFFSET")) {
      if (open.has_offset) in_.fail_at(t.at, Kind::Syntax, "second OFFSET in " + joint_label(joint));
      open.has_offset = true;
      read_offset();
    } else if (equals_ignore_case(t.text, "CHANNELS")) {
      if (joint.end_site) in_.fail_at(t.at, Kind::Syntax, "an End Site has no CHANNELS (" + joint_label(joint) + ")");
      if (open.has_channels) in_.fail_at(t.at, Kind::Syntax, "second CHANNELS line in " + joint_label(joint));
      open.has_channels = true;
      read_channels();
    } else if (equals_ignore_case(t.text, "JOINT")) {
      if (joint.end_site)
        in_.fail_at(t.at, Kind::Syntax, "a JOINT cannot be inside an End Site (" + joint_label(joint) + ")");
      open_joint(t, open.joint);
    } else if (equals_ignore_case(t.text, "End")) {
      open_end_site(t);
    } else if (t.text == "}") {
      if (!open.has_offset) in_.fail_at(t.at, Kind::Syntax, joint_label(joint) + " ends without an OFFSET line");
      open_.pop_back();
    } else if (equals_ignore_case(t.text, "ROOT")) {
      in_.fail_at(t.at, Kind::MultipleRoots,
                  "ROOT inside " + joint_label(joint) + ": a BVH file has exactly one root joint");
    } else if (t.text.empty() || equals_ignore_case(t.text, "MOTION")) {
      in_.fail_at(t.at, Kind::Syntax,
                  "found " + quote_token(t.text) + " inside " + joint_label(joint) + " (opened at line " +
                      std::to_string(open.opened_at.line) + "): missing '}'");
    } else {
      in_.fail_at(t.at, Kind::Syntax,
                  "expected OFFSET, CHANNELS, JOINT, End Site or '}' in " + joint_label(joint) + ", found " +
                      quote_token(t.text));
    }
  }

  void read_offset() {
    Joint& joint = current();
    for (int axis = 0; axis < 3; ++axis) {
      in_.skip_space();
      const TextPosition at = in_.position();
      const char* p = in_.pos();
      double value = 0.0;
      if (!parse_finite_number(p, in_.end(), value)) {
        const std::string_view found = in_.word();
        in_.fail_at(at, found.empty() || found == "{" || found == "}" ? Kind::Syntax : Kind::BadNumber,
                    "expected 3 numbers after OFFSET in " + joint_label(joint) + ", found " + quote_token(found) +
                        " as value " + std::to_string(axis + 1));
      }
      in_.advance_on_line(p);
      joint.offset[axis] = value;
    }
  }

  // CHANNELS n name... on one line: the count must match the names listed.
  void read_channels() {
    Joint& joint = current();
    in_.skip_inline_space();
    const TextPosition count_at = in_.position();
    const std::string_view count_text = in_.word();
    int count = -1;
    const auto [next, ec] = std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
    if (ec != std::errc() || next != count_text.data() + count_text.size() || count < 0)
      in_.fail_at(
          count_at, Kind::Syntax,
          "expected the channel count after CHANNELS in " + joint_label(joint) + ", found " + quote_token(count_text));
    std::string listed;
    while (true) {
      in_.skip_inline_space();
      if (in_.at_line_end()) break;
      const TextPosition name_at = in_.position();
      const std::string_view name = in_.word();
      ChannelKind kind{};
      if (!parse_channel_name(name, kind))
        in_.fail_at(name_at, Kind::UnknownChannel,
                    "unknown channel " + quote_token(name) + " in " + joint_label(joint) +
                        ": expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
      for (ChannelKind c : joint.channels)
        if (c == kind)
          in_.fail_at(name_at, Kind::Syntax, "channel " + std::string(name) + " listed twice in " + joint_label(joint));
      if (++channels_ > limits_.max_channels)
        in_.fail_at(name_at, Kind::TooLarge,
                    "more than " + std::to_string(limits_.max_channels) +
                        " channels in the hierarchy: over the limit (raise it with --max-channels)");
      joint.channels.push_back(kind);
      if (motion::is_rotation(kind))
        joint.rotation_order.push_back(static_cast<std::uint8_t>(joint.channels.size() - 1));
      listed += listed.empty() ? "" : " ";
      listed += name;
    }
    if (static_cast<int>(joint.channels.size()) != count)
      in_.fail_at(count_at, Kind::Syntax,
                  "CHANNELS declares " + std::to_string(count) + " channel(s) in " + joint_label(joint) +
                      " but lists " + std::to_string(joint.channels.size()) +
                      (listed.empty() ? "" : " (" + listed + ")"));
  }

  void check_after_hierarchy() {
    in_.skip_space();
    const TextPosition at = in_.position();
    const std::string_view t = in_.word();
    if (t.empty()) in_.fail_at(at, Kind::MissingMotion, "the file ends after the hierarchy: no MOTION section");
    if (equals_ignore_case(t, "ROOT"))
      in_.fail_at(at, Kind::MultipleRoots,
                  "a second ROOT: a BVH file has exactly one root joint (the first, " + skeleton_.joints.front().name +
                      ", ends before this line)");
    if (t == "}")
      in_.fail_at(at, Kind::Syntax,
                  "unbalanced '}': the ROOT joint " + skeleton_.joints.front().name + " is already closed");
    if (!equals_ignore_case(t, "MOTION"))
      in_.fail_at(at, Kind::Syntax, "expected MOTION after the hierarchy, found " + quote_token(t));
  }

  TextCursor& in_;
  const ReadLimits& limits_;
  int channels_ = 0;  // declared so far, all joints
  Skeleton skeleton_;
  std::vector<OpenJoint> open_;                // joints whose '}' is still to come, innermost last
  std::vector<int> line_of_;                   // line where each joint was declared
  std::unordered_set<std::string> names_;      // joints declared so far
  std::unordered_set<std::string> end_names_;  // names given to end sites
};

// "Frames:" or "Frame Time:" (any case, any spacing before the colon).
void expect_label(TextCursor& in, std::initializer_list<std::string_view> words, std::string_view shown) {
  in.skip_space();
  const TextPosition at = in.position();
  bool first = true;
  for (std::string_view w : words) {
    if (!first) {
      const char* before = in.pos();
      in.skip_inline_space();
      if (in.pos() == before) in.fail_at(at, Kind::Syntax, "expected '" + std::string(shown) + "'");
    }
    first = false;
    if (!in.consume_keyword(w)) {
      const std::string_view found = in.word();
      in.fail_at(at, Kind::Syntax,
                 "expected '" + std::string(shown) + "' in the MOTION section, found " + quote_token(found));
    }
  }
  in.skip_inline_space();
  if (in.at_end() || *in.pos() != ':')
    in.fail(Kind::Syntax, "expected ':' after '" + std::string(shown.substr(0, shown.size() - 1)) + "'");
  in.advance_on_line(in.pos() + 1);
  in.skip_inline_space();
}

void expect_line_end(TextCursor& in, std::string_view after) {
  in.skip_inline_space();
  if (!in.at_line_end()) {
    const TextPosition at = in.position();
    in.fail_at(at, Kind::Syntax, "unexpected " + quote_token(in.word()) + " after " + std::string(after));
  }
  in.skip_line_break();
}

BvhHeader parse_header(TextCursor& in, const ReadLimits& limits) {
  BvhHeader header;
  header.skeleton = HierarchyParser(in, limits).parse();

  expect_label(in, {"Frames"}, "Frames:");
  header.frames_at = in.position();
  const std::string_view count = in.word();
  long long frames = -1;
  const auto [next, ec] = std::from_chars(count.data(), count.data() + count.size(), frames);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && frames > INT_MAX))
    in.fail_at(header.frames_at, Kind::TooLarge, "frame count " + std::string(count) + " is too large");
  if (ec != std::errc() || next != count.data() + count.size() || frames < 0)
    in.fail_at(header.frames_at, count.empty() ? Kind::Syntax : Kind::BadNumber,
               "expected a whole number of frames after 'Frames:', found " + quote_token(count));
  header.frames = static_cast<int>(frames);
  expect_line_end(in, "the frame count");

  expect_label(in, {"Frame", "Time"}, "Frame Time:");
  const TextPosition time_at = in.position();
  const char* p = in.pos();
  if (!parse_finite_number(p, in.end(), header.frame_time) || header.frame_time <= 0.0) {
    const std::string_view found = in.word();
    in.fail_at(time_at, found.empty() ? Kind::Syntax : Kind::BadNumber,
               "expected a positive, finite frame time in seconds after 'Frame Time:', found " + quote_token(found));
  }
  if (header.frame_time < kMinFrameTime || header.frame_time > kMaxFrameTime)
    in.fail_at(time_at, Kind::BadNumber,
               "frame time " + quote_token(in.word()) +
                   " s is outside the plausible range [0.0001, 1000] s "
                   "(10 kHz down to one frame in 1000 s)");
  in.advance_on_line(p);
  expect_line_end(in, "the frame time");
  return header;
}

// "Hips.Xrotation (channel 4)" for messages about a column of the motion matrix.
std::string channel_label(const Skeleton& skeleton, int column) {
  for (const Joint& j : skeleton.joints) {
    const int local = column - j.first_channel;
    if (local >= 0 && local < static_cast<int>(j.channels.size()))
      return j.name + "." + std::string(motion::to_string(j.channels[static_cast<std::size_t>(local)])) + " (channel " +
             std::to_string(column + 1) + ")";
  }
  return "channel " + std::to_string(column + 1);
}

bool looks_like_nan_or_inf(std::string_view token) {
  if (!token.empty() && (token[0] == '-' || token[0] == '+')) token.remove_prefix(1);
  return token.size() >= 3 &&
         (equals_ignore_case(token.substr(0, 3), "nan") || equals_ignore_case(token.substr(0, 3), "inf"));
}

// The motion section: one frame per line, `channels` values per frame. Inline so the hot loop
// keeps its cursor in registers.
class MotionScanner {
 public:
  MotionScanner(const TextCursor& in, const Skeleton& skeleton, int declared_frames)
      : p_(in.pos()),
        end_(in.end()),
        line_start_(in.pos()),
        line_(in.line()),
        file_(in.file()),
        skeleton_(skeleton),
        channels_(skeleton.channel_count()),
        declared_(declared_frames) {}

  // Skips blank lines and leading spaces; false at the end of the text.
  bool next_line() {
    while (true) {
      while (p_ != end_ && is_inline_space(*p_)) ++p_;
      if (p_ == end_) return false;
      if (*p_ == '\n') {
        new_line(p_ + 1);
      } else if (*p_ == '\r') {
        new_line(p_ + ((p_ + 1 != end_ && p_[1] == '\n') ? 2 : 1));
      } else {
        return true;
      }
    }
  }

  // Reads one frame line (the cursor at its first value) into `row`. `frame` is 0-based.
  void read_frame(int frame, double* row) {
    int n = 0;
    while (true) {
      if (n == channels_) too_many_values(frame);
      if (!parse_finite_number(p_, end_, row[n])) bad_number(frame, n);
      ++n;
      while (p_ != end_ && is_inline_space(*p_)) ++p_;
      if (p_ == end_ || is_line_break(*p_)) break;
    }
    if (n < channels_) too_few_values(frame, n);
  }

  [[noreturn]] void truncated(int complete_frames) const {
    fail(Kind::Truncated, "the file ends after " + std::to_string(complete_frames) + " complete frame(s) of the " +
                              std::to_string(declared_) + " declared by 'Frames:'");
  }

 private:
  void new_line(const char* start) {
    p_ = start;
    line_start_ = start;
    ++line_;
  }

  [[noreturn]] void fail(Kind kind, std::string detail) const {
    throw ParseError(kind, file_, line_, static_cast<int>(p_ - line_start_) + 1, std::move(detail));
  }

  std::string frame_label(int frame) const {
    if (frame < declared_) return "frame " + std::to_string(frame + 1) + " of " + std::to_string(declared_);
    return "extra frame line " + std::to_string(frame - declared_ + 1) + " after the " + std::to_string(declared_) +
           " declared frames";
  }

  std::string_view token_at(const char* p) const {
    const char* q = p;
    while (q != end_ && !is_space(*q)) ++q;
    return {p, static_cast<std::size_t>(q - p)};
  }

  [[noreturn]] void bad_number(int frame, int column) const {
    const std::string_view token = token_at(p_);
    fail(Kind::BadNumber, "expected a number for " + channel_label(skeleton_, column) + " in " + frame_label(frame) +
                              ", found " + quote_token(token) +
                              (looks_like_nan_or_inf(token) ? " (NaN and infinite values are not allowed)" : ""));
  }

  [[noreturn]] void too_many_values(int frame) const {
    int found = channels_;
    for (const char* q = p_; q != end_ && !is_line_break(*q);) {
      if (is_inline_space(*q)) {
        ++q;
        continue;
      }
      ++found;
      while (q != end_ && !is_space(*q)) ++q;
    }
    fail(Kind::FrameLength, "line " + std::to_string(line_) + " has " + std::to_string(found) + " values; " +
                                frame_label(frame) + " needs " + std::to_string(channels_) + " (one per channel)");
  }

  [[noreturn]] void too_few_values(int frame, int found) {
    // Nothing but whitespace after a short last line: the file was cut off in the middle of a frame.
    const char* q = p_;
    while (q != end_ && is_space(*q)) ++q;
    if (q == end_ && frame < declared_)
      fail(Kind::Truncated, "the file ends in the middle of " + frame_label(frame) + " (" + std::to_string(found) +
                                " of " + std::to_string(channels_) + " values) after " + std::to_string(frame) +
                                " complete frame(s)");
    fail(Kind::FrameLength, "line " + std::to_string(line_) + " has " + std::to_string(found) + " values; " +
                                frame_label(frame) + " needs " + std::to_string(channels_) + " (one per channel)");
  }

  const char* p_;
  const char* end_;
  const char* line_start_;
  int line_;
  const std::string& file_;
  const Skeleton& skeleton_;
  int channels_;
  int declared_;
};

// How many non-blank lines remain: for the message when the declared size cannot fit.
long long count_nonblank_lines(const char* p, const char* end) {
  long long lines = 0;
  bool content = false;
  for (; p != end; ++p) {
    if (*p == '\n') {
      lines += content;
      content = false;
    } else if (!is_space(*p)) {
      content = true;
    }
  }
  return lines + content;
}

motion::ChannelMatrix parse_motion(const TextCursor& in, const BvhHeader& header, std::vector<std::string>& warnings) {
  const int channels = header.skeleton.channel_count();
  const int frames = header.frames;
  if (channels == 0 && frames > 0)
    in.fail_at(header.frames_at, Kind::Syntax, "the hierarchy declares no channels, so its frames can hold no values");
  // Each value takes at least 2 bytes (a digit and a separator; the very last needs no separator).
  const auto needed = 2ULL * static_cast<unsigned long long>(frames) * static_cast<unsigned long long>(channels);
  if (needed > in.remaining() + 1)
    in.fail_at(header.frames_at, Kind::TooLarge,
               "'Frames: " + std::to_string(frames) + "' × " + std::to_string(channels) + " channels needs at least " +
                   std::to_string(needed - 1) + " bytes of motion data, but only " + std::to_string(in.remaining()) +
                   " bytes follow (" + std::to_string(count_nonblank_lines(in.pos(), in.end())) + " frame lines)");

  motion::ChannelMatrix values(frames, channels);
  MotionScanner scan(in, header.skeleton, frames);
  for (int f = 0; f < frames; ++f) {
    if (!scan.next_line()) scan.truncated(f);
    scan.read_frame(f, values.data() + static_cast<std::ptrdiff_t>(f) * channels);
  }
  // Some exporters write more frame lines than they declare: keep the declared ones.
  std::vector<double> scratch(static_cast<std::size_t>(channels));
  int extra = 0;
  while (scan.next_line()) {
    scan.read_frame(frames + extra, scratch.data());
    if (extra == INT_MAX - frames - 1) break;  // only a file of more than 2^31 lines gets here
    ++extra;
  }
  if (extra > 0)
    warnings.push_back(std::to_string(extra) + " extra frame line(s) after the declared " + std::to_string(frames) +
                       " frames ignored");
  return values;
}

}  // namespace

motion::Clip parse_bvh(std::string_view text, std::string_view file_name, const ReadLimits& limits) {
  TextCursor in(check_text_content(text, file_name), file_name);
  BvhHeader header = parse_header(in, limits);
  motion::Clip clip;
  // After the motion: parse_motion first checks the declared size against the bytes that follow
  // (so the values cost at most 4 × the file), and the joint positions come later still.
  clip.values = parse_motion(in, header, clip.warnings);
  check_joint_frames(header.skeleton.joints.size(), header.frames, limits, file_name);
  clip.skeleton = std::move(header.skeleton);
  clip.frame_time = header.frame_time;
  clip.format = motion::Format::Bvh;
  clip.source = std::string(file_name);
  return clip;
}

motion::Clip read_bvh(const std::filesystem::path& path, const ReadLimits& limits) {
  const std::string text = read_text_file(path, limits.max_file_bytes);
  return parse_bvh(text, path.string(), limits);
}

motion::Skeleton parse_bvh_header(std::string_view text, std::string_view file_name, int& frames, double& frame_time,
                                  const ReadLimits& limits) {
  TextCursor in(check_text_content(text, file_name), file_name);
  BvhHeader header = parse_header(in, limits);
  frames = header.frames;
  frame_time = header.frame_time;
  return std::move(header.skeleton);
}

}  // namespace mocapkf::io
