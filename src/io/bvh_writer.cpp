// BVH writer: the standard layout (tab indentation, one frame per line). Joints whose rotation a
// BVH cannot state directly are rewritten as three ZYX rotation channels holding the same local
// rotation, so forward kinematics of the written file equals that of the clip.
#include <array>
#include <charconv>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/bvh.hpp"
#include "io/bvh_names.hpp"
#include "io/text_file.hpp"
#include "motion/fk.hpp"
#include "motion/rotation.hpp"

namespace mocapkf::io {

namespace {

using motion::ChannelKind;
using motion::Joint;

constexpr motion::EulerOrder kWrittenOrder{{motion::Axis::Z, motion::Axis::Y, motion::Axis::X}};

// True when the joint's own channels already say what its rotation is in BVH terms: no ASF axis,
// exactly three rotation channels on distinct axes, composed in the order they are listed.
bool bvh_expressible(const Joint& joint) {
  if (!joint.axis.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs())) return false;
  std::vector<std::uint8_t> file_order;
  int axes_seen = 0;
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    if (!motion::is_rotation(joint.channels[c])) continue;
    const int bit = 1 << static_cast<int>(motion::axis_of(joint.channels[c]));
    if (axes_seen & bit) return false;
    axes_seen |= bit;
    file_order.push_back(static_cast<std::uint8_t>(c));
  }
  return file_order.size() == 3 && file_order == joint.rotation_order;
}

// One joint as written: its channels, and whether the rotation ones are recomputed.
struct WrittenJoint {
  int joint = 0;
  bool convert = false;
  std::vector<ChannelKind> channels;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();  // last written angles (radians), for continuity
  bool has_previous = false;
};

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round-trip
  out.append(buffer, result.ptr);
}

// Fixed notation with `decimals` digits after the point (decimals < 0: shortest round trip).
void append_motion_value(std::string& out, double value, int decimals) {
  if (decimals < 0) return append_number(out, value);
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) return append_number(out, value);  // huge magnitudes: fall back
  out.append(buffer, result.ptr);
}

void append_number(std::string& out, double value, int significant_digits) {
  char buffer[40];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, significant_digits);
  out.append(buffer, result.ptr);
}

// `angle` plus the multiple of 2π that brings it nearest to `reference`.
double nearest_turn(double angle, double reference) {
  constexpr double kTurn = 2.0 * motion::kPi;
  return angle + kTurn * std::round((reference - angle) / kTurn);
}

// Of the two ZYX angle triples of one rotation, the one nearest the previous frame's angles, so
// written curves do not jump by 360° or flip between the equivalent solutions.
Eigen::Vector3d continuous_angles(const Eigen::Vector3d& angles, const Eigen::Vector3d& previous) {
  const Eigen::Vector3d other(angles[0] + motion::kPi, motion::kPi - angles[1], angles[2] + motion::kPi);
  Eigen::Vector3d best = angles;
  double best_distance = INFINITY;
  for (const Eigen::Vector3d& candidate : {angles, other}) {
    Eigen::Vector3d unwrapped;
    for (int i = 0; i < 3; ++i) unwrapped[i] = nearest_turn(candidate[i], previous[i]);
    const double distance = (unwrapped - previous).squaredNorm();
    if (distance < best_distance) {
      best_distance = distance;
      best = unwrapped;
    }
  }
  return best;
}

