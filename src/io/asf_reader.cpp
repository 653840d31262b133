// Acclaim ASF skeleton reader. Conventions (docs/asf_amc.md): a joint sits at the start of its
// bone; its offset is the parent bone's direction·length; its axis C is the ASF `axis` rotation;
// dofs apply in the order listed about the bone's axes, so `dof rx ry rz` composes Rz·Ry·Rx and
// the local rotation is C·(Rz·Ry·Rx)·C⁻¹, as the CMU reference player (mocapPlayer) draws it.
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/asf_amc.hpp"
#include "io/asf_amc_text.hpp"
#include "io/parse_error.hpp"
#include "io/text_file.hpp"

namespace mocapkf::io {

namespace {

using motion::Axis;
using motion::ChannelKind;
using Kind = ParseError::Kind;
using namespace detail;

struct Bone {
  std::string name;
  int line = 0;  // line of its `begin`
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0.0;
  bool has_direction = false;
  bool has_length = false;
  Eigen::Vector3d axis_angles = Eigen::Vector3d::Zero();      // x, y, z in the file's angle unit
  std::array<Axis, 3> axis_order{Axis::X, Axis::Y, Axis::Z};  // application order
  std::vector<ChannelKind> dofs;
  int parent = -2;  // bone index; -1 the root; -2 not attached by :hierarchy
  std::vector<int> children;
};

enum class Section { None, Units, Documentation, Root, Bonedata, Hierarchy };

// `axis_order` lists the axes in application order (about fixed axes), so "XYZ" is Rz·Ry·Rx.
Eigen::Matrix3d compose_fixed_axes(const Eigen::Vector3d& angles_rad, const std::array<Axis, 3>& axis_order) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (Axis a : axis_order) r = motion::axis_rotation(a, angles_rad[static_cast<int>(a)]) * r;
  return r;
}

// Rotation channels applied in the order listed: the composition is the reverse of the list.
std::vector<std::uint8_t> reverse_rotation_order(const std::vector<ChannelKind>& channels) {
  std::vector<std::uint8_t> order;
  for (std::size_t i = channels.size(); i-- > 0;)
    if (motion::is_rotation(channels[i])) order.push_back(static_cast<std::uint8_t>(i));
  return order;
}

class AsfParser {
 public:
  AsfParser(std::string_view text, std::string_view file_name, const ReadLimits& limits)
      : text_(text), file_(file_name), limits_(limits), lines_(text, '#') {}

  motion::Skeleton parse() {
    check_text(text_, file_);
    std::string_view line;
    while (lines_.next(line)) {
      Tokens tokens(line, true);
      std::string_view first;
      if (!tokens.next(first)) continue;
      if (first.front() == ':') {
        keyword(first, tokens);
        continue;
      }
      switch (section_) {
        case Section::None:
          fail(Kind::Syntax, tokens.column(), "expected a ':keyword', found '" + std::string(first) + "'");
        case Section::Documentation: break;
        case Section::Units: unit_line(first, tokens); break;
        case Section::Root: root_line(first, tokens); break;
        case Section::Bonedata: bone_line(first, tokens); break;
        case Section::Hierarchy: hierarchy_line(first, tokens); break;
      }
    }
    finish_section();
    if (root_line_ == 0) fail_at(Kind::Syntax, 0, 0, "no :root section");
    return build();
  }

 private:
  [[noreturn]] void fail(Kind kind, int column, const std::string& detail) const {
    throw ParseError(kind, std::string(file_), lines_.line_number(), column, detail);
  }
  [[noreturn]] void fail_at(Kind kind, int line, int column, const std::string& detail) const {
    throw ParseError(kind, std::string(file_), line, column, detail);
  }

