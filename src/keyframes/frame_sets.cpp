#include "keyframes/frame_sets.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mocapkf::keyframes {

int checked_frame_count(const SelectionInput& input, std::string_view method) {
  const int frames = input.clip.frames();
  if (frames < 1) throw std::invalid_argument(std::string(method) + ": the clip has no frames");
  if (input.positions.rows() != frames)
    throw std::invalid_argument(std::string(method) + ": joint positions have " + std::to_string(input.positions.rows()) +
                                " frames for a clip of " + std::to_string(frames));
  return frames;
}

int required_k(const SelectorParams& params, std::string_view method) {
  if (!params.k) throw std::invalid_argument("method '" + std::string(method) + "' needs a number of key frames (k)");
  if (*params.k < 2)
    throw std::invalid_argument("method '" + std::string(method) + "': k must be at least 2 (first and last frame), got " +
                                std::to_string(*params.k));
  return *params.k;
}

std::vector<int> all_frames(int frames) {
  std::vector<int> out(static_cast<std::size_t>(std::max(frames, 0)));
  std::iota(out.begin(), out.end(), 0);
  return out;
}

std::vector<int> uniform_frames(int frames, int k) {
  if (frames <= 1) return all_frames(frames);
  k = std::clamp(k, 2, frames);
  std::vector<int> out(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i)
    out[static_cast<std::size_t>(i)] = static_cast<int>(std::floor(static_cast<double>(frames - 1) * i / (k - 1) + 0.5));
  return out;
}

int gap_frames(double seconds, double fps) {
  if (!(seconds > 0.0) || !(fps > 0.0)) return 1;
  // Clamped before the conversion: seconds × fps may be anything a user or a file wrote.
  return static_cast<int>(std::lround(std::clamp(seconds * fps, 1.0, 1e9)));
}

}  // namespace mocapkf::keyframes
