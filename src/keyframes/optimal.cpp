// The 'optimal' selector: exactly K key frames of least total linear-interpolation error.
//
// Dynamic programming over frames. f[k][b] is the least error of k + 1 keys with the last at b;
// f[k+1][b] = min over a < b of f[k][a] + cost(a, b), where cost(a, b) is the eq. 2 numerator of
// the frames strictly between a and b when every channel (rotations unwrapped) is interpolated
// linearly from a to b. Frames are visited in order and each frame a pushes to b = a + 1 … a +
// reach(a), so the costs of segments starting at a are computed once, in O(reach · C), and never
// stored: O(Σ reach · C) for the costs, O(K · Σ reach) for the DP, O(K · T) memory.
//
// How far a start reaches is proved, not guessed. nearopt's keys give a solution of cost U. A
// segment's cost is at least its inner frames' distance from the best straight line through them
// (any line, not only the chord), a floor that never shrinks as the segment grows (more frames
// fit a line no better). A segment [a, b] after a prefix of cost f can be in an optimum only if
// f + floor(a, b) ≤ U, so each start a reaches only as far as that holds for its cheapest
// prefix: exact for any K, where a fixed longest segment cut the optimum off on long, smooth
// stretches.
//
// Under --interp cubic the same DP runs over the Hermite cost of the curves' own columns
// (hermite_cost.hpp: each segment's tangents fitted by least squares), with nearopt's cubic keys
// for U and the best cubic through a segment's inner frames as its floor: exact for that cost.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "eval/angles.hpp"
#include "eval/interpolator.hpp"
#include "keyframes/hermite_cost.hpp"
#include "keyframes/nearopt.hpp"
#include "keyframes/optimal.hpp"
#include "keyframes/segment_cost.hpp"

