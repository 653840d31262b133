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

RoleBinding bind_roles(const Skeleton& skeleton, const RoleTable& table) {
  if (skeleton.joints.empty()) throw std::invalid_argument("skeleton has no joints to bind roles to");
  const FirstJoints first_joint = first_joints(skeleton);

  SchemeMatch best{"", {}, 0};
  best.joints.fill(-1);
  for (const std::string& scheme : table.schemes) {
    SchemeMatch m = match_scheme(first_joint, table, scheme);
    if (m.count > best.count) best = std::move(m);
  }

  RoleBinding binding;
  binding.scheme = best.scheme;
  binding.joints = best.joints;
  std::array<bool, kRoleCount> approximated{};
  auto at = [&](Role r) -> int& { return binding.joints[index(r)]; };
  auto stand_in = [&](Role r, int joint) {
    at(r) = joint;
    approximated[index(r)] = true;
  };

  if (at(Role::Hips) < 0) stand_in(Role::Hips, 0);  // joints are stored parents first
  const int hips = at(Role::Hips);
  auto head_end_site = [&] { return at(Role::Head) >= 0 ? first_child(skeleton, at(Role::Head), true) : -1; };
  if (at(Role::HeadTop) < 0) at(Role::HeadTop) = head_end_site();

  if (at(Role::Head) < 0 && at(Role::HeadTop) >= 0) {
    int j = parent_of(skeleton, at(Role::HeadTop));
    while (j >= 0 && skeleton.joints[static_cast<std::size_t>(j)].end_site) j = parent_of(skeleton, j);
    stand_in(Role::Head, j >= 0 ? j : hips);
  }

  if (at(Role::Spine1) < 0) {
    const int left = at(Role::LeftArm) >= 0 ? at(Role::LeftArm) : at(Role::LeftHand);
    const int right = at(Role::RightArm) >= 0 ? at(Role::RightArm) : at(Role::RightHand);
    const int head = at(Role::Head);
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
    stand_in(Role::Spine1, chosen >= 0 ? chosen : hips);
  }

  if (at(Role::Head) < 0) {
    // The deepest joint under Spine1 outside the arms' subtrees: the end of the neck chain.
    const int spine = at(Role::Spine1);
    const std::vector<char> under_spine = subtree(skeleton, spine);
    // The arms' chains and subtrees: a joint on an arm's chain or below it is no neck.
    std::vector<char> arm(skeleton.joints.size(), 0);
    for (Role r : {Role::LeftArm, Role::LeftHand, Role::RightArm, Role::RightHand}) {
      if (at(r) < 0) continue;
      const std::vector<char> above = chain(skeleton, at(r)), below = subtree(skeleton, at(r));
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
    stand_in(Role::Head, deepest);
  }
  if (at(Role::HeadTop) < 0) {
    const int tip = head_end_site();
    if (tip >= 0)
      at(Role::HeadTop) = tip;
    else
      stand_in(Role::HeadTop, at(Role::Head));
  }

  struct Limb {
    Role upper, lower;
    int anchor;
  };
  for (const Limb& limb : {Limb{Role::LeftUpLeg, Role::LeftFoot, hips}, Limb{Role::RightUpLeg, Role::RightFoot, hips},
                           Limb{Role::LeftArm, Role::LeftHand, at(Role::Spine1)},
                           Limb{Role::RightArm, Role::RightHand, at(Role::Spine1)}}) {
    const int upper = at(limb.upper), lower = at(limb.lower);
    if (upper >= 0 && lower >= 0) continue;
    if (upper < 0 && lower < 0) {
      stand_in(limb.upper, limb.anchor);
      stand_in(limb.lower, limb.anchor);
    } else if (upper < 0) {  // two joints up from the foot/hand: foot → knee → hip
      int j = lower;
      for (int step = 0; step < 2; ++step) {
        const int p = parent_of(skeleton, j);
        if (p < 0 || p == limb.anchor) break;
        j = p;
      }
      stand_in(limb.upper, j);
    } else {  // two joints down from the hip/shoulder along the first child
      int j = upper;
      for (int step = 0; step < 2; ++step) {
        const int c = first_child(skeleton, j, false);
        if (c < 0) break;
        j = c;
      }
      stand_in(limb.lower, j);
    }
  }

  for (std::size_t r = 0; r < approximated.size(); ++r)
    if (approximated[r])
      binding.approximated.push_back(std::string(kRoleNames[r]) + "=" +
                                     skeleton.joints[static_cast<std::size_t>(binding.joints[r])].name);
  return binding;
}

}  // namespace mocapkf::features