class BvhWriter {
 public:
  BvhWriter(const motion::Clip& clip, std::ostream& out)
      : clip_(clip), out_(out), names_(bvh_joint_names(clip.skeleton)) {
    const auto& joints = clip.skeleton.joints;
    if (joints.empty()) throw std::invalid_argument("write_bvh: the skeleton has no joints");
    children_.resize(joints.size());
    int root = -1;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const int parent = joints[j].parent;
      if (parent < 0) {
        if (root >= 0)
          throw std::invalid_argument("write_bvh: the skeleton has more than one root joint; BVH allows one");
        root = static_cast<int>(j);
      } else if (parent >= static_cast<int>(joints.size()) || parent == static_cast<int>(j)) {
        throw std::invalid_argument("write_bvh: joint " + joints[j].name + " has an invalid parent index");
      } else {
        children_[static_cast<std::size_t>(parent)].push_back(static_cast<int>(j));
      }
    }
    if (root < 0) throw std::invalid_argument("write_bvh: the skeleton has no root joint");
    if (joints[static_cast<std::size_t>(root)].end_site)
      throw std::invalid_argument("write_bvh: the root joint is an end site");
    root_ = root;
  }

  void write(const BvhWriteOptions& options) {
    const double frame_time = options.frame_time > 0.0 ? options.frame_time : clip_.frame_time;
    if (!(frame_time > 0.0) || !std::isfinite(frame_time))
      throw std::invalid_argument("write_bvh: the frame time must be positive and finite");
    std::vector<int> all_frames;
    if (options.frames == nullptr) {
      all_frames.resize(static_cast<std::size_t>(clip_.frames()));
      for (std::size_t i = 0; i < all_frames.size(); ++i) all_frames[i] = static_cast<int>(i);
    }
    const std::vector<int>& frames = options.frames != nullptr ? *options.frames : all_frames;
    for (int f : frames)
      if (f < 0 || f >= clip_.frames())
        throw std::out_of_range("write_bvh: frame " + std::to_string(f) + " is not in the clip (" +
                                std::to_string(clip_.frames()) + " frames)");
    if (clip_.values.cols() != clip_.skeleton.channel_count())
      throw std::invalid_argument("write_bvh: the clip has " + std::to_string(clip_.values.cols()) +
                                  " value columns but its skeleton " + std::to_string(clip_.skeleton.channel_count()) +
                                  " channels");

    std::string text = "HIERARCHY\n";
    write_joint(text, root_, 0);
    text += "MOTION\nFrames: " + std::to_string(frames.size()) + "\nFrame Time: ";
    append_number(text, frame_time);
    text += '\n';
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));

    decimals_ = options.decimals;
    std::string line;
    for (int f : frames) {
      line.clear();
      write_frame(line, clip_.values.row(f).data());
      line.back() = '\n';
      out_.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
  }

 private:
  void write_joint(std::string& text, int index, int depth) {
    const Joint& joint = clip_.skeleton.joints[static_cast<std::size_t>(index)];
    const std::string indent(static_cast<std::size_t>(depth), '\t');
    if (joint.end_site) {
      text += indent + "End Site\n" + indent + "{\n";
      write_offset(text, joint, indent + '\t');
      text += indent + "}\n";
      return;
    }
    text +=
        indent + (depth == 0 ? "ROOT " : "JOINT ") + names_[static_cast<std::size_t>(index)] + '\n' + indent + "{\n";
    write_offset(text, joint, indent + '\t');

    WrittenJoint written;
    written.joint = index;
    written.convert = !bvh_expressible(joint);
    if (written.convert) {
      for (ChannelKind c : joint.channels)
        if (!motion::is_rotation(c)) written.channels.push_back(c);
      written.channels.insert(written.channels.end(),
                              {ChannelKind::Zrotation, ChannelKind::Yrotation, ChannelKind::Xrotation});
    } else {
      written.channels = joint.channels;
    }
    text += indent + "\tCHANNELS " + std::to_string(written.channels.size());
    for (ChannelKind c : written.channels) text += ' ' + std::string(motion::to_string(c));
    text += '\n';
    written_.push_back(std::move(written));

    for (int child : children_[static_cast<std::size_t>(index)]) write_joint(text, child, depth + 1);
    text += indent + "}\n";
  }

  static void write_offset(std::string& text, const Joint& joint, const std::string& indent) {
    text += indent + "OFFSET";
    for (int i = 0; i < 3; ++i) {
      text += ' ';
      append_number(text, joint.offset[i]);
    }
    text += '\n';
  }

  // Values of one frame, each followed by a space (the caller turns the last into a newline).
  void write_frame(std::string& line, const double* values) {
    for (WrittenJoint& w : written_) {
      const Joint& joint = clip_.skeleton.joints[static_cast<std::size_t>(w.joint)];
      if (!w.convert) {
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
          append_motion_value(line, values[joint.first_channel + static_cast<int>(c)], decimals_);
          line += ' ';
        }
        continue;
      }
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        if (motion::is_rotation(joint.channels[c])) continue;
        append_motion_value(line, values[joint.first_channel + static_cast<int>(c)], decimals_);
        line += ' ';
      }
      Eigen::Vector3d angles = motion::matrix_to_euler(motion::local_rotation(joint, values), kWrittenOrder);
      if (w.has_previous) angles = continuous_angles(angles, w.previous);
      w.previous = angles;
      w.has_previous = true;
      for (int i = 0; i < 3; ++i) {
        if (decimals_ >= 0)
          append_motion_value(line, motion::rad_to_deg(angles[i]), decimals_);
        else
          append_number(line, motion::rad_to_deg(angles[i]), 9);  // computed, so 9 digits suffice
        line += ' ';
      }
    }
    if (line.empty()) line += ' ';  // a skeleton without channels: an empty frame line
  }

  const motion::Clip& clip_;
  std::ostream& out_;
  std::vector<std::string> names_;  // written name per joint (bvh_names.hpp)
  int root_ = 0;
  std::vector<std::vector<int>> children_;
  std::vector<WrittenJoint> written_;  // joints with channels, in written (depth-first) order
  int decimals_ = -1;                  // BvhWriteOptions::decimals of the write in progress
};

}  // namespace

void write_bvh(const motion::Clip& clip, std::ostream& out, const BvhWriteOptions& options) {
  BvhWriter(clip, out).write(options);
  if (!out) throw std::runtime_error("write_bvh: the output stream failed");
}

void write_bvh_file(const motion::Clip& clip, const std::filesystem::path& path, const BvhWriteOptions& options) {
  write_text_file(path, [&](std::ostream& out) { write_bvh(clip, out, options); });
}

}  // namespace mocapkf::io
