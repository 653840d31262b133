#pragma once
// Synthetic motion that looks like a mocap library: new clips made from real ones by time
// warping, cutting and cross-fading, blending, re-placing and small noise, with CMU-like clip
// lengths. Pure and deterministic: the same sources and seed give the same clip.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "motion/clip.hpp"

namespace mocapkf::synth {

struct ClipRecipe {
  int frames = 0;  // motion frames (an inserted T-pose comes on top)
  std::uint64_t seed = 0;
};

// Clip lengths drawn like CMU's: log-normal (median ≈ 1,270 frames, σ = 0.75 in log space, so
// a long tail of several thousand), clamped to [min_frames, max_frames]; when frames_total > 0
// every length is rescaled so they sum to about frames_total. Deterministic for a seed.
std::vector<ClipRecipe> plan_library(int clips, std::int64_t frames_total, std::uint64_t seed, int min_frames = 200,
                                     int max_frames = 12000);

// True when both skeletons have the same tree (parents, end sites) and the same channels per
// joint, so one's channel values animate the other. Names and offsets may differ: the cgspeed
// CMU files call the finger joint LFingers in one release and LeftHandIndex1 in another.
bool same_layout(const motion::Skeleton& a, const motion::Skeleton& b);

// Rewrites the clip's rotation channels so that each joint's angles change little from frame to
// frame, without changing any rotation: per frame, of the joint's two equivalent Euler triples
// (a, b, c) and (a + 180, 180 − b, c + 180) — three channels on distinct axes — each angle moved
// by whole turns, the one nearest the previous frame.
void make_angles_continuous(motion::Clip& clip);

// The clip cut into pieces at glitches — frames where some joint moves faster than
// `max_heights_per_second` skeleton heights per second (15 ≈ 25 m/s for a 1.7 m subject; CMU
// 01_01 peaks at 4.4, the re-saved 05_06 jumps at 15–33 eleven times, the cgspeed DAZ files in
// their first frames) — keeping pieces of at least `min_frames` frames. Replaying or blending
// across a glitch would make it worse; between pieces the synthesis cross-fades instead.
std::vector<motion::Clip> split_at_glitches(const motion::Clip& clip, double max_heights_per_second = 15.0,
                                            int min_frames = 30);

// Real clips of one skeleton to synthesise from.
struct SourceSet {
  std::vector<motion::Clip> clips;  // motion only (inserted T-poses removed), one channel layout
  std::vector<double> tpose;        // the sources' cgspeed-style T-pose frame, empty if they had none
  // Per clip, frames × joints local rotations (motion::local_quaternion), filled by
  // prepare_rotations; synthesize_clip computes them itself (slower) when this is empty.
  std::vector<std::vector<Eigen::Quaterniond>> rotations;
};

void prepare_rotations(SourceSet& sources);

// Throws std::invalid_argument when the set is empty, a clip has fewer than 2 frames, the clips
// (or the T-pose) do not share one channel layout, or `rotations` does not match the clips.
void check_sources(const SourceSet& sources);

// A new clip of recipe.frames frames (+1 when a T-pose is inserted) on the sources' skeleton:
// - a primary stream of segments, each a time-warped replay (speed 0.8–1.25× with a slow
//   sinusoidal wobble) of a random stretch of a random source, 2–20 s long, cross-faded into
//   the next over 0.5 s; each segment is turned about the vertical (Y) and moved so that the
//   root path and heading go on where the previous segment was;
// - the joints below the root path blended with a second, independent stream (weight ≤ 0.3,
//   less for poses more than 45° apart, none beyond 90°);
// - the whole clip turned to a random heading and moved by a random horizontal offset of up to
//   half the sources' own floor extent; Gaussian noise of 0.05° on every rotation channel the
//   sources animate (channels constant in every source stay exactly as they are).
// Rotations of joints with three rotation channels are interpolated, faded and blended as
// quaternions and written back as the Euler triple nearest the previous frame's (so FK is
// smooth even near gimbal lock); other channels are interpolated as values, angles the short
// way round. When `insert_tpose` and the sources have a T-pose, frame 0 is that pose at frame
// 1's root position. Times scale with the sources' frame rate. Throws as check_sources.
motion::Clip synthesize_clip(const SourceSet& sources, const ClipRecipe& recipe, bool insert_tpose);

}  // namespace mocapkf::synth
