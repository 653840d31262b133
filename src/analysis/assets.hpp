#pragma once
// What the index keeps of a clip so that it can be browsed without its library file: the poses
// at every method's key frames (quantised joint positions) and a thinned feature curve.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/pack.hpp"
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

// How the index packs the key poses: each joint as its offset from its parent (a bone vector;
// the root as it is) or as it is, predicted from the poses before it (analysis/pack.hpp), the
// values pose by pose or (by_value) each coordinate's series in turn, so that a block of 16
// holds one joint's residuals, alike in size.
// Bone vectors, by value, with linear prediction measured smallest on the synthetic library
// (docs/performance.md, "Index size").
struct PoseCoding {
  bool bones = true;
  Prediction prediction = Prediction::Linear;
  bool by_value = true;
};

// `poses`: rows of 3 × parents.size() values. Lossless: unpack_poses gives `poses` back exactly.
std::string pack_poses(const std::vector<std::int16_t>& poses, const std::vector<int>& parents, PoseCoding coding = {});
// Throws std::invalid_argument for bytes that are not such an encoding of `pose_count` poses.
std::vector<std::int16_t> unpack_poses(std::string_view bytes, std::size_t pose_count, const std::vector<int>& parents,
                                       PoseCoding coding = {});

// The curve as stored: each value in steps of 1e-4 (the 4 decimals the index always kept, so
// an older index's curve migrates unchanged) packed with Previous prediction; each value comes
// back within 0.5e-4 (plus float rounding), |values| ≤ kCurveLimit (larger ones are clamped).
inline constexpr double kCurveStep = 1e-4;
inline constexpr double kCurveLimit = 100000.0;
std::string pack_curve(const std::vector<float>& curve);
// Throws std::invalid_argument for bytes that are not such an encoding of `count` values.
std::vector<float> unpack_curve(std::string_view bytes, std::size_t count);

// Standard base64 (with '=' padding) of bytes, and back; decode throws std::invalid_argument.
std::string encode_base64(std::string_view bytes);
std::string decode_base64(std::string_view text);

// int16 values as base64 of their little-endian bytes: the poses' text in indexes before schema 6.
std::string encode_int16(const std::vector<std::int16_t>& values);
// Throws std::invalid_argument for text that is not such an encoding.
std::vector<std::int16_t> decode_int16(std::string_view text);

}  // namespace mocapkf::analysis
