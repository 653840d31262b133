#pragma once
// Hand-made skeletons and clips for the eval and optimal/budget tests and the eval benchmark.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::testing {

using mocapkf::motion::ChannelKind;
using mocapkf::motion::ChannelMatrix;
using mocapkf::motion::Clip;
using mocapkf::motion::Joint;
using mocapkf::motion::Skeleton;

// Rotation channels compose in file order (the BVH rule).
inline Joint joint(std::string name, int parent, Eigen::Vector3d offset, std::vector<ChannelKind> channels) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.channels = std::move(channels);
  for (std::size_t c = 0; c < j.channels.size(); ++c)
    if (mocapkf::motion::is_rotation(j.channels[c])) j.rotation_order.push_back(static_cast<std::uint8_t>(c));
  j.end_site = j.channels.empty() && parent >= 0;
  return j;
}

inline Clip clip(std::vector<Joint> joints, ChannelMatrix values, double unit_to_cm = 0.0) {
  Clip c;
  c.skeleton.joints = std::move(joints);
  c.skeleton.assign_channel_columns();
  c.skeleton.unit_to_cm = unit_to_cm;
  c.values = std::move(values);
  c.source = "hand-made";
  return c;
}

// The CMU MotionBuilder body: 31 joints (Hips with 6 channels, 30 with Z Y X rotations), 7 end
// sites, 96 channels; offsets roughly a 1.74 m person in the CMU unit (inch / 0.45 = 5.64 cm).
inline std::vector<Joint> cmu_like_joints() {
  using CK = ChannelKind;
  const std::vector<CK> rot{CK::Zrotation, CK::Yrotation, CK::Xrotation};
  const std::vector<CK> root{CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation};
  std::vector<Joint> j;
  auto add = [&](const std::string& name, int parent, double x, double y, double z, bool end = false) {
    j.push_back(joint(name, parent, {x, y, z}, end ? std::vector<CK>{} : rot));
    return static_cast<int>(j.size()) - 1;
  };
  j.push_back(joint("Hips", -1, {0, 0, 0}, root));
  for (int side : {1, -1}) {
    const std::string s = side > 0 ? "Left" : "Right";
    int p = add(side > 0 ? "LHipJoint" : "RHipJoint", 0, side * 1.2, -1.0, 0.7);
    p = add(s + "UpLeg", p, side * 1.4, -3.8, 0.0);
    p = add(s + "Leg", p, 0.0, -7.2, 0.0);
    p = add(s + "Foot", p, 0.0, -7.4, 0.0);
    p = add(s + "ToeBase", p, 0.0, -0.3, 2.2);
    add(s + "ToeEnd", p, 0.0, 0.0, 1.0, true);
  }
  int p = add("LowerBack", 0, 0.0, 0.8, -0.1);
  p = add("Spine", p, 0.0, 2.0, 0.0);
  const int spine1 = add("Spine1", p, 0.0, 2.0, 0.0);
  p = add("Neck", spine1, 0.0, 1.8, 0.0);
  p = add("Neck1", p, 0.0, 1.5, 0.0);
  p = add("Head", p, 0.0, 1.5, 0.0);
  add("HeadEnd", p, 0.0, 1.5, 0.0, true);
  for (int side : {1, -1}) {
    const std::string s = side > 0 ? "Left" : "Right";
    p = add(s + "Shoulder", spine1, side * 1.0, 1.6, 0.0);
    p = add(s + "Arm", p, side * 3.2, 0.0, 0.0);
    p = add(s + "ForeArm", p, side * 5.0, 0.0, 0.0);
    const int hand = add(s + "Hand", p, side * 4.0, 0.0, 0.0);
    p = add(s + "FingerBase", hand, side * 0.5, 0.0, 0.0);
    p = add(s + "HandIndex1", p, side * 0.6, 0.0, 0.0);
    add(s + "IndexEnd", p, side * 0.5, 0.0, 0.0, true);
    p = add(side > 0 ? "LThumb" : "RThumb", hand, side * 0.4, 0.0, 0.4);
    add(s + "ThumbEnd", p, side * 0.5, 0.0, 0.3, true);
  }
  return j;
}

// Smooth motion on the CMU-like body: every rotation a sum of two sinusoids (0.2–1.5 Hz at
// 120 fps, up to ±60°), stored wrapped into (−180°, 180°] like a file; the root walks forward.
inline Clip cmu_like_clip(int frames, unsigned seed, double unit_to_cm = 2.54 / 0.45) {
  std::vector<Joint> joints = cmu_like_joints();
  int channels = 0;
  for (const Joint& j : joints) channels += static_cast<int>(j.channels.size());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> amplitude(2.0, 30.0), frequency(0.2, 1.5), phase(0.0, 6.283185307179586);
  ChannelMatrix v(frames, channels);
  for (int c = 0; c < channels; ++c) {
    const double a1 = amplitude(rng), a2 = amplitude(rng), f1 = frequency(rng), f2 = frequency(rng);
    const double p1 = phase(rng), p2 = phase(rng), base = c == 3 ? 170.0 : 0.0;  // root yaw near ±180°
    for (int t = 0; t < frames; ++t) {
      const double s = t / 120.0;
      double x = base + a1 * std::sin(6.283185307179586 * f1 * s + p1) + a2 * std::sin(6.283185307179586 * f2 * s + p2);
      if (c == 0) x = 20.0 * s;               // walking forward, file units
      if (c == 1) x = 17.0 + 0.2 * x / 30.0;  // hip height with a small bob
      if (c == 2) x = 0.1 * x;
      if (c >= 3) x = x - 360.0 * std::ceil((x - 180.0) / 360.0);
      v(t, c) = x;
    }
  }
  return clip(std::move(joints), std::move(v), unit_to_cm);
}

}  // namespace mocapkf::testing
