// The 'optimal' selector: exactly K key frames of least total linear-interpolation error.
//
// Dynamic programming over frames. f[k][b] is the least error of k + 1 keys with the last at b;
// f[k+1][b] = min over a in [b − Lmax, b) of f[k][a] + cost(a, b), where cost(a, b) is the eq. 2
// numerator of the frames strictly between a and b when every channel (rotations unwrapped) is
// interpolated linearly from a to b. Frames are visited in order and each frame a pushes to
// b = a + 1 … a + Lmax, so the costs of segments starting at a are computed once, in O(Lmax · C),
// and never stored: O(T · Lmax · C) for the costs, O(K · T · Lmax) for the DP, O(K · T) memory.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "keyframes/optimal.hpp"
#include "keyframes/segment_cost.hpp"

namespace mocapkf::keyframes {

namespace {

int automatic_max_segment(int frames, int k) { return std::min(frames - 1, std::max(4 * frames / k, 64)); }

}  // namespace

std::vector<int> least_cost_keys(int frames, int k, int max_segment,
                                 const std::function<void(int, std::vector<double>&)>& costs_from) {
  const auto width = static_cast<std::size_t>(frames);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> f(static_cast<std::size_t>(k) * width, kInf);
  std::vector<int> parent(static_cast<std::size_t>(k) * width, -1);
  std::vector<double> cost(static_cast<std::size_t>(max_segment) + 1);
  f[0] = 0.0;

  for (int a = 0; a + 1 < frames; ++a) {
    // Layer `layer` holds layer + 1 keys; it can sit at frame a only if a ≥ layer, and needs at
    // least one more key after it.
    const int top = std::min(a, k - 2);
    bool any = false;
    for (int layer = 0; layer <= top && !any; ++layer) any = f[static_cast<std::size_t>(layer) * width + a] < kInf;
    if (!any) continue;
    const int longest = std::min(max_segment, frames - 1 - a);
    cost.resize(static_cast<std::size_t>(longest) + 1);
    costs_from(a, cost);  // cost[len]: segment [a, a + len]
    for (int layer = 0; layer <= top; ++layer) {
      const double fa = f[static_cast<std::size_t>(layer) * width + a];
      if (!(fa < kInf)) continue;
      const int keys_after = k - 2 - layer;  // keys still to place after b
      double* next = f.data() + static_cast<std::size_t>(layer + 1) * width;
      int* from = parent.data() + static_cast<std::size_t>(layer + 1) * width;
      for (int len = 1; len <= longest; ++len) {
        const int b = a + len;
        const int left = frames - 1 - b;  // frames after b
        // The remaining keys must fit (one frame each) and reach the end (Lmax each).
        if (left < keys_after) break;
        if (static_cast<long long>(keys_after) * max_segment < left) continue;
        const double v = fa + cost[static_cast<std::size_t>(len)];
        if (v < next[b]) {
          next[b] = v;
          from[b] = a;
        }
      }
    }
  }

  std::vector<int> keys(static_cast<std::size_t>(k));
  int b = frames - 1;
  for (int layer = k - 1; layer >= 0; --layer) {
    keys[static_cast<std::size_t>(layer)] = b;
    b = parent[static_cast<std::size_t>(layer) * width + static_cast<std::size_t>(b)];
  }
  return keys;
}

void Optimal::Settings::validate() const {
  if (max_segment < 0)
    throw std::invalid_argument("optimal: max_segment must be >= 0, got " + std::to_string(max_segment));
}

std::vector<int> Optimal::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  const motion::Clip& clip = input.clip;
  const int frames = clip.frames();
  const int k = *request.k;
  const int max_segment =
      settings.max_segment > 0 ? std::min(settings.max_segment, frames - 1) : automatic_max_segment(frames, k);
  if (static_cast<long long>(k - 1) * max_segment < frames - 1)
    throw std::invalid_argument("optimal: " + std::to_string(k - 1) + " segments of at most " +
                                std::to_string(max_segment) + " frames cannot cover the " + std::to_string(frames) +
                                " frames of " + clip.source);
  // Raw interpolation: the cost of the values as stored (no unwrapping), as raw eq. 2 measures.
  const bool raw = request.interpolation == eval::Interpolation::Raw;
  const Trajectory u = raw ? Trajectory(clip.values) : Trajectory(eval::unwrap_rotation_channels(clip));
  std::vector<double> sum_ty(static_cast<std::size_t>(u.cols()));
  return least_cost_keys(frames, k, max_segment, [&](int a, std::vector<double>& cost) {
    costs_from(u, a, a + static_cast<int>(cost.size()) - 1, cost, sum_ty);
  });
}

}  // namespace mocapkf::keyframes
