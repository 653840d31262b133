#include "features/roles.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace mocapkf::embedded {
std::string_view role_table();  // generated from src/features/roles.tsv (cmake/Embed.cmake)
}

namespace mocapkf::features {

namespace {

constexpr std::array<std::string_view, kRoleCount> kRoleNames{"Hips",      "LeftUpLeg", "LeftFoot", "RightUpLeg",
                                                              "RightFoot", "LeftArm",   "LeftHand", "RightArm",
                                                              "RightHand", "Head",      "HeadTop",  "Spine1"};

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::size_t index(Role role) { return static_cast<std::size_t>(role); }

using motion::Skeleton;

// Everything below runs in time linear in the joint count, whatever the skeleton's depth: a
// hostile file may nest 100,000 joints, and walking every joint's chain would be quadratic.
// Joints are stored parents first (parent < child), so one forward pass sees a parent first.

bool is_ancestor_or_self(const Skeleton& s, int ancestor, int joint) {
  for (int j = joint; j >= 0; j = s.joints[static_cast<std::size_t>(j)].parent) {
    if (j == ancestor) return true;
    if (j < ancestor) return false;  // parents come first: the chain has passed `ancestor`
  }
  return false;
}

// Per joint: 1 when `root` or one of its descendants.
std::vector<char> subtree(const Skeleton& s, int root) {
  std::vector<char> in(s.joints.size(), 0);
  if (root < 0) return in;
  in[static_cast<std::size_t>(root)] = 1;
  for (std::size_t j = static_cast<std::size_t>(root) + 1; j < s.joints.size(); ++j) {
    const int p = s.joints[j].parent;
    if (p >= 0 && in[static_cast<std::size_t>(p)]) in[j] = 1;
  }
  return in;
}

// Per joint: 1 when `joint` or one of its ancestors.
std::vector<char> chain(const Skeleton& s, int joint) {
  std::vector<char> on(s.joints.size(), 0);
  for (int j = joint; j >= 0; j = s.joints[static_cast<std::size_t>(j)].parent) on[static_cast<std::size_t>(j)] = 1;
  return on;
}

int common_ancestor(const Skeleton& s, int a, int b) {
  const std::vector<char> above_b = chain(s, b);
  for (int j = a; j >= 0; j = s.joints[static_cast<std::size_t>(j)].parent)
    if (above_b[static_cast<std::size_t>(j)]) return j;
  return -1;
}

int parent_of(const Skeleton& s, int j) { return s.joints[static_cast<std::size_t>(j)].parent; }

int first_child(const Skeleton& s, int j, bool end_site) {
  for (std::size_t i = 0; i < s.joints.size(); ++i)
    if (s.joints[i].parent == j && s.joints[i].end_site == end_site) return static_cast<int>(i);
  return -1;
}

// Depth of every joint (roots 0).
std::vector<int> depths(const Skeleton& s) {
  std::vector<int> d(s.joints.size(), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const int p = s.joints[j].parent;
    if (p >= 0) d[j] = d[static_cast<std::size_t>(p)] + 1;
  }
  return d;
}

// The joint of the best scheme's table names for each role, -1 where none is present.
struct SchemeMatch {
  std::string scheme;
  std::array<int, kRoleCount> joints;
  int count = 0;
};

// The first joint of each normalised name: any, and the first that is not an end site.
struct FirstJoint {
  int any = -1;
  int with_channels = -1;
};
using FirstJoints = std::unordered_map<std::string, FirstJoint>;

FirstJoints first_joints(const Skeleton& skeleton) {
  FirstJoints out;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    FirstJoint& f = out[normalise_joint_name(skeleton.joints[j].name)];
    if (f.any < 0) f.any = static_cast<int>(j);
    if (f.with_channels < 0 && !skeleton.joints[j].end_site) f.with_channels = static_cast<int>(j);
  }
  return out;
}

SchemeMatch match_scheme(const FirstJoints& first_joint, const RoleTable& table, const std::string& scheme) {
  SchemeMatch m{scheme, {}, 0};
  m.joints.fill(-1);
  for (const RoleEntry& e : table.entries) {
    if (e.scheme != scheme || m.joints[index(e.role)] >= 0) continue;
    // The first joint of that name; only the head top is an end site, every other role is a
    // joint with channels.
    const auto found = first_joint.find(normalise_joint_name(e.joint));
    if (found == first_joint.end()) continue;
    const int j = e.role == Role::HeadTop ? found->second.any : found->second.with_channels;
    if (j < 0) continue;
    m.joints[index(e.role)] = j;
    ++m.count;
  }
  return m;
}

}  // namespace

