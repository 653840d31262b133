#include "gltf/animation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "eval/keys.hpp"
#include "eval/position_error.hpp"

namespace mocapkf::gltf {

namespace {

// The translation FK uses: the rest offset, each position channel replacing its component.
Eigen::Vector3d joint_translation(const motion::Joint& joint, const double* row) {
  Eigen::Vector3d t = joint.offset;
  for (std::size_t c = 0; c < joint.channels.size(); ++c)
    if (!motion::is_rotation(joint.channels[c]))
      t[static_cast<int>(motion::axis_of(joint.channels[c]))] = row[joint.first_channel + static_cast<int>(c)];
  return t;
}

// Shortest-arc slerp of unit quaternions, the formula of glTF's Appendix C (and of
// eval::Interpolator's slerp): b is taken on a's side; (nearly) equal rotations blend linearly.
Eigen::Quaterniond slerp(const Eigen::Quaterniond& a, Eigen::Quaterniond b, double w) {
  double cosine = a.dot(b);
  if (cosine < 0.0) {
    b.coeffs() = -b.coeffs();
    cosine = -cosine;
  }
  const double arc = std::acos(std::min(1.0, cosine));
  const double arc_sin = std::sin(arc);
  Eigen::Quaterniond q;
  if (arc_sin > 1e-9)
    q.coeffs() = (std::sin((1.0 - w) * arc) / arc_sin) * a.coeffs() + (std::sin(w * arc) / arc_sin) * b.coeffs();
  else
    q.coeffs() = (1.0 - w) * a.coeffs() + w * b.coeffs();
  return q;
}

}  // namespace

Animation key_animation(const motion::Clip& analysed, const std::vector<int>& keys, int first_frame,
                        Sampling sampling) {
  eval::check_keys(keys, analysed.frames());
  Animation a;
  a.keys = keys;
  a.first_frame = first_frame;
  a.frames = analysed.frames();
  a.frame_time = analysed.frame_time;
  a.sampling = sampling;
  for (const int k : keys) a.times.push_back(static_cast<double>(k + first_frame) * analysed.frame_time);
  const auto& joints = analysed.skeleton.joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const motion::Joint& joint = joints[j];
    if (joint.channels.empty()) continue;
    JointTrack track;
    track.joint = static_cast<int>(j);
    const bool rotates = joint.rotation_channel_count() > 0;
    const bool moves = joint.position_channel_count() > 0;
    for (const int k : keys) {
      const double* row = analysed.values.row(k).data();
      if (rotates) {
        Eigen::Quaterniond q = motion::local_quaternion(joint, row).normalized();
        if (!track.rotations.empty() && track.rotations.back().dot(q) < 0.0) q.coeffs() = -q.coeffs();
        track.rotations.push_back(q);
      }
      if (moves) track.translations.push_back(joint_translation(joint, row));
    }
    if (sampling == Sampling::CubicSpline) {
      track.rotation_in.assign(track.rotations.size(), Eigen::Vector4d::Zero());
      track.rotation_out = track.rotation_in;
      track.translation_in.assign(track.translations.size(), Eigen::Vector3d::Zero());
      track.translation_out = track.translation_in;
    }
    a.tracks.push_back(std::move(track));
  }
  if (a.tracks.empty())
    throw std::invalid_argument(analysed.source + ": no joint has a channel; there is nothing to animate");
  return a;
}

