#pragma once
// What the index keeps of a clip so that it can be browsed without its library file: the poses
// at every method's key frames (quantised joint positions) and a thinned feature curve.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "features/curve.hpp"
#include "motion/fk.hpp"
#include "motion/skeleton.hpp"

namespace mocapkf::analysis {

// Pose coordinates are integers in units of height / kPoseUnitsPerHeight (1.7 mm for a 1.7 m
// skeleton), so int16 covers ±32 skeleton heights around the first kept pose's root.
inline constexpr double kPoseUnitsPerHeight = 1000.0;
// The stored curve keeps about this many evenly spaced samples, plus every candidate.
inline constexpr int kCurveSamples = 300;

struct ClipAssets {
  std::vector<int> parents;         // per joint (end sites included); −1 for the root
  std::vector<int> pose_frames;     // analysed frames whose pose is kept, sorted, unique
  std::vector<std::int16_t> poses;  // pose_frames.size() × 3J: x, y, z per joint, row per pose
  std::vector<int> curve_frames;    // analysed frames of the curve samples, sorted, unique
  std::vector<float> curve;         // the smoothed curve at curve_frames
  std::vector<int> candidates;      // the curve's candidates (extrema), analysed frames

  int joint_count() const { return static_cast<int>(parents.size()); }
  bool empty() const { return pose_frames.empty(); }
};

// `positions` are the analysed frames' FK positions; `frames` the key frames of every method
// (their union is kept); `height` the skeleton height that sets the quantisation step.
ClipAssets make_assets(const motion::Skeleton& skeleton, const motion::ClipPositions& positions,
                       const features::FeatureCurve& curve, const std::vector<std::vector<int>>& frames, double height);

// Positions of stored pose `index` in skeleton heights (x, y, z per joint; y up as in the file).
std::vector<double> pose_in_heights(const ClipAssets& assets, std::size_t index);

// Standard base64 (with '=' padding) of bytes, and back; decode throws std::invalid_argument.
std::string encode_base64(std::string_view bytes);
std::string decode_base64(std::string_view text);

// int16 values as base64 of their little-endian bytes: the compact text the index stores.
std::string encode_int16(const std::vector<std::int16_t>& values);
// Throws std::invalid_argument for text that is not such an encoding.
std::vector<std::int16_t> decode_int16(std::string_view text);

}  // namespace mocapkf::analysis