  // The next token, which `what` describes in the error if it is missing.
  std::string_view token(Tokens& tokens, std::string_view what) const {
    std::string_view t;
    if (!tokens.next(t)) fail(Kind::Syntax, 0, "expected " + std::string(what) + " at the end of the line");
    return t;
  }
  double number(Tokens& tokens, std::string_view what) const {
    const std::string_view t = token(tokens, what);
    double value = 0;
    bool finite = false;
    if (!parse_number(t, value, finite) || !finite)
      fail(Kind::BadNumber, tokens.column(),
           "expected " + std::string(what) + " (a finite number), found '" + std::string(t) + "'");
    return value;
  }
  Eigen::Vector3d vector3(Tokens& tokens, std::string_view what) const {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = number(tokens, what);
    return v;
  }
  void line_done(Tokens& tokens) const {
    std::string_view extra;
    if (tokens.next(extra)) fail(Kind::Syntax, tokens.column(), "unexpected '" + std::string(extra) + "'");
  }
  double angle_to_rad(double a) const { return radians_ ? a : motion::deg_to_rad(a); }

  std::array<Axis, 3> axis_order(Tokens& tokens) const {
    const std::string_view t = token(tokens, "a rotation order such as XYZ");
    std::array<Axis, 3> order{};
    bool seen[3] = {false, false, false};
    bool ok = t.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      const char c = static_cast<char>(t[i] | 0x20);
      const int a = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
      ok = a >= 0 && !seen[a];
      if (ok) {
        seen[a] = true;
        order[i] = static_cast<Axis>(a);
      }
    }
    if (!ok)
      fail(Kind::Syntax, tokens.column(),
           "expected a rotation order (a permutation of XYZ), found '" + std::string(t) + "'");
    return order;
  }

  // rx ry rz tx ty tz in any case; `l` (bone length) is not supported.
  ChannelKind channel(std::string_view t, int column, const std::vector<ChannelKind>& so_far) const {
    static constexpr std::array<std::string_view, 6> kNames{"tx", "ty", "tz", "rx", "ry", "rz"};
    for (std::size_t i = 0; i < kNames.size(); ++i) {
      if (!iequals(t, kNames[i])) continue;
      const auto kind = static_cast<ChannelKind>(i);
      for (ChannelKind c : so_far)
        if (c == kind) fail(Kind::UnknownChannel, column, "dof '" + std::string(t) + "' listed twice");
      return kind;
    }
    if (iequals(t, "l"))
      fail(Kind::UnknownChannel, column, "the bone-length dof 'l' is not supported (only rx ry rz tx ty tz)");
    fail(Kind::UnknownChannel, column, "unknown dof '" + std::string(t) + "' (expected rx ry rz tx ty tz)");
  }

  void keyword(std::string_view word, Tokens& tokens) {
    finish_section();
    const int column = tokens.column();
    if (word == ":version" || word == ":name") {
      section_ = Section::None;  // values are informative only
    } else if (word == ":units") {
      section_ = Section::Units;
      line_done(tokens);
    } else if (word == ":documentation") {
      section_ = Section::Documentation;  // free text until the next keyword line
    } else if (word == ":root") {
      if (root_line_ != 0)
        fail(Kind::MultipleRoots, column,
             "second :root section (the first is at line " + std::to_string(root_line_) + ")");
      root_line_ = lines_.line_number();
      section_ = Section::Root;
      line_done(tokens);
    } else if (word == ":bonedata") {
      section_ = Section::Bonedata;
      line_done(tokens);
    } else if (word == ":hierarchy") {
      section_ = Section::Hierarchy;
      line_done(tokens);
    } else {
      fail(Kind::Syntax, column, "unknown keyword '" + std::string(word) + "'");
    }
  }

  // Called when a section ends (next keyword or end of file): a bone or hierarchy block left open.
  void finish_section() {
    if (limits_left_ > 0)
      fail(Kind::Syntax, 0,
           "limits of bone '" + current().name + "' end early: " + std::to_string(limits_left_) + " values missing");
    if (in_bone_) fail_at(Kind::Syntax, bones_.back().line, 0, "bone 'begin' without 'end'");
    if (in_hierarchy_) fail_at(Kind::Syntax, hierarchy_line_, 0, ":hierarchy 'begin' without 'end'");
  }