std::string_view to_string(Role role) { return kRoleNames[index(role)]; }

std::optional<Role> parse_role(std::string_view name) {
  for (std::size_t i = 0; i < kRoleNames.size(); ++i)
    if (kRoleNames[i] == name) return static_cast<Role>(i);
  return std::nullopt;
}

std::string normalise_joint_name(std::string_view name) {
  const auto colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out(name);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

RoleTable parse_role_table(std::string_view text, std::string_view source) {
  RoleTable table;
  int line_number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++line_number;
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;

    std::array<std::string_view, 3> fields;
    std::size_t count = 0;
    while (count < 3) {
      const auto tab = line.find('\t');
      fields[count++] = trim(line.substr(0, tab));
      if (tab == std::string_view::npos) {
        line = {};
        break;
      }
      line.remove_prefix(tab + 1);
    }
    const auto where = std::string(source) + ":" + std::to_string(line_number) + ": ";
    if (count != 3 || !trim(line).empty())
      throw std::invalid_argument(where + "expected 3 tab-separated fields (role, scheme, joint)");
    for (const auto& f : fields)
      if (f.empty()) throw std::invalid_argument(where + "empty field");
    const auto role = parse_role(fields[0]);
    if (!role) throw std::invalid_argument(where + "unknown role '" + std::string(fields[0]) + "'");
    table.entries.push_back({*role, std::string(fields[1]), std::string(fields[2])});
    if (std::find(table.schemes.begin(), table.schemes.end(), fields[1]) == table.schemes.end())
      table.schemes.emplace_back(fields[1]);
  }
  return table;
}

const RoleTable& default_role_table() {
  static const RoleTable table = parse_role_table(embedded::role_table(), "roles.tsv");
  return table;
}

namespace {

// A binding being completed: the joints the table named, and stand-ins, each marked approximated.
class PartialBinding {
 public:
  explicit PartialBinding(SchemeMatch best) {
    binding_.scheme = std::move(best.scheme);
    binding_.joints = best.joints;
  }
  int& at(Role r) { return binding_.joints[index(r)]; }
  void stand_in(Role r, int joint) {
    at(r) = joint;
    approximated_[index(r)] = true;
  }
  // The binding, with "Role=joint" for each stand-in.
  RoleBinding finish(const Skeleton& skeleton) && {
    for (std::size_t r = 0; r < approximated_.size(); ++r)
      if (approximated_[r])
        binding_.approximated.push_back(std::string(kRoleNames[r]) + "=" +
                                        skeleton.joints[static_cast<std::size_t>(binding_.joints[r])].name);
    return std::move(binding_);
  }

 private:
  RoleBinding binding_;
  std::array<bool, kRoleCount> approximated_{};
};

// The scheme of the table that names the most roles of this skeleton.
SchemeMatch best_scheme(const Skeleton& skeleton, const RoleTable& table) {
  const FirstJoints first_joint = first_joints(skeleton);
  SchemeMatch best{"", {}, 0};
  best.joints.fill(-1);
  for (const std::string& scheme : table.schemes) {
    SchemeMatch m = match_scheme(first_joint, table, scheme);
    if (m.count > best.count) best = std::move(m);
  }
  return best;
}

int head_end_site(const Skeleton& skeleton, PartialBinding& b) {
  return b.at(Role::Head) >= 0 ? first_child(skeleton, b.at(Role::Head), true) : -1;
}

// A head top found but no head: the first joint above the top that is not an end site.
void head_below_top(const Skeleton& skeleton, PartialBinding& b, int hips) {
  if (b.at(Role::Head) >= 0 || b.at(Role::HeadTop) < 0) return;
  int j = parent_of(skeleton, b.at(Role::HeadTop));
  while (j >= 0 && skeleton.joints[static_cast<std::size_t>(j)].end_site) j = parent_of(skeleton, j);
  b.stand_in(Role::Head, j >= 0 ? j : hips);
}

// No chest: where the two arms meet (if that is on the way to the head), else halfway up to the head.
void stand_in_spine(const Skeleton& skeleton, PartialBinding& b, int hips) {
  if (b.at(Role::Spine1) >= 0) return;
  const int left = b.at(Role::LeftArm) >= 0 ? b.at(Role::LeftArm) : b.at(Role::LeftHand);
  const int right = b.at(Role::RightArm) >= 0 ? b.at(Role::RightArm) : b.at(Role::RightHand);
  const int head = b.at(Role::Head);
  int chosen = -1;
  if (left >= 0 && right >= 0) {
    const int shoulders = common_ancestor(skeleton, left, right);
    if (shoulders >= 0 && shoulders != hips &&
        (head < 0 || (shoulders != head && is_ancestor_or_self(skeleton, shoulders, head))))
      chosen = shoulders;
  }
  if (chosen < 0 && head >= 0) {
    std::vector<int> between;  // Head's ancestors below Hips, nearest to the head first
    for (int j = parent_of(skeleton, head); j >= 0 && j != hips; j = parent_of(skeleton, j)) between.push_back(j);
    chosen = between.empty() ? hips : between[between.size() / 2];
  }
  b.stand_in(Role::Spine1, chosen >= 0 ? chosen : hips);
}

// No head: the deepest joint under Spine1 outside the arms' subtrees, the end of the neck chain.
void stand_in_head(const Skeleton& skeleton, PartialBinding& b) {
  if (b.at(Role::Head) >= 0) return;
  const int spine = b.at(Role::Spine1);
  const std::vector<char> under_spine = subtree(skeleton, spine);
  // The arms' chains and subtrees: a joint on an arm's chain or below it is no neck.
  std::vector<char> arm(skeleton.joints.size(), 0);
  for (Role r : {Role::LeftArm, Role::LeftHand, Role::RightArm, Role::RightHand}) {
    if (b.at(r) < 0) continue;
    const std::vector<char> above = chain(skeleton, b.at(r)), below = subtree(skeleton, b.at(r));
    for (std::size_t j = 0; j < arm.size(); ++j) arm[j] |= above[j] | below[j];
  }
  const std::vector<int> depth = depths(skeleton);
  int deepest = spine, deepest_depth = -1;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const int ji = static_cast<int>(j);
    if (skeleton.joints[j].end_site || !under_spine[j]) continue;
    if (arm[j] && ji != spine) continue;
    const int d = depth[j];
    if (d > deepest_depth) {
      deepest = ji;
      deepest_depth = d;
    }
  }
  b.stand_in(Role::Head, deepest);
}

