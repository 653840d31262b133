// The 'nearopt' selector: exactly K key frames within a few per cent of 'optimal''s eq. 2 error,
// for a small fraction of its cost.
//
// optimal's DP evaluates every segment up to Lmax frames, O(T · Lmax · C). Here every segment
// costs O(C) whatever its length (prefix sums), and the DP runs over far fewer choices: first the
// exact K-key DP restricted to a grid of stride s ≈ (mean gap)/3 (about 3K grid frames, segments
// up to 4 mean gaps, so O(K²) work), which fixes where the keys are dense; then banded DPs in which
// every key may move by −2g … 2g in steps of g, for g = s/2, s/4, …, 1, and finally by ±2 frames
// until no key moves. Each band DP is exact over its choices and keeps the current set as one of
// them, so the cost only goes down. docs/keyframes.md gives the measured gap to 'optimal'.
#include "keyframes/nearopt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "eval/interpolator.hpp"
#include "keyframes/frame_sets.hpp"
#include "keyframes/hermite_cost.hpp"
#include "motion/target_clones.hpp"

namespace mocapkf::keyframes::nearopt {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The grid 0, s, 2s, …, T − 1 (the last step may be shorter) and its segment costs for segments
// of at most `window` grid steps, computed once: O(M · window) costs.
struct Grid {
  int stride = 1;
  int points = 0;  // M; the last is T − 1
  int window = 0;
  std::vector<double> table;  // [i · window + l − 1]: cost of grid segment i → i + l
  int frames = 0;
  int position(int i) const { return std::min(i * stride, frames - 1); }
  double cost(int i, int l) const { return table[static_cast<std::size_t>(i) * window + (l - 1)]; }
};

template <class Cost>
Grid make_grid(const Cost& cost, int k, int stride) {
  Grid g;
  g.frames = cost.frames();
  g.stride = stride;
  g.points = (g.frames - 2) / stride + 2;
  g.window = std::max(4, static_cast<int>(std::ceil(4.0 * (g.points - 1) / (k - 1))));
  g.table.assign(static_cast<std::size_t>(g.points) * g.window, kInf);
  for (int i = 0; i + 1 < g.points; ++i)
    for (int l = 1; l <= g.window && i + l < g.points; ++l)
      g.table[static_cast<std::size_t>(i) * g.window + (l - 1)] = cost(g.position(i), g.position(i + l));
  return g;
}

// The exact DP for k keys over the grid, segments of at most `window` grid steps. Push order,
// O(k · M · window) additions.
std::vector<int> layered_dp(const Grid& g, int k) {
  const int points = g.points;
  const int window = g.window;
  const auto width = static_cast<std::size_t>(points);
  std::vector<double> f(static_cast<std::size_t>(k) * width, kInf);
  std::vector<int> parent(static_cast<std::size_t>(k) * width, -1);
  f[0] = 0.0;
  for (int layer = 0; layer + 1 < k; ++layer) {
    const double* here = f.data() + static_cast<std::size_t>(layer) * width;
    double* next = f.data() + static_cast<std::size_t>(layer + 1) * width;
    int* from = parent.data() + static_cast<std::size_t>(layer + 1) * width;
    const int keys_after = k - 2 - layer;  // keys still to place after the next one
    // The next key must leave one grid point per remaining key and be able to reach the end.
    const int highest = points - 1 - keys_after;
    const long long lowest = static_cast<long long>(points - 1) - static_cast<long long>(keys_after) * window;
    for (int i = layer; i < highest; ++i) {
      const double fi = here[i];
      if (!(fi < kInf)) continue;
      const double* row = g.table.data() + static_cast<std::size_t>(i) * window;
      const int longest = std::min(window, highest - i);
      for (int l = static_cast<int>(std::max<long long>(1, lowest - i)); l <= longest; ++l) {
        const double v = fi + row[l - 1];
        if (v < next[i + l]) {
          next[i + l] = v;
          from[i + l] = i;
        }
      }
    }
  }
  std::vector<int> keys(static_cast<std::size_t>(k));
  int j = points - 1;
  for (int layer = k - 1; layer >= 0; --layer) {
    keys[static_cast<std::size_t>(layer)] = g.position(j);
    j = parent[static_cast<std::size_t>(layer) * width + static_cast<std::size_t>(j)];
  }
  return keys;
}

// The grid points of least cost + lambda per segment: O(M · window), any number of keys.
std::vector<int> penalised_dp(const Grid& g, double lambda) {
  const int points = g.points;
  std::vector<double> f(static_cast<std::size_t>(points), kInf);
  std::vector<int> parent(static_cast<std::size_t>(points), -1);
  f[0] = 0.0;
  for (int i = 0; i + 1 < points; ++i) {
    const double fi = f[static_cast<std::size_t>(i)] + lambda;
    const double* row = g.table.data() + static_cast<std::size_t>(i) * g.window;
    const int longest = std::min(g.window, points - 1 - i);
    for (int l = 1; l <= longest; ++l) {
      const double v = fi + row[l - 1];
      if (v < f[static_cast<std::size_t>(i + l)]) {
        f[static_cast<std::size_t>(i + l)] = v;
        parent[static_cast<std::size_t>(i + l)] = i;
      }
    }
  }
  std::vector<int> keys;
  for (int j = points - 1; j > 0; j = parent[static_cast<std::size_t>(j)]) keys.push_back(g.position(j));
  keys.push_back(0);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

// For many keys the layered DP's k · M · window grows as k²: instead the penalty per key
// (Lagrange multiplier) is bisected until the penalised DP keeps at least k keys and as few as
// it can, and the surplus keys are dropped one by one, each time the one whose removal costs least.
template <class Cost>
std::vector<int> lagrangian_dp(const Cost& cost, const Grid& g, int k) {
  double lo = 0.0;  // every grid point: at least k keys (the grid has ≥ k points)
  double hi = 1.0;
  for (int i = 0; i < 200 && static_cast<int>(penalised_dp(g, hi).size()) > k; ++i) hi *= 4.0;
  std::vector<int> best = penalised_dp(g, lo);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    std::vector<int> keys = penalised_dp(g, mid);
    if (static_cast<int>(keys.size()) >= k) {
      lo = mid;
      best = std::move(keys);
      if (static_cast<int>(best.size()) == k) break;
    } else {
      hi = mid;
    }
  }
  while (static_cast<int>(best.size()) > k) {
    std::size_t drop = 1;
    double least = kInf;
    for (std::size_t i = 1; i + 1 < best.size(); ++i) {
      const double gain = cost(best[i - 1], best[i + 1]) - cost(best[i - 1], best[i]) - cost(best[i], best[i + 1]);
      if (gain < least) {
        least = gain;
        drop = i;
      }
    }
    best.erase(best.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  return best;
}

// Per channel, the running sum, least and greatest value with one more row added.
MOCAPKF_AVX2_CLONES
void add_to_range(const double* row, Eigen::Index channels, double* __restrict sum, double* __restrict lo,
                  double* __restrict hi) {
  for (Eigen::Index c = 0; c < channels; ++c) {
    sum[c] += row[c];
    lo[c] = std::min(lo[c], row[c]);
    hi[c] = std::max(hi[c], row[c]);
  }
}

// The next rows of the prefix sums of x and t · x, from the previous ones and row t of x.
MOCAPKF_AVX2_CLONES
void add_prefix_row(const double* x, Eigen::Index channels, double time, const double* sum, const double* time_sum,
                    double* __restrict next_sum, double* __restrict next_time_sum) {
  for (Eigen::Index c = 0; c < channels; ++c) {
    next_sum[c] = sum[c] + x[c];
    next_time_sum[c] = time_sum[c] + time * x[c];
  }
}

// One segment's rows of the prefix sums, and the scalars of its closed form (SegmentCosts).
struct SegmentRows {
  const double* xa;      // x(a, ·)
  const double* xb;      // x(b, ·)
  const double* sum_a;   // Σ_{s ≤ a} x(s, ·)
  const double* sum_b;   // Σ_{s < b} x(s, ·)
  const double* tsum_a;  // Σ_{s ≤ a} s · x(s, ·)
  const double* tsum_b;  // Σ_{s < b} s · x(s, ·)
  double a;
  double inverse_length;  // 1 / (b − a)
  double n;               // inner frames
  double tau1;            // Σ τ over them
  double tau2;            // Σ τ²
};

// Channel c's share of a segment's cost less its Σ x_t² (SegmentCosts::operator()). With
// τ = t − a and β = (x_b − x_a) / (b − a), Σ (x_t − x_a − β τ)² over the inner frames is
// Σ x_t² − 2 x_a Σ x_t − 2 β Σ τ x_t + n x_a² + 2 x_a β Σ τ + β² Σ τ².
inline double cross_term(const SegmentRows& r, int c) {
  const double s0 = r.sum_b[c] - r.sum_a[c];
  const double s1 = (r.tsum_b[c] - r.tsum_a[c]) - r.a * s0;
  const double beta = (r.xb[c] - r.xa[c]) * r.inverse_length;
  return r.xa[c] * (r.n * r.xa[c] - 2.0 * s0 + (2.0 * r.tau1) * beta) + beta * (r.tau2 * beta - 2.0 * s1);
}

// Σ_c cross_term in one fixed order whatever the vector width, so the AVX2 and baseline clones
// give the same bits: four interleaved partial sums (channel c into sum c mod 4, the first four
// starting them), then (sum 0 + sum 2) and (sum 1 + sum 3), each taking one more channel when
// two are left over, added together, then a last odd channel. (The order of the two-wide sum
// the costs were computed with before, so the keys stay the same bits.)
MOCAPKF_AVX2_CLONES
double cross_terms(const SegmentRows& r, int channels) {
  if (channels < 2) return channels == 1 ? cross_term(r, 0) : 0.0;
  double total = 0.0;
  if (channels >= 4) {
    double lane[4];
    for (int l = 0; l < 4; ++l) lane[l] = cross_term(r, l);
    const int whole = channels / 4 * 4;
    for (int c = 4; c < whole; c += 4)
      for (int l = 0; l < 4; ++l) lane[l] += cross_term(r, c + l);
    double even = lane[0] + lane[2];
    double odd = lane[1] + lane[3];
    if (channels - whole >= 2) {
      even += cross_term(r, whole);
      odd += cross_term(r, whole + 1);
    }
    total = even + odd;
  } else {
    total = cross_term(r, 0) + cross_term(r, 1);
  }
  if (channels % 2 == 1) total += cross_term(r, channels - 1);
  return total;
}

template <class Cost>
double sum_of_segments(const Cost& cost, const std::vector<int>& keys) {
  double total = 0.0;
  for (std::size_t i = 1; i < keys.size(); ++i) total += cost(keys[i - 1], keys[i]);
  return total;
}

// The segment costs one band pass computed, kept for the next: between passes most keys stay
// where they were, so most pairs of positions come again. Segment i (key i − 1 to key i) keeps
// the positions each end could take and the cost of every pair; NaN for a pair never computed
// (a cost is never NaN).
struct BandMemo {
  int choices = 0;
  std::vector<int> left, right;  // [i · choices + q]: positions of key i − 1 / key i (−1: none)
  std::vector<double> costs;     // [(i · choices + j) · choices + q]: cost(left q, right j)
};

template <class Cost>
bool refine_band(const Cost& cost, std::vector<int>& keys, int radius, int stride, BandMemo* memo = nullptr) {
  const int count = static_cast<int>(keys.size());
  const int frames = cost.frames();
  if (count < 3 || stride < 1 || radius < stride) return false;
  const int steps = radius / stride;
  const int choices = 2 * steps + 1;
  const auto width = static_cast<std::size_t>(choices);
  // Choice j of key i is keys[i] + (j − steps) · stride; -1 marks one off the clip's inner frames.
  std::vector<int> position(static_cast<std::size_t>(count) * width, -1);
  std::vector<double> f(position.size(), kInf);
  std::vector<int> parent(position.size(), -1);
  position[static_cast<std::size_t>(steps)] = keys.front();
  f[static_cast<std::size_t>(steps)] = 0.0;
  for (int i = 1; i + 1 < count; ++i)
    for (int j = 0; j < choices; ++j) {
      const int p = keys[static_cast<std::size_t>(i)] + (j - steps) * stride;
      if (p >= 1 && p <= frames - 2) position[static_cast<std::size_t>(i) * width + j] = p;
    }
  position[static_cast<std::size_t>(count - 1) * width + steps] = keys.back();

  // This pass's costs, [(i · choices + j) · choices + q], NaN until computed; taken from the
  // previous pass's where both positions come again.
  constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> table(static_cast<std::size_t>(count) * width * width, kUnknown);
  const bool reuse = memo && memo->choices > 0 && memo->left.size() == static_cast<std::size_t>(count) * memo->choices;
  for (int i = 1; reuse && i < count; ++i) {
    const auto old_width = static_cast<std::size_t>(memo->choices);
    const int* old_left = memo->left.data() + static_cast<std::size_t>(i) * old_width;
    const int* old_right = memo->right.data() + static_cast<std::size_t>(i) * old_width;
    const std::size_t here = static_cast<std::size_t>(i) * width;
    for (int j = 0; j < choices; ++j) {
      const int p = position[here + j];
      const int* oj = p < 0 ? old_right + old_width : std::find(old_right, old_right + old_width, p);
      if (oj == old_right + old_width) continue;
      for (int q = 0; q < choices; ++q) {
        const int pq = position[here - width + q];
        const int* oq = pq < 0 ? old_left + old_width : std::find(old_left, old_left + old_width, pq);
        if (oq == old_left + old_width) continue;
        table[(here + j) * width + q] =
            memo->costs[((static_cast<std::size_t>(i) * old_width + (oj - old_right)) * old_width) + (oq - old_left)];
      }
    }
  }
  auto segment = [&](int i, int j, int q, int from, int to) {
    double& c = table[(static_cast<std::size_t>(i) * width + j) * width + q];
    if (std::isnan(c)) c = cost(from, to);
    return c;
  };

  for (int i = 1; i < count; ++i) {
    const std::size_t here = static_cast<std::size_t>(i) * width;
    const std::size_t before = here - width;
    for (int j = 0; j < choices; ++j) {
      const int p = position[here + j];
      if (p < 0) continue;
      double best = kInf;
      int from = -1;
      for (int q = 0; q < choices; ++q) {
        const int pq = position[before + q];
        const double fq = f[before + q];
        if (pq < 0 || pq >= p || !(fq < kInf)) continue;
        const double v = fq + segment(i, j, q, pq, p);
        if (v < best) {
          best = v;
          from = q;
        }
      }
      f[here + j] = best;
      parent[here + j] = from;
    }
  }
  // The current set's cost, segment by segment: each is its pair of current positions.
  double current = 0.0;
  for (int i = 1; i < count; ++i)
    current += segment(i, steps, steps, keys[static_cast<std::size_t>(i) - 1], keys[static_cast<std::size_t>(i)]);
  if (memo) {
    memo->choices = choices;
    memo->left.assign(static_cast<std::size_t>(count) * width, -1);
    memo->right.assign(memo->left.size(), -1);
    for (int i = 1; i < count; ++i)
      for (int j = 0; j < choices; ++j) {
        memo->left[static_cast<std::size_t>(i) * width + j] = position[static_cast<std::size_t>(i - 1) * width + j];
        memo->right[static_cast<std::size_t>(i) * width + j] = position[static_cast<std::size_t>(i) * width + j];
      }
    memo->costs.swap(table);
  }
  const std::size_t last = static_cast<std::size_t>(count - 1) * width + steps;
  // Accept only a real gain, so rounding cannot make keys wander back and forth.
  if (!(f[last] < current - 1e-12 * std::max(1.0, current))) return false;
  int j = steps;
  for (int i = count - 1; i >= 1; --i) {
    const std::size_t at = static_cast<std::size_t>(i) * width + j;
    keys[static_cast<std::size_t>(i)] = position[at];
    j = parent[at];
  }
  return true;
}

template <class Cost>
std::vector<int> select_keys(const Cost& cost, int k) {
  const int frames = cost.frames();
  if (frames < 1) throw std::invalid_argument("nearopt: the clip has no frames");
  if (k >= frames) return all_frames(frames);
  if (k < 2) throw std::invalid_argument("nearopt: K = " + std::to_string(k) + " is below 2");
  if (k == 2) return {0, frames - 1};
  const double mean_gap = static_cast<double>(frames - 1) / (k - 1);
  const int stride = std::max(1, static_cast<int>(mean_gap / 3.0));
  const Grid grid = make_grid(cost, k, stride);
  // The layered DP is exact on the grid; past about 200 additions per frame (many keys) the
  // penalised one does the same job in O(M · window) per penalty tried.
  const bool layered = static_cast<double>(k) * grid.points * grid.window <= 200.0 * frames;
  std::vector<int> keys = layered ? layered_dp(grid, k) : lagrangian_dp(cost, grid, k);
  BandMemo memo;
  for (int g = stride / 2; g >= 1; g /= 2) refine_band(cost, keys, 2 * g, g, &memo);
  for (int sweep = 0; sweep < 4 && refine_band(cost, keys, 2, 1, &memo); ++sweep) {
  }
  return keys;
}

}  // namespace

SegmentCosts::SegmentCosts(const motion::ChannelMatrix& values, const std::vector<double>& weights) {
  const Eigen::Index frames = values.rows();
  const Eigen::Index channels = values.cols();
  if (frames == 0 || channels == 0) {
    sum_xx_.assign(static_cast<std::size_t>(frames) + 1, 0.0);
    x_.resize(frames, 0);
    sum_x_.resize(frames + 1, 0);
    sum_tx_.resize(frames + 1, 0);
    return;
  }
  if (!weights.empty() && static_cast<Eigen::Index>(weights.size()) != channels)
    throw std::invalid_argument("nearopt: " + std::to_string(weights.size()) + " channel weights for " +
                                std::to_string(channels) + " channels");
  // Row by row (the values are row major), so every pass streams through memory once. Channels
  // that never change (fingers, eyes, weight 0) add exactly 0 to every cost: left out.
  std::vector<double> lo(values.row(0).begin(), values.row(0).end()), hi = lo,
                                                                      mean(static_cast<std::size_t>(channels), 0.0);
  for (Eigen::Index t = 0; t < frames; ++t)
    add_to_range(values.row(t).data(), channels, mean.data(), lo.data(), hi.data());
  std::vector<Eigen::Index> kept;
  std::vector<double> scale;
  for (Eigen::Index c = 0; c < channels; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double w = weights.empty() ? 1.0 : std::max(0.0, weights[i]);
    if (!(hi[i] > lo[i]) || !(w > 0.0)) continue;
    mean[kept.size()] = mean[i] / static_cast<double>(frames);
    kept.push_back(c);
    scale.push_back(std::sqrt(w));
  }
  const auto used = static_cast<Eigen::Index>(kept.size());
  x_.resize(frames, used);
  sum_x_.resize(frames + 1, used);
  sum_tx_.resize(frames + 1, used);
  sum_xx_.assign(static_cast<std::size_t>(frames) + 1, 0.0);
  sum_x_.row(0).setZero();
  sum_tx_.row(0).setZero();
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double* in = values.row(t).data();
    double* x = x_.row(t).data();
    const double* s0 = sum_x_.row(t).data();
    const double* s1 = sum_tx_.row(t).data();
    double* n0 = sum_x_.row(t + 1).data();
    double* n1 = sum_tx_.row(t + 1).data();
    double squares = 0.0;  // in channel order, one sum
    for (Eigen::Index c = 0; c < used; ++c) {
      const auto i = static_cast<std::size_t>(c);
      const double v = (in[kept[i]] - mean[i]) * scale[i];
      x[c] = v;
      squares += v * v;
    }
    add_prefix_row(x, used, static_cast<double>(t), s0, s1, n0, n1);
    sum_xx_[static_cast<std::size_t>(t) + 1] = sum_xx_[static_cast<std::size_t>(t)] + squares;
  }
}

double SegmentCosts::operator()(int a, int b) const {
  const int inside = b - a - 1;
  if (inside <= 0) return 0.0;
  const double n = inside;
  const double squares = sum_xx_[static_cast<std::size_t>(b)] - sum_xx_[static_cast<std::size_t>(a) + 1];
  const SegmentRows rows{x_.row(a).data(),
                         x_.row(b).data(),
                         sum_x_.row(a + 1).data(),
                         sum_x_.row(b).data(),
                         sum_tx_.row(a + 1).data(),
                         sum_tx_.row(b).data(),
                         static_cast<double>(a),
                         1.0 / (b - a),
                         n,
                         n * (n + 1.0) / 2.0,
                         n * (n + 1.0) * (2.0 * n + 1.0) / 6.0};
  return std::max(0.0, squares + cross_terms(rows, static_cast<int>(x_.cols())));
}

double total_cost(const SegmentCosts& cost, const std::vector<int>& keys) { return sum_of_segments(cost, keys); }
double total_cost(const HermiteSegmentCosts& cost, const std::vector<int>& keys) { return sum_of_segments(cost, keys); }
bool band_refine(const SegmentCosts& cost, std::vector<int>& keys, int radius, int stride) {
  return refine_band(cost, keys, radius, stride);
}
bool band_refine(const HermiteSegmentCosts& cost, std::vector<int>& keys, int radius, int stride) {
  return refine_band(cost, keys, radius, stride);
}
std::vector<int> select(const SegmentCosts& cost, int k) { return select_keys(cost, k); }
std::vector<int> select(const HermiteSegmentCosts& cost, int k) { return select_keys(cost, k); }

std::vector<double> position_weights(const motion::Skeleton& skeleton, const motion::ClipPositions& positions) {
  const int joints = static_cast<int>(skeleton.joints.size());
  const int frames = static_cast<int>(positions.rows());
  std::vector<double> weights(static_cast<std::size_t>(skeleton.channel_count()), 1.0);
  if (joints == 0 || frames == 0) return weights;
  // Σ_{d below j} mean_t r²_jd per joint j, from about 64 frames spread over the clip.
  std::vector<double> lever(static_cast<std::size_t>(joints), 0.0);
  const int step = std::max(1, frames / 64);
  int sampled = 0;
  for (int t = 0; t < frames; t += step, ++sampled) {
    const double* p = positions.row(t).data();
    for (int d = 1; d < joints; ++d)
      for (int j = skeleton.joints[static_cast<std::size_t>(d)].parent; j >= 0;
           j = skeleton.joints[static_cast<std::size_t>(j)].parent) {
        const double dx = p[3 * d] - p[3 * j], dy = p[3 * d + 1] - p[3 * j + 1], dz = p[3 * d + 2] - p[3 * j + 2];
        lever[static_cast<std::size_t>(j)] += dx * dx + dy * dy + dz * dz;
      }
  }
  constexpr double kDegree = std::numbers::pi / 180.0;
  const double scale = kDegree * kDegree * (2.0 / 3.0) / (static_cast<double>(joints) * sampled);
  for (const motion::Joint& joint : skeleton.joints) {
    const auto j = static_cast<std::size_t>(&joint - skeleton.joints.data());
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (motion::is_rotation(joint.channels[c]))
        weights[static_cast<std::size_t>(joint.first_channel) + c] = lever[j] * scale;
  }
  return weights;
}

}  // namespace mocapkf::keyframes::nearopt