  void unit_line(std::string_view key, Tokens& tokens) {
    if (key == "mass") {
      number(tokens, "the mass unit");
    } else if (key == "length") {
      length_unit_ = number(tokens, "the length unit");
    } else if (key == "angle") {
      const std::string_view t = token(tokens, "deg or rad");
      if (iequals(t, "deg"))
        radians_ = false;
      else if (iequals(t, "rad"))
        radians_ = true;
      else
        fail(Kind::Syntax, tokens.column(), "expected angle deg or rad, found '" + std::string(t) + "'");
    } else {
      fail(Kind::Syntax, tokens.column(), "unknown unit '" + std::string(key) + "' (expected mass, length, angle)");
    }
    line_done(tokens);
  }

  void root_line(std::string_view key, Tokens& tokens) {
    if (key == "order") {
      root_channels_.clear();
      std::string_view t;
      while (tokens.next(t)) root_channels_.push_back(channel(t, tokens.column(), root_channels_));
      if (root_channels_.empty()) fail(Kind::Syntax, 0, "root order lists no channels");
    } else if (key == "axis") {
      root_axis_order_ = axis_order(tokens);
    } else if (key == "position") {
      root_position_ = vector3(tokens, "a root position value");
    } else if (key == "orientation") {
      root_orientation_ = vector3(tokens, "a root orientation angle");
    } else {
      fail(Kind::Syntax, tokens.column(), "unknown :root field '" + std::string(key) + "'");
    }
    line_done(tokens);
  }

  Bone& current() { return bones_.back(); }

  void bone_line(std::string_view key, Tokens& tokens) {
    if (limits_left_ > 0) {  // a continuation line of `limits`
      limit_values(key, tokens);
      return;
    }
    if (!in_bone_) {
      if (key != "begin")
        fail(Kind::Syntax, tokens.column(), "expected 'begin' of a bone, found '" + std::string(key) + "'");
      line_done(tokens);
      // The root and an end site per leaf come on top of the bones: keep the joint total in bounds.
      if (static_cast<std::int64_t>(bones_.size()) + 1 >= limits_.max_joints / 2)
        fail(Kind::TooLarge, tokens.column(),
             "more than " + std::to_string(limits_.max_joints / 2 - 1) + " bones (half the joint limit of " +
                 std::to_string(limits_.max_joints) + ", End Sites included): raise it with --max-joints");
      bones_.emplace_back();
      current().line = lines_.line_number();
      in_bone_ = true;
      return;
    }
    Bone& bone = current();
    if (key == "end") {
      line_done(tokens);
      end_bone();
      return;
    }
    if (key == "id") {
      token(tokens, "the bone id");
    } else if (key == "name") {
      const std::string_view name = token(tokens, "the bone name");
      if (name.size() > limits_.max_name_bytes)
        fail(Kind::TooLarge, tokens.column(),
             "bone name of " + std::to_string(name.size()) + " bytes is longer than the limit of " +
                 std::to_string(limits_.max_name_bytes) + " bytes (raise it with --max-name-bytes)");
      bone.name = std::string(name);
      if (bone.name == "root") fail(Kind::DuplicateJoint, tokens.column(), "a bone may not be named 'root'");
      if (!bone_index_.emplace(bone.name, static_cast<int>(bones_.size()) - 1).second)
        fail(Kind::DuplicateJoint, tokens.column(), "second bone named '" + bone.name + "'");
    } else if (key == "direction") {
      bone.direction = vector3(tokens, "a direction component");
      bone.has_direction = true;
    } else if (key == "length") {
      bone.length = number(tokens, "the bone length");
      bone.has_length = true;
    } else if (key == "axis") {
      bone.axis_angles = vector3(tokens, "an axis angle");
      bone.axis_order = axis_order(tokens);
    } else if (key == "dof") {
      bone.dofs.clear();
      std::string_view t;
      while (tokens.next(t)) bone.dofs.push_back(channel(t, tokens.column(), bone.dofs));
    } else if (key == "limits") {
      if (bone.dofs.empty()) fail(Kind::Syntax, tokens.column(), "limits without a preceding dof line");
      limits_left_ = 2 * static_cast<int>(bone.dofs.size());
      limit_values({}, tokens);
      return;
    } else if (key == "bodymass" || key == "cofmass") {
      number(tokens, key);
    } else {
      fail(Kind::Syntax, tokens.column(), "unknown bone field '" + std::string(key) + "'");
    }
    line_done(tokens);
  }

