#include "motion/skeleton.hpp"

#include <algorithm>
#include <array>

namespace mocapkf::motion {

namespace {
constexpr std::array<std::string_view, 6> kChannelNames{"Xposition", "Yposition", "Zposition",
                                                        "Xrotation", "Yrotation", "Zrotation"};
}

std::string_view to_string(ChannelKind c) { return kChannelNames[static_cast<int>(c)]; }

std::optional<ChannelKind> parse_channel_kind(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i)
    if (name == kChannelNames[i]) return static_cast<ChannelKind>(i);
  return std::nullopt;
}

int Joint::rotation_channel_count() const {
  return static_cast<int>(std::count_if(channels.begin(), channels.end(), is_rotation));
}
int Joint::position_channel_count() const { return static_cast<int>(channels.size()) - rotation_channel_count(); }

int Skeleton::channel_count() const {
  int n = 0;
  for (const Joint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}
int Skeleton::joint_count() const {
  return static_cast<int>(std::count_if(joints.begin(), joints.end(), [](const Joint& j) { return !j.end_site; }));
}
int Skeleton::end_site_count() const { return static_cast<int>(joints.size()) - joint_count(); }

int Skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].parent == joint) out.push_back(static_cast<int>(i));
  return out;
}

void Skeleton::assign_channel_columns() {
  int column = 0;
  for (Joint& j : joints) {
    j.first_channel = column;
    column += static_cast<int>(j.channels.size());
  }
}

std::string_view to_string(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Centimetre: return "cm";
    case LengthUnit::Metre: return "m";
    case LengthUnit::Inch: return "in";
    case LengthUnit::AsfInchOver045: return "in/0.45";
    case LengthUnit::Unknown: break;
  }
  return "unknown";
}

}  // namespace mocapkf::motion