namespace mocapkf::keyframes {

namespace {

using CostsFrom = std::function<void(int, std::vector<double>&)>;

// floors_from(a, limit, floor): floor[L] (resized by it) for L = 1 … R, a lower bound of the cost
// of segment [a, a + L] that never falls as L grows, with R ≤ frames − 1 − a the longest L whose
// floor is within `limit`; returns R.
using FloorsFrom = std::function<int(int, double, std::vector<double>&)>;

// The least cost keys among segments of at most reach[a] frames from each start a (1 ≤ reach[a]
// ≤ frames − 1 − a). With `floors_from`, a segment [a, b] after a prefix of cost f is skipped when
// f + floor(a, b) > bound: given a solution of cost `bound`, no such segment is in an optimum, and
// the prefix of an optimum is never dearer in the DP than in that optimum, so it stays exact.
std::vector<int> least_cost(int frames, int k, const std::vector<int>& reach, const CostsFrom& costs_from,
                            const FloorsFrom& floors_from = nullptr, double bound = 0.0, double slack = 0.0) {
  const auto width = static_cast<std::size_t>(frames);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int max_segment = *std::max_element(reach.begin(), reach.end());
  std::vector<double> f(static_cast<std::size_t>(k) * width, kInf);
  std::vector<int> parent(static_cast<std::size_t>(k) * width, -1);
  std::vector<double> cost(static_cast<std::size_t>(max_segment) + 1), floor;
  // Rounding on the side of keeping a segment: relative to U, and absolute (`slack`) for a U
  // near 0, where the costs' own rounding is all there is.
  const double limit = bound * (1.0 + 1e-9) + slack;
  f[0] = 0.0;

  for (int a = 0; a + 1 < frames; ++a) {
    // Layer `layer` holds layer + 1 keys; it can sit at frame a only if a ≥ layer, and needs at
    // least one more key after it.
    const int top = std::min(a, k - 2);
    bool any = false;
    for (int layer = 0; layer <= top && !any; ++layer) any = f[static_cast<std::size_t>(layer) * width + a] < kInf;
    if (!any) continue;
    int longest = reach[static_cast<std::size_t>(a)];
    if (floors_from) {
      double least = kInf;
      for (int layer = 0; layer <= top; ++layer)
        least = std::min(least, f[static_cast<std::size_t>(layer) * width + a]);
      longest = std::min(longest, floors_from(a, limit - least, floor));
    }
    cost.resize(static_cast<std::size_t>(longest) + 1);
    costs_from(a, cost);  // cost[len]: segment [a, a + len]
    for (int layer = 0; layer <= top; ++layer) {
      const double fa = f[static_cast<std::size_t>(layer) * width + a];
      if (!(fa < kInf)) continue;
      const int keys_after = k - 2 - layer;  // keys still to place after b
      double* next = f.data() + static_cast<std::size_t>(layer + 1) * width;
      int* from = parent.data() + static_cast<std::size_t>(layer + 1) * width;
      for (int len = 1; len <= longest; ++len) {
        if (floors_from && fa + floor[static_cast<std::size_t>(len)] > limit) break;
        const int b = a + len;
        const int left = frames - 1 - b;  // frames after b
        // The remaining keys must fit (one frame each) and reach the end (max_segment each).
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

// The line floor of segments from a: Σ over columns of the least squared distance of the frames
// strictly inside from one straight line (least squares per column). It is never more than the
// chord's cost (the chord is one such line) and never less for a longer segment. Sums are taken
// relative to the first inner frame, so they stay small; 1e-9 of their size is taken off the
// floor so that rounding errs on the side of keeping a segment. O(R · C). `sums` is workspace.
int line_floors_from(const Trajectory& u, int a, double limit, std::vector<double>& floor, std::vector<double>& sums) {
  const int frames = static_cast<int>(u.rows());
  const auto columns = static_cast<std::size_t>(u.cols());
  sums.assign(3 * columns, 0.0);
  double* sum_y = sums.data();
  double* sum_ty = sum_y + columns;
  double* sum_yy = sum_ty + columns;
  floor.assign(2, 0.0);  // [a, a + 1] has no inner frame
  const double* origin = u.row(std::min(a + 1, frames - 1)).data();
  double n = 0.0, sum_t = 0.0, sum_tt = 0.0;
  int len = 1;
  // Frame a + len becomes an inner frame of [a, a + len + 1].
  for (; a + len + 1 < frames; ++len) {
    const double* row = u.row(a + len).data();
    const double t = n;  // its position among the inner frames
    n += 1.0;
    sum_t += t;
    sum_tt += t * t;
    const double inv_n = 1.0 / n;
    const double st = sum_tt - sum_t * sum_t * inv_n;  // Σ (t − t̄)², 0 for one frame
    const double inv_st = st > 0.0 ? 1.0 / st : 0.0;
    double floor_cost = 0.0, size = 0.0;
    for (std::size_t c = 0; c < columns; ++c) {
      const double y = row[c] - origin[c];
      sum_y[c] += y;
      sum_ty[c] += t * y;
      sum_yy[c] += y * y;
      const double sy = sum_yy[c] - sum_y[c] * sum_y[c] * inv_n;  // Σ (y − ȳ)²
      const double sty = sum_ty[c] - sum_t * sum_y[c] * inv_n;    // Σ (t − t̄)(y − ȳ)
      floor_cost += sy - sty * sty * inv_st;
      size += sum_yy[c];
    }
    const double value = floor_cost - 1e-9 * size;
    if (value > limit) break;  // [a, a + len + 1] and every longer segment: too dear
    floor.push_back(value);
  }
  return len;
}

// Eq. 2's numerator per segment under linear interpolation, exactly. Eq. 2 wraps each rotation
// error into (−180°, 180°]; a channel whose unwrapped values span at most 180° over the whole
// clip never has an error beyond that (the chord stays within the values' range), so for it the
// wrap changes nothing and the chord's closed form (costs_from) is exact. The few channels that
// span more (a root that turns round) are summed frame by frame with the wrap, O(L) per segment
// and channel. Raw: the stored values, nothing wrapped.
struct Eq2Columns {
  Trajectory all;                        // every channel: unwrapped values (Raw: as stored)
  Trajectory narrow;                     // the channels whose error is never wrapped
  Trajectory wide;                       // rotation channels spanning more than 180°
  std::vector<Trajectory> wide_columns;  // the same, one trajectory each (for costs_from)
  Eq2Columns(const motion::Clip& clip, bool raw)
      : all(raw ? Trajectory(clip.values) : Trajectory(eval::unwrap_rotation_channels(clip))) {
    std::vector<Eigen::Index> keep, turn;
    for (const motion::Joint& joint : clip.skeleton.joints)
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        const Eigen::Index column = joint.first_channel + static_cast<Eigen::Index>(c);
        const bool spans = all.rows() > 0 && all.col(column).maxCoeff() - all.col(column).minCoeff() > 180.0;
        (!raw && motion::is_rotation(joint.channels[c]) && spans ? turn : keep).push_back(column);
      }
    narrow.resize(all.rows(), static_cast<Eigen::Index>(keep.size()));
    wide.resize(all.rows(), static_cast<Eigen::Index>(turn.size()));
    for (std::size_t i = 0; i < keep.size(); ++i) narrow.col(static_cast<Eigen::Index>(i)) = all.col(keep[i]);
    for (std::size_t i = 0; i < turn.size(); ++i) {
      wide.col(static_cast<Eigen::Index>(i)) = all.col(turn[i]);
      wide_columns.emplace_back(all.col(turn[i]));
    }
  }
  // Wide channel c's wrapped squared errors over the frames inside [a, b].
  double wide_cost(Eigen::Index c, int a, int b) const {
    double sum = 0.0;
    const double from = wide(a, c), step = (wide(b, c) - from) / (b - a);
    for (int t = a + 1; t < b; ++t) {
      const double e = eval::wrap_degrees(from + step * (t - a) - wide(t, c));
      sum += e * e;
    }
    return sum;
  }
  double cost(int a, int b) const {
    double sum = segment_cost(narrow, a, b);
    for (Eigen::Index c = 0; c < wide.cols(); ++c) sum += wide_cost(c, a, b);
    return sum;
  }
  // cost[L] = cost(a, a + L) for L = 1 … cost.size() − 1. A wide channel takes the closed form
  // too while its values over [a, a + L] span at most 180°, and is summed frame by frame only past
  // that. `column` and `sum_ty` are workspace.
  void costs_from(int a, std::vector<double>& cost, std::vector<double>& column, std::vector<double>& sum_ty) const {
    const std::size_t size = cost.size();
    const int last = a + static_cast<int>(size) - 1;
    keyframes::costs_from(narrow, a, last, cost, sum_ty);
    for (Eigen::Index c = 0; c < wide.cols(); ++c) {
      keyframes::costs_from(wide_columns[static_cast<std::size_t>(c)], a, last, column, sum_ty);
      double lo = wide(a, c), hi = lo;
      for (std::size_t len = 1; len < size; ++len) {
        const double v = wide(a + static_cast<int>(len), c);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        cost[len] += hi - lo <= 180.0 ? column[len] : wide_cost(c, a, a + static_cast<int>(len));
      }
    }
  }
};

// The cubic floor of segments from a, for the Hermite cost (hermite_cost.hpp): a segment's
// Hermite is one cubic in time, so its cost is at least the inner frames' distance from the best
// cubic through them (least squares per column), which never shrinks as the segment grows
// either. The moments Σ τ^j y (j ≤ 3, τ and y from the first inner frame) grow by one frame per
// step; with s = τ / n the Gram matrix G of 1, s, s², s³ depends on n alone (`inverse[n]` = G⁻¹,
// conditioned like a 4 × 4 Hilbert matrix) and the floor is Σ y² − bᵀ G⁻¹ b per column, b_j =
// Σ s^j y; 1e-8 of Σ y² is taken off for its rounding. Up to 4 inner frames a cubic meets them
// all (floor 0). O(R · C). `moments` is workspace.
int cubic_floors_from(const Trajectory& u, const std::vector<Eigen::Matrix4d>& inverse, int a, double limit,
                      std::vector<double>& floor, std::vector<double>& moments) {
  const int frames = static_cast<int>(u.rows());
  const auto columns = static_cast<std::size_t>(u.cols());
  moments.assign(4 * columns, 0.0);
  floor.assign(2, 0.0);
  const double* origin = u.row(std::min(a + 1, frames - 1)).data();
  double squares = 0.0;
  int len = 1;
  // Frame a + len becomes an inner frame of [a, a + len + 1].
  for (; a + len + 1 < frames; ++len) {
    const double* row = u.row(a + len).data();
    const double tau = len - 1, tau2 = tau * tau;
    const double powers[4] = {1.0, tau, tau2, tau2 * tau};
    for (std::size_t c = 0; c < columns; ++c) {
      const double y = row[c] - origin[c];
      squares += y * y;
      for (std::size_t j = 0; j < 4; ++j) moments[4 * c + j] += powers[j] * y;
    }
    double value = 0.0;
    if (len >= 5) {
      const Eigen::Matrix4d& g = inverse[static_cast<std::size_t>(len)];
      const double inv = 1.0 / len;
      const Eigen::Vector4d scale(1.0, inv, inv * inv, inv * inv * inv);
      double fitted = 0.0;
      for (std::size_t c = 0; c < columns; ++c) {
        const Eigen::Vector4d b = Eigen::Map<const Eigen::Vector4d>(moments.data() + 4 * c).cwiseProduct(scale);
        fitted += b.dot(g * b);
      }
      value = squares - fitted - 1e-8 * squares;
    }
    if (value > limit) break;
    floor.push_back(value);
  }
  return len;
}

// G⁻¹ of cubic_floors_from for n = 5 … frames − 1 inner frames, from the power sums Σ τ^p,
// p ≤ 6, of τ = 0 … n − 1.
std::vector<Eigen::Matrix4d> cubic_gram_inverses(int frames) {
  std::vector<Eigen::Matrix4d> inverse(static_cast<std::size_t>(std::max(frames, 1)), Eigen::Matrix4d::Zero());
  double power[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int n = 1; n < frames; ++n) {
    double p = 1.0;
    for (double& sum : power) {
      sum += p;
      p *= n - 1;
    }
    if (n < 5) continue;
    Eigen::Matrix4d gram;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) gram(i, j) = power[i + j] / std::pow(static_cast<double>(n), i + j);
    inverse[static_cast<std::size_t>(n)] = gram.inverse();
  }
  return inverse;
}

// 1e-9 of Σ over columns of the squared deviations from the column's mean: far above the
// rounding of any segment cost of these values, far below any cost that matters.
double rounding_slack(const Trajectory& u) {
  double sum = 0.0;
  for (Eigen::Index c = 0; c < u.cols(); ++c) sum += (u.col(c).array() - u.col(c).mean()).square().sum();
  return 1e-9 * sum;
}

// Every segment length from each start: 0 … frames − 2 reach the last frame.
std::vector<int> every_length(int frames) {
  std::vector<int> reach(static_cast<std::size_t>(frames - 1));
  for (int a = 0; a + 1 < frames; ++a) reach[static_cast<std::size_t>(a)] = frames - 1 - a;
  return reach;
}

}  // namespace

std::vector<int> least_cost_keys(int frames, int k, int max_segment, const CostsFrom& costs_from) {
  std::vector<int> reach(static_cast<std::size_t>(frames - 1));
  for (int a = 0; a + 1 < frames; ++a) reach[static_cast<std::size_t>(a)] = std::min(max_segment, frames - 1 - a);
  return least_cost(frames, k, reach, costs_from);
}

void Optimal::Settings::validate() const {
  if (max_segment < 0)
    throw std::invalid_argument("optimal: max_segment must be >= 0, got " + std::to_string(max_segment));
}

std::vector<int> Optimal::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  const motion::Clip& clip = input.clip;
  const int frames = clip.frames();
  const int k = *request.k;
  if (settings.max_segment > 0 && static_cast<long long>(k - 1) * settings.max_segment < frames - 1)
    throw std::invalid_argument("optimal: " + std::to_string(k - 1) + " segments of at most " +
                                std::to_string(settings.max_segment) + " frames cannot cover the " +
                                std::to_string(frames) + " frames of " + clip.source);
  if (request.interpolation == eval::Interpolation::Cubic) {
    // The Hermite cost of the curves' own columns (hermite_cost.hpp), exact for that cost.
    std::optional<eval::KeyValues> own;
    if (!input.key_values || input.key_values->interpolation != eval::Interpolation::Cubic)
      own.emplace(clip, eval::Interpolation::Cubic);
    const Trajectory u = cubic_cost_columns(clip, own ? *own : *input.key_values, {});
    std::vector<double> moments;
    const CostsFrom costs = [&](int a, std::vector<double>& cost) {
      hermite_costs_from(u, a, static_cast<int>(cost.size()) - 1, cost, moments);
    };
    if (settings.max_segment > 0) return least_cost_keys(frames, k, std::min(settings.max_segment, frames - 1), costs);
    const std::vector<int> near = nearopt::select(HermiteSegmentCosts(u, {}), k);
    double bound = 0.0;
    for (std::size_t i = 1; i < near.size(); ++i) bound += hermite_segment_cost(u, near[i - 1], near[i]);
    const std::vector<Eigen::Matrix4d> inverse = cubic_gram_inverses(frames);
    std::vector<double> work;
    return least_cost(
        frames, k, every_length(frames), costs,
        [&](int a, double limit, std::vector<double>& floor) {
          return cubic_floors_from(u, inverse, a, limit, floor, work);
        },
        bound, rounding_slack(u));
  }
  const Eq2Columns u(clip, request.interpolation == eval::Interpolation::Raw);
  std::vector<double> column, sum_ty;
  const CostsFrom costs = [&](int a, std::vector<double>& cost) { u.costs_from(a, cost, column, sum_ty); };
  if (settings.max_segment > 0) return least_cost_keys(frames, k, std::min(settings.max_segment, frames - 1), costs);
  // U: the cost of nearopt's keys (which minimise the unwrapped cost), summed segment by segment.
  const std::vector<int> near = nearopt::select(nearopt::SegmentCosts(u.all, {}), k);
  double bound = 0.0;
  for (std::size_t i = 1; i < near.size(); ++i) bound += u.cost(near[i - 1], near[i]);
  std::vector<double> sums;
  return least_cost(
      frames, k, every_length(frames), costs,
      [&](int a, double limit, std::vector<double>& floor) {
        return line_floors_from(u.narrow, a, limit, floor, sums);
      },
      bound, rounding_slack(u.all));
}

}  // namespace mocapkf::keyframes
