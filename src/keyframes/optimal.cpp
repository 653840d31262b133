// The 'optimal' selector: exactly K key frames of least total linear-interpolation error.
//
// Dynamic programming over frames. f[k][b] is the least error of k + 1 keys with the last at b;
// f[k+1][b] = min over a in [b − Lmax, b) of f[k][a] + cost(a, b), where cost(a, b) is the eq. 2
// numerator of the frames strictly between a and b when every channel (rotations unwrapped) is
// interpolated linearly from a to b. Frames are visited in order and each frame a pushes to
// b = a + 1 … a + Lmax, so the costs of segments starting at a are computed once, in O(Lmax · C),
// and never stored: O(T · Lmax · C) for the costs, O(K · T · Lmax) for the DP, O(K · T) memory.
#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "keyframes/optimal.hpp"
#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

namespace {

int automatic_max_segment(int frames, int k) { return std::min(frames - 1, std::max(4 * frames / k, 64)); }

// cost[L] for L = 1 … cost.size() − 1: the error of segment [a, a + L]. With τ = t − a and
// y = u(t) − u(a) the interpolant is β τ, β = y(a + L) / L per channel, and the error is
// Σ y² − 2 β · Σ τ y + |β|² Σ τ², all three sums grown by one frame per step of L.
void segment_costs(const motion::ChannelMatrix& u, int a, std::vector<double>& cost, std::vector<double>& sum_ty) {
  const Eigen::Index channels = u.cols();
  const double* ua = u.row(a).data();
  std::fill(sum_ty.begin(), sum_ty.end(), 0.0);
  double sum_yy = 0.0;
  double sum_tt = 0.0;
  for (std::size_t len = 1; len < cost.size(); ++len) {
    const double* ub = u.row(a + static_cast<Eigen::Index>(len)).data();
    const double l = static_cast<double>(len);
    double dot = 0.0;
    double dd = 0.0;
    for (Eigen::Index c = 0; c < channels; ++c) {
      const double d = ub[c] - ua[c];
      dot += d * sum_ty[static_cast<std::size_t>(c)];
      dd += d * d;
      sum_ty[static_cast<std::size_t>(c)] += l * d;  // frame a + len is inside every longer segment
    }
    cost[len] = std::max(0.0, sum_yy - 2.0 * dot / l + sum_tt * dd / (l * l));
    sum_yy += dd;
    sum_tt += l * l;
  }
}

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
    costs_from(a, cost);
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

namespace {

class OptimalSelector final : public Selector {
 public:
  std::string_view name() const override { return "optimal"; }
  bool requires_k() const override { return true; }

  std::vector<int> select(const SelectionInput& input, const SelectorParams& params) const override {
    const motion::Clip& clip = input.clip;
    const int frames = clip.frames();
    if (!params.k) throw std::invalid_argument("optimal: needs the number of key frames K (" + clip.source + ")");
    const int k = *params.k;
    if (frames < 1) throw std::invalid_argument("optimal: the clip " + clip.source + " has no frames");
    if (frames == 1 && k == 1) return {0};
    if (k < 2 || k > frames)
      throw std::invalid_argument("optimal: K = " + std::to_string(k) + " is outside [2, " + std::to_string(frames) +
                                  "] for the " + std::to_string(frames) + " frames of " + clip.source);
    if (params.max_segment < 0)
      throw std::invalid_argument("optimal: max_segment = " + std::to_string(params.max_segment) + " is negative");
    const int max_segment =
        params.max_segment > 0 ? std::min(params.max_segment, frames - 1) : automatic_max_segment(frames, k);
    if (static_cast<long long>(k - 1) * max_segment < frames - 1)
      throw std::invalid_argument("optimal: " + std::to_string(k - 1) + " segments of at most " +
                                  std::to_string(max_segment) + " frames cannot cover the " + std::to_string(frames) +
                                  " frames of " + clip.source);
    // Raw interpolation: the cost of the values as stored (no unwrapping), as raw eq. 2 measures.
    const bool raw = params.interpolation == eval::Interpolation::Raw;
    const motion::ChannelMatrix u = raw ? clip.values : eval::unwrap_rotation_channels(clip);
    std::vector<double> sum_ty(static_cast<std::size_t>(u.cols()));
    return least_cost_keys(frames, k, max_segment,
                           [&](int a, std::vector<double>& cost) { segment_costs(u, a, cost, sum_ty); });
  }

  nlohmann::json parameters(const SelectorParams& params) const override {
    nlohmann::json j;
    if (params.k) j["k"] = *params.k;
    j["max_segment"] = params.max_segment;  // 0: min(T − 1, max(4 T / K, 64))
    j["cost"] = params.interpolation == eval::Interpolation::Raw ? "raw" : "linear";
    return j;
  }
};

}  // namespace

std::unique_ptr<Selector> make_optimal_selector() { return std::make_unique<OptimalSelector>(); }

}  // namespace mocapkf::keyframes
