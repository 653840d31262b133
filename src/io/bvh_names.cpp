#include "io/bvh_names.hpp"

#include <cstddef>
#include <unordered_set>

namespace mocapkf::io {

namespace {

bool is_word_char(char c) { return static_cast<unsigned char>(c) > ' ' && c != '{' && c != '}'; }

bool is_bvh_word(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!is_word_char(c)) return false;
  return true;
}

std::string as_bvh_word(const std::string& name, std::size_t index) {
  if (name.empty()) return "joint" + std::to_string(index);
  std::string out = name;
  for (char& c : out)
    if (!is_word_char(c)) c = '_';
  return out;
}

}  // namespace

std::vector<std::string> bvh_joint_names(const motion::Skeleton& skeleton) {
  const auto& joints = skeleton.joints;
  std::vector<std::string> out(joints.size());
  std::unordered_set<std::string> used;
  std::vector<std::size_t> pending;  // joints whose own name cannot be written as it is
  // Valid names first, so a joint already called `Left_Arm` keeps its name whatever its position.
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].end_site) continue;
    if (is_bvh_word(joints[j].name) && used.insert(joints[j].name).second)
      out[j] = joints[j].name;
    else
      pending.push_back(j);
  }
  for (std::size_t j : pending) {
    const std::string base = as_bvh_word(joints[j].name, j);
    std::string name = base;
    for (int suffix = 2; !used.insert(name).second; ++suffix) name = base + '_' + std::to_string(suffix);
    out[j] = std::move(name);
  }
  return out;
}

std::vector<RenamedJoint> bvh_renamed_joints(const motion::Skeleton& skeleton) {
  const std::vector<std::string> written = bvh_joint_names(skeleton);
  std::vector<RenamedJoint> out;
  for (std::size_t j = 0; j < written.size(); ++j)
    if (!skeleton.joints[j].end_site && written[j] != skeleton.joints[j].name)
      out.push_back(RenamedJoint{static_cast<int>(j), skeleton.joints[j].name, written[j]});
  return out;
}

}  // namespace mocapkf::io