// No head top: the head's end site, else the head itself.
void stand_in_head_top(const Skeleton& skeleton, PartialBinding& b) {
  if (b.at(Role::HeadTop) >= 0) return;
  const int tip = head_end_site(skeleton, b);
  if (tip >= 0)
    b.at(Role::HeadTop) = tip;
  else
    b.stand_in(Role::HeadTop, b.at(Role::Head));
}

// A limb missing one end takes the joint two steps along from the other; missing both, its anchor.
void stand_in_limbs(const Skeleton& skeleton, PartialBinding& b, int hips) {
  struct Limb {
    Role upper, lower;
    int anchor;
  };
  const int chest = b.at(Role::Spine1);
  for (const Limb& limb : {Limb{Role::LeftUpLeg, Role::LeftFoot, hips}, Limb{Role::RightUpLeg, Role::RightFoot, hips},
                           Limb{Role::LeftArm, Role::LeftHand, chest}, Limb{Role::RightArm, Role::RightHand, chest}}) {
    const int upper = b.at(limb.upper), lower = b.at(limb.lower);
    if (upper >= 0 && lower >= 0) continue;
    if (upper < 0 && lower < 0) {
      b.stand_in(limb.upper, limb.anchor);
      b.stand_in(limb.lower, limb.anchor);
    } else if (upper < 0) {  // two joints up from the foot/hand: foot → knee → hip
      int j = lower;
      for (int step = 0; step < 2; ++step) {
        const int p = parent_of(skeleton, j);
        if (p < 0 || p == limb.anchor) break;
        j = p;
      }
      b.stand_in(limb.upper, j);
    } else {  // two joints down from the hip/shoulder along the first child
      int j = upper;
      for (int step = 0; step < 2; ++step) {
        const int c = first_child(skeleton, j, false);
        if (c < 0) break;
        j = c;
      }
      b.stand_in(limb.lower, j);
    }
  }
}

}  // namespace

RoleBinding bind_roles(const Skeleton& skeleton, const RoleTable& table) {
  if (skeleton.joints.empty()) throw std::invalid_argument("skeleton has no joints to bind roles to");
  PartialBinding b(best_scheme(skeleton, table));
  // In this order: each stand-in may use the ones before it.
  if (b.at(Role::Hips) < 0) b.stand_in(Role::Hips, 0);  // joints are stored parents first
  const int hips = b.at(Role::Hips);
  if (b.at(Role::HeadTop) < 0) b.at(Role::HeadTop) = head_end_site(skeleton, b);
  head_below_top(skeleton, b, hips);
  stand_in_spine(skeleton, b, hips);
  stand_in_head(skeleton, b);
  stand_in_head_top(skeleton, b);
  stand_in_limbs(skeleton, b, hips);
  return std::move(b).finish(skeleton);
}

}  // namespace mocapkf::features
