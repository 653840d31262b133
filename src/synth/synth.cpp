#include "synth/synth.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace mocapkf::synth {

std::vector<ClipRecipe> plan_library(int clips, std::int64_t frames_total, std::uint64_t seed, int min_frames,
                                     int max_frames) {
  std::mt19937_64 rng(seed);
  std::lognormal_distribution<double> length(std::log(1270.0), 0.75);
  std::vector<double> raw(static_cast<std::size_t>(std::max(0, clips)));
  for (double& r : raw) r = std::clamp(length(rng), double(min_frames), double(max_frames));
  const double sum = std::accumulate(raw.begin(), raw.end(), 0.0);
  const double scale = (frames_total > 0 && sum > 0) ? double(frames_total) / sum : 1.0;
  std::vector<ClipRecipe> out;
  out.reserve(raw.size());
  for (double r : raw) {
    ClipRecipe c;
    c.frames = std::max(2, static_cast<int>(std::lround(r * scale)));
    c.seed = rng();
    out.push_back(c);
  }
  return out;
}

namespace {

// Sample `source` at fractional frame `t`, reflecting at the ends (back-and-forth playback).
void sample(const motion::Clip& source, double t, double* out) {
  const double period = 2.0 * (source.frames() - 1);
  double u = std::fmod(t, period);
  if (u < 0) u += period;
  if (u > source.frames() - 1) u = period - u;
  const int a = std::min(static_cast<int>(u), source.frames() - 2);
  const double w = u - a;
  const auto ra = source.values.row(a);
  const auto rb = source.values.row(a + 1);
  for (Eigen::Index c = 0; c < source.values.cols(); ++c) out[c] = (1 - w) * ra[c] + w * rb[c];
}

}  // namespace

motion::Clip synthesize_clip(const std::vector<motion::Clip>& sources, const ClipRecipe& recipe, bool insert_tpose) {
  if (sources.empty()) throw std::invalid_argument("synthesize_clip: no source clips");
  const int channels = sources.front().channels();
  for (const auto& s : sources)
    if (s.channels() != channels || s.frames() < 2) throw std::invalid_argument("synthesize_clip: sources must share one skeleton and have ≥ 2 frames");

  std::mt19937_64 rng(recipe.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const motion::Clip& a = sources[rng() % sources.size()];
  const motion::Clip& b = sources[rng() % sources.size()];
  const double speed = 0.7 + 0.7 * unit(rng);
  const double wobble = 0.15 * unit(rng);               // relative speed variation
  const double wobble_period = 120.0 + 600.0 * unit(rng);  // frames
  const double start_a = unit(rng) * a.frames();
  const double start_b = unit(rng) * b.frames();
  const double blend = 0.3 * unit(rng);
  const Eigen::Vector3d offset(200.0 * (unit(rng) - 0.5), 0.0, 200.0 * (unit(rng) - 0.5));
  std::normal_distribution<double> noise(0.0, 0.05);

  motion::Clip clip;
  clip.skeleton = a.skeleton;
  clip.frame_time = a.frame_time;
  clip.format = motion::Format::Bvh;
  const int frames = std::max(2, recipe.frames);
  const int first = insert_tpose ? 1 : 0;
  clip.values.setZero(frames + first, channels);
  std::vector<double> va(static_cast<std::size_t>(channels)), vb(static_cast<std::size_t>(channels));

  // Which columns are rotations, and which are the root's position (offset applies there).
  std::vector<char> rotation(static_cast<std::size_t>(channels), 0);
  std::vector<int> root_position(3, -1);
  for (const motion::Joint& j : clip.skeleton.joints)
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      const int col = j.first_channel + static_cast<int>(c);
      if (motion::is_rotation(j.channels[c])) rotation[col] = 1;
      else if (j.parent < 0) root_position[static_cast<int>(motion::axis_of(j.channels[c]))] = col;
    }

  double phase = 0.0;
  for (int t = 0; t < frames; ++t) {
    phase += speed * (1.0 + wobble * std::sin(2.0 * motion::kPi * t / wobble_period));
    sample(a, start_a + phase, va.data());
    sample(b, start_b + phase, vb.data());
    auto row = clip.values.row(t + first);
    for (int c = 0; c < channels; ++c) {
      // Blend rotations only; positions follow the primary source so the root path stays one walk.
      row[c] = rotation[c] ? (1 - blend) * va[c] + blend * vb[c] + noise(rng) : va[c];
    }
    for (int axis = 0; axis < 3; ++axis)
      if (root_position[axis] >= 0) row[root_position[axis]] += offset[axis];
  }
  if (insert_tpose) {
    // A cgspeed-style T-pose: the first frame's root position, every rotation zero.
    for (int axis = 0; axis < 3; ++axis)
      if (root_position[axis] >= 0) clip.values(0, root_position[axis]) = clip.values(1, root_position[axis]);
  }
  return clip;
}

}  // namespace mocapkf::synth