void play(const motion::Skeleton& skeleton, const Animation& animation, int t,
          std::vector<Eigen::Quaterniond>& rotations, std::vector<Eigen::Vector3d>& translations) {
  const std::size_t n = skeleton.joints.size();
  rotations.assign(n, Eigen::Quaterniond::Identity());
  translations.resize(n);
  for (std::size_t j = 0; j < n; ++j) translations[j] = skeleton.joints[j].offset;
  // The segment [keys[i], keys[i + 1]] holding t; its weight by time, as a player computes it.
  const auto& keys = animation.keys;
  const auto upper = std::upper_bound(keys.begin(), keys.end(), t);
  const std::size_t i = upper == keys.begin() ? 0 : std::min<std::size_t>(upper - keys.begin() - 1, keys.size() - 1);
  const std::size_t next = std::min(i + 1, keys.size() - 1);
  const double w = next == i ? 0.0 : static_cast<double>(t - keys[i]) / static_cast<double>(keys[next] - keys[i]);
  const double span = animation.times[next] - animation.times[i];
  const bool cubic = animation.sampling == Sampling::CubicSpline;
  for (const JointTrack& track : animation.tracks) {
    const auto j = static_cast<std::size_t>(track.joint);
    if (!track.rotations.empty()) {
      if (cubic) {
        rotations[j].coeffs() =
            hermite<Eigen::Vector4d>(track.rotations[i].coeffs(), track.rotation_out[i], track.rotations[next].coeffs(),
                                     track.rotation_in[next], span, w);
        rotations[j].normalize();
      } else {
        rotations[j] = slerp(track.rotations[i], track.rotations[next], w);
      }
    }
    if (!track.translations.empty())
      translations[j] = cubic ? hermite<Eigen::Vector3d>(track.translations[i], track.translation_out[i],
                                                         track.translations[next], track.translation_in[next], span, w)
                              : Eigen::Vector3d((1.0 - w) * track.translations[i] + w * track.translations[next]);
  }
}

void check_tangents(const Animation& animation) {
  if (animation.sampling != Sampling::CubicSpline) return;
  for (const JointTrack& track : animation.tracks) {
    const std::size_t r = track.rotations.size(), t = track.translations.size();
    if (track.rotation_in.size() != r || track.rotation_out.size() != r || track.translation_in.size() != t ||
        track.translation_out.size() != t)
      throw std::invalid_argument("joint " + std::to_string(track.joint) +
                                  ": a CUBICSPLINE track needs one in- and one out-tangent per key");
  }
}

void node_positions(const motion::Skeleton& skeleton, const std::vector<Eigen::Quaterniond>& rotations,
                    const std::vector<Eigen::Vector3d>& translations, motion::FramePositions& positions) {
  const std::size_t n = skeleton.joints.size();
  positions.resize(3, static_cast<Eigen::Index>(n));
  std::vector<Eigen::Matrix3d> world(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    const Eigen::Matrix3d local = rotations[j].normalized().toRotationMatrix();
    const auto col = static_cast<Eigen::Index>(j);
    if (parent < 0) {
      positions.col(col) = translations[j];
      world[j] = local;
    } else {
      const auto p = static_cast<std::size_t>(parent);
      positions.col(col) = positions.col(parent) + world[p] * translations[j];
      world[j] = world[p] * local;
    }
  }
}

motion::ClipPositions played_positions(const motion::Skeleton& skeleton, const Animation& animation, int frames) {
  const auto n = static_cast<Eigen::Index>(skeleton.joints.size());
  motion::ClipPositions out(frames, 3 * n);
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> translations;
  motion::FramePositions positions(3, n);
  for (int t = 0; t < frames; ++t) {
    play(skeleton, animation, t, rotations, translations);
    node_positions(skeleton, rotations, translations, positions);
    for (Eigen::Index j = 0; j < n; ++j) out.row(t).segment(3 * j, 3) = positions.col(j).transpose();
  }
  return out;
}

PlaybackError playback_error(const motion::Clip& analysed, const Animation& animation) {
  const auto n = static_cast<Eigen::Index>(analysed.skeleton.joints.size());
  motion::ForwardKinematics fk(analysed.skeleton);
  motion::FramePositions original(3, n), played(3, n);
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> translations;
  PlaybackError e;
  double sum = 0.0;
  for (int t = 0; t < analysed.frames(); ++t) {
    fk.frame(analysed.values.row(t).data(), original);
    play(analysed.skeleton, animation, t, rotations, translations);
    node_positions(analysed.skeleton, rotations, translations, played);
    const eval::FrameError f = eval::frame_position_error(played, original.data());
    sum += f.sum;
    e.max = std::max(e.max, f.max);
  }
  const double count = static_cast<double>(analysed.frames()) * static_cast<double>(n);
  e.mean = count > 0 ? sum / count : 0.0;
  return e;
}

}  // namespace mocapkf::gltf