namespace mocapkf::keyframes {

void Nearopt::Settings::validate() const {}

std::vector<int> Nearopt::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  const int k = *request.k;
  eval::check_channel_columns(input.clip);
  const std::vector<double> weights =
      settings.position_cost ? nearopt::position_weights(input.clip.skeleton, input.positions) : std::vector<double>{};
  if (request.interpolation == eval::Interpolation::Cubic) {
    // The curves' own columns (quaternions, positions), weighted as the channels they rebuild.
    std::optional<eval::KeyValues> own;
    if (!input.key_values || input.key_values->interpolation != eval::Interpolation::Cubic)
      own.emplace(input.clip, eval::Interpolation::Cubic);
    const eval::KeyValues& values = own ? *own : *input.key_values;
    return nearopt::select(HermiteSegmentCosts(cubic_cost_columns(input.clip, values, weights), {}), k);
  }
  // The values key frames hold (Raw: as stored, as raw eq. 2 measures them).
  if (input.key_values && input.key_values->interpolation == request.interpolation)
    return nearopt::select(nearopt::SegmentCosts(input.key_values->values, weights), k);
  return nearopt::select(nearopt::SegmentCosts(eval::KeyValues(input.clip, request.interpolation).values, weights), k);
}

}  // namespace mocapkf::keyframes
