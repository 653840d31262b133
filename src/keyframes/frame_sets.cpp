#include "keyframes/frame_sets.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mocapkf::keyframes {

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
    out[static_cast<std::size_t>(i)] =
        static_cast<int>(std::floor(static_cast<double>(frames - 1) * i / (k - 1) + 0.5));
  return out;
}

int gap_frames(double seconds, double fps) {
  if (!(seconds > 0.0) || !(fps > 0.0)) return 1;
  // Clamped before the conversion: seconds × fps may be anything a user or a file wrote.
  return static_cast<int>(std::lround(std::clamp(seconds * fps, 1.0, 1e9)));
}

}  // namespace mocapkf::keyframes