  // Limits are (min max) pairs, one per dof, possibly over several lines; ±inf is allowed.
  void limit_values(std::string_view first, Tokens& tokens) {
    std::string_view t = first;
    int column = tokens.column();
    for (bool have = !t.empty(); have || tokens.next(t); have = false) {
      if (!have) column = tokens.column();
      double value = 0;
      bool finite = false;
      if (limits_left_ == 0) fail(Kind::Syntax, column, "more limits than dofs at '" + std::string(t) + "'");
      if (!parse_number(t, value, finite))
        // A word opening a continuation line means the limits list simply stopped early.
        fail(have ? Kind::Syntax : Kind::BadNumber, column,
             "expected a limit value, found '" + std::string(t) + "' (" + std::to_string(limits_left_) +
                 " limit values of bone '" + current().name + "' still missing)");
      --limits_left_;
    }
  }

  void end_bone() {
    in_bone_ = false;
    const Bone& bone = current();
    const auto missing = [&](const char* field) {
      fail_at(Kind::Syntax, bone.line, 0,
              "bone" + (bone.name.empty() ? std::string() : " '" + bone.name + "'") + " has no '" + field + "'");
    };
    if (bone.name.empty()) missing("name");
    if (!bone.has_direction) missing("direction");
    if (!bone.has_length) missing("length");
  }

  void hierarchy_line(std::string_view first, Tokens& tokens) {
    if (!in_hierarchy_) {
      if (first != "begin")
        fail(Kind::Syntax, tokens.column(), "expected 'begin' of :hierarchy, found '" + std::string(first) + "'");
      line_done(tokens);
      in_hierarchy_ = true;
      hierarchy_line_ = lines_.line_number();
      return;
    }
    if (first == "end") {
      line_done(tokens);
      in_hierarchy_ = false;
      return;
    }
    const int parent = first == "root" ? -1 : bone_named(first, tokens.column());
    std::string_view child_name;
    while (tokens.next(child_name)) {
      if (child_name == "root") fail(Kind::Syntax, tokens.column(), "the root cannot be a child");
      const int child = bone_named(child_name, tokens.column());
      Bone& bone = bones_[static_cast<std::size_t>(child)];
      if (bone.parent != -2) fail(Kind::Syntax, tokens.column(), "bone '" + bone.name + "' already has a parent");
      if (child == parent) fail(Kind::Syntax, tokens.column(), "bone '" + bone.name + "' is its own parent");
      bone.parent = parent;
      (parent < 0 ? root_children_ : bones_[static_cast<std::size_t>(parent)].children).push_back(child);
    }
  }

  int bone_named(std::string_view name, int column) const {
    const auto it = bone_index_.find(std::string(name));
    if (it == bone_index_.end())
      fail(Kind::Syntax, column, ":hierarchy names bone '" + std::string(name) + "' that :bonedata does not define");
    return it->second;
  }

  motion::Joint bone_joint(const Bone& bone, int parent_joint, const Eigen::Vector3d& offset) const {
    motion::Joint joint;
    joint.name = bone.name;
    joint.parent = parent_joint;
    joint.offset = offset;
    joint.channels = bone.dofs;
    joint.rotation_order = reverse_rotation_order(bone.dofs);
    const Eigen::Vector3d rad(angle_to_rad(bone.axis_angles.x()), angle_to_rad(bone.axis_angles.y()),
                              angle_to_rad(bone.axis_angles.z()));
    joint.axis = Eigen::Quaterniond(compose_fixed_axes(rad, bone.axis_order));
    return joint;
  }

