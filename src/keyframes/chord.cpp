// 'chord': uniform key frames, then each key moved, between its neighbours, to where the joints'
// straight chords from key to key follow their real paths best. Not in the paper: see
// docs/table3.md for why (the paper's amplitude keys, and even the least eq. 2 error keys, do not
// beat uniform sampling on joint-position error, which the chord cost tracks).
#include "keyframes/chord.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "keyframes/frame_sets.hpp"
#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

namespace chord {

double segment_cost(const Trajectory& u, int a, int b) {
  if (b - a < 2) return 0.0;
  const double length = static_cast<double>(b - a);
  double cost = 0.0;
  for (int t = a + 1; t < b; ++t) {
    const double w = static_cast<double>(t - a) / length;
    cost += (u.row(t) - u.row(a) - (u.row(b) - u.row(a)) * w).squaredNorm();
  }
  return cost;
}

void costs_from(const Trajectory& u, int from, int toward, std::vector<double>& out, std::vector<double>& sum_ty) {
  const int step = toward >= from ? 1 : -1;
  const int span = (toward - from) * step;
  const auto columns = static_cast<std::size_t>(u.cols());
  out.assign(static_cast<std::size_t>(span) + 1, 0.0);
  sum_ty.assign(columns, 0.0);
  const double* origin = u.row(from).data();
  double sum_yy = 0.0;
  double sum_tt = 0.0;
  for (int len = 1; len <= span; ++len) {
    const double* end = u.row(from + step * len).data();
    const double l = static_cast<double>(len);
    double dot = 0.0;
    double dd = 0.0;
    for (std::size_t c = 0; c < columns; ++c) {
      const double d = end[c] - origin[c];
      dot += d * sum_ty[c];
      dd += d * d;
      sum_ty[c] += l * d;  // this frame lies inside every longer segment
    }
    // Rounding can take an exactly straight segment a hair below 0.
    out[static_cast<std::size_t>(len)] = std::max(0.0, sum_yy - 2.0 * dot / l + sum_tt * dd / (l * l));
    sum_yy += dd;
    sum_tt += l * l;
  }
}

int refine(const Trajectory& u, std::vector<int>& keys, int max_sweeps) {
  const std::size_t n = keys.size();
  if (n < 3) return 0;
  std::vector<char> dirty(n, 1);
  dirty.front() = dirty.back() = 0;
  std::vector<double> left, right, sum_ty;
  int sweeps = 0;
  bool moved_any = true;
  while (moved_any && sweeps < max_sweeps) {
    moved_any = false;
    ++sweeps;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (!dirty[i]) continue;
      dirty[i] = 0;
      const int p = keys[i - 1], q = keys[i + 1];
      if (q - p < 2) continue;
      costs_from(u, p, q, left, sum_ty);   // left[m − p] = cost(p, m)
      costs_from(u, q, p, right, sum_ty);  // right[q − m] = cost(m, q)
      auto total = [&](int m) {
        return left[static_cast<std::size_t>(m - p)] + right[static_cast<std::size_t>(q - m)];
      };
      int best = p + 1;
      double best_cost = total(best);
      for (int m = p + 2; m < q; ++m)
        if (const double c = total(m); c < best_cost) {
          best_cost = c;
          best = m;
        }
      const double current = total(keys[i]);
      if (best != keys[i] && best_cost < current - 1e-12 * current) {
        keys[i] = best;
        moved_any = true;
        dirty[i - 1] = i > 1;
        dirty[i + 1] = i + 2 < n;
      }
    }
  }
  return sweeps;
}

}  // namespace chord

namespace {

class ChordSelector final : public Selector {
 public:
  std::string_view name() const override { return "chord"; }
  bool requires_k() const override { return true; }

  std::vector<int> select(const SelectionInput& input, const SelectorParams& params) const override {
    const int frames = checked_frame_count(input, name());
    const int k = required_k(params, name());
    if (params.chord_max_sweeps < 0)
      throw std::invalid_argument("chord: max sweeps must be >= 0, got " + std::to_string(params.chord_max_sweeps));
    if (input.positions.rows() != frames)
      throw std::invalid_argument("chord: the positions have " + std::to_string(input.positions.rows()) +
                                  " frames for a clip of " + std::to_string(frames));
    if (k >= frames) return all_frames(frames);
    std::vector<int> keys = uniform_frames(frames, k);
    chord::refine(input.positions, keys, params.chord_max_sweeps);
    return keys;
  }

  nlohmann::json parameters(const SelectorParams& params) const override {
    return {{"k", params.k ? nlohmann::json(*params.k) : nlohmann::json(nullptr)},
            {"max_sweeps", params.chord_max_sweeps}};
  }
};

}  // namespace

std::unique_ptr<Selector> make_chord_selector() { return std::make_unique<ChordSelector>(); }

}  // namespace mocapkf::keyframes
