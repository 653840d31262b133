#pragma once
// The key-framed animation a glTF file holds, kept in double: what the writer stores (as
// float32) and what a glTF 2.0 player computes between the keys (spec, Appendix C), so the
// error of a written file can be measured before anyone imports it.
#include <vector>

#include <Eigen/Geometry>

#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::gltf {

// glTF's LINEAR: slerp (shortest arc) for rotations, lerp for translations. CUBICSPLINE: cubic
// Hermite per component between keys, from each key's value and its in- and out-tangents (per
// second), rotations then normalised (glTF 2.0, Appendix C).
enum class Sampling { Linear, CubicSpline };

// One joint's keys. A joint with rotation channels gets one rotation per key; one with position
// channels one translation per key (its offset with the channels' components replaced, as FK
// does). Rotations are sign-chained: each key's quaternion lies on the previous key's side, so a
// player that interpolates components (Blender's F-curves) also takes the shorter arc.
struct JointTrack {
  int joint = 0;
  std::vector<Eigen::Quaterniond> rotations;  // empty: the joint does not rotate
  std::vector<Eigen::Vector3d> translations;  // empty: the rest offset; file length units
  // CubicSpline only, one per key (sizes as above): glTF's in-tangent a_k (arriving at key k) and
  // out-tangent b_k (leaving it), per second; quaternions as (x, y, z, w) coefficients.
  std::vector<Eigen::Vector4d> rotation_in, rotation_out;
  std::vector<Eigen::Vector3d> translation_in, translation_out;
};

struct Animation {
  std::vector<int> keys;      // analysed-frame indices, as the index stores them
  std::vector<double> times;  // seconds on the file's timeline: (key + first_frame) · frame_time
  int first_frame = 0;        // file frame of analysed frame 0 (an inserted T-pose left out)
  int frames = 0;             // analysed frames; the file has first_frame + frames
  double frame_time = 0.0;
  Sampling sampling = Sampling::Linear;
  std::vector<JointTrack> tracks;  // joints with at least one channel, in joint order
};

// The keys of `analysed` (sorted, unique, first 0 and last T − 1; checked) as glTF keys: rotation
// = motion::local_quaternion (ASF bone axis included). CubicSpline: every tangent 0, for the
// caller to set (the fitted ones, in terms of the sign-chained quaternions). Throws
// std::invalid_argument when no joint has a channel (nothing to animate).
Animation key_animation(const motion::Clip& analysed, const std::vector<int>& keys, int first_frame,
                        Sampling sampling = Sampling::Linear);

// glTF's cubic Hermite between keys k and k + 1 at s in [0, 1] of a segment `span` seconds long:
// (2s³ − 3s² + 1)·v_k + span·(s³ − 2s² + s)·b_k + (−2s³ + 3s²)·v_k+1 + span·(s³ − s²)·a_k+1.
template <typename V>
V hermite(const V& v0, const V& out0, const V& v1, const V& in1, double span, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + span * (s3 - 2 * s2 + s) * out0 + (-2 * s3 + 3 * s2) * v1 +
         span * (s3 - s2) * in1;
}

// Throws std::invalid_argument unless every track of a CubicSpline animation has one in- and one
// out-tangent per key for each of its channels.
void check_tangents(const Animation& animation);

// What a glTF player shows at analysed frame t: every joint's local rotation and translation
// (`rotations`, `translations` sized to the skeleton's joints; joints without a track keep their
// rest: identity, offset).
void play(const motion::Skeleton& skeleton, const Animation& animation, int t,
          std::vector<Eigen::Quaterniond>& rotations, std::vector<Eigen::Vector3d>& translations);

// World positions (file units, end sites included) from local rotations and translations: the
// node hierarchy's transform, T · R per node.
void node_positions(const motion::Skeleton& skeleton, const std::vector<Eigen::Quaterniond>& rotations,
                    const std::vector<Eigen::Vector3d>& translations, motion::FramePositions& positions);

// FK positions of every analysed frame as the file plays them (T × 3J, as motion::ClipPositions).
motion::ClipPositions played_positions(const motion::Skeleton& skeleton, const Animation& animation, int frames);

// Joint-position error (file units, end sites included, as eval::measure counts it) of what the
// file plays against `analysed`, frame by frame: O(joints) memory whatever the clip's length.
struct PlaybackError {
  double mean = 0.0;  // over frames and joints
  double max = 0.0;
};
PlaybackError playback_error(const motion::Clip& analysed, const Animation& animation);

}  // namespace mocapkf::gltf