  motion::Skeleton build() const {
    motion::Skeleton skeleton;
    motion::Joint root;
    root.name = "root";
    root.offset = root_position_;
    root.channels = root_channels_;
    root.rotation_order = reverse_rotation_order(root_channels_);
    const Eigen::Vector3d rad(angle_to_rad(root_orientation_.x()), angle_to_rad(root_orientation_.y()),
                              angle_to_rad(root_orientation_.z()));
    root.axis = Eigen::Quaterniond(compose_fixed_axes(rad, root_axis_order_));
    skeleton.joints.push_back(std::move(root));

    // Depth first, children in :hierarchy order; an explicit stack so deep chains cannot overflow.
    struct Pending {
      int bone;
      int parent_joint;
    };
    std::vector<Pending> stack;
    for (auto it = root_children_.rbegin(); it != root_children_.rend(); ++it) stack.push_back({*it, 0});
    std::vector<bool> placed(bones_.size(), false);
    while (!stack.empty()) {
      const Pending next = stack.back();
      stack.pop_back();
      const Bone& bone = bones_[static_cast<std::size_t>(next.bone)];
      placed[static_cast<std::size_t>(next.bone)] = true;
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // children of the root start at its origin
      if (bone.parent >= 0) {
        const Bone& parent = bones_[static_cast<std::size_t>(bone.parent)];
        offset = parent.direction * parent.length;
      }
      skeleton.joints.push_back(bone_joint(bone, next.parent_joint, offset));
      const int joint = static_cast<int>(skeleton.joints.size()) - 1;
      if (bone.children.empty()) {
        motion::Joint tip;
        tip.name = bone.name + "_End";
        tip.parent = joint;
        tip.offset = bone.direction * bone.length;
        tip.end_site = true;
        skeleton.joints.push_back(std::move(tip));
      }
      for (auto it = bone.children.rbegin(); it != bone.children.rend(); ++it) stack.push_back({*it, joint});
    }
    for (std::size_t b = 0; b < bones_.size(); ++b)
      if (!placed[b])
        fail_at(Kind::Syntax, bones_[b].line, 0,
                "bone '" + bones_[b].name + "' is not connected to the root by :hierarchy");

    skeleton.assign_channel_columns();
    if (std::abs(length_unit_ - 0.45) < 1e-9) {
      skeleton.unit = motion::LengthUnit::AsfInchOver045;
      skeleton.unit_to_cm = 2.54 / 0.45;
    }
    return skeleton;
  }

  std::string_view text_;
  std::string_view file_;
  const ReadLimits& limits_;
  LineReader lines_;
  Section section_ = Section::None;

  double length_unit_ = 1.0;
  bool radians_ = false;

  int root_line_ = 0;
  std::vector<ChannelKind> root_channels_;
  std::array<Axis, 3> root_axis_order_{Axis::X, Axis::Y, Axis::Z};
  Eigen::Vector3d root_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d root_orientation_ = Eigen::Vector3d::Zero();

  std::vector<Bone> bones_;
  std::unordered_map<std::string, int> bone_index_;
  bool in_bone_ = false;
  int limits_left_ = 0;

  std::vector<int> root_children_;
  bool in_hierarchy_ = false;
  int hierarchy_line_ = 0;
};

}  // namespace

motion::Skeleton parse_asf(std::string_view text, std::string_view file_name, const ReadLimits& limits) {
  return AsfParser(text, file_name, limits).parse();
}

motion::Skeleton read_asf(const std::filesystem::path& path, const ReadLimits& limits) {
  const std::string text = read_text_file(path, limits.max_file_bytes);
  return parse_asf(text, path.string(), limits);
}

}  // namespace mocapkf::io
