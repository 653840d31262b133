// The paper's method: extrema of the feature curve, split where the curve swings far, merged
// where frames crowd (docs/method.md, steps 5, 6 and "Exactly K").
#include "keyframes/amplitude.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "keyframes/frame_sets.hpp"

namespace mocapkf::keyframes {

namespace amplitude {

namespace {

double swing(const Eigen::VectorXd& curve, int a, int b) { return std::abs(curve[b] - curve[a]); }

// Adds the midpoints of the segments with the largest swing until `keys` has k frames.
// Segments long enough that the midpoint keeps min_gap to both ends go first.
void add_splits(const Eigen::VectorXd& curve, int min_gap, std::size_t k, std::vector<int>& keys) {
  struct Segment {
    bool roomy;
    double amplitude;
    int length;
    int start;
    bool operator<(const Segment& o) const {  // max-heap order: roomy, swing, length, earlier start
      if (roomy != o.roomy) return !roomy;
      if (amplitude != o.amplitude) return amplitude < o.amplitude;
      if (length != o.length) return length < o.length;
      return start > o.start;
    }
  };
  auto segment = [&](int a, int b) { return Segment{b - a >= 2 * min_gap, swing(curve, a, b), b - a, a}; };
  std::priority_queue<Segment> queue;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    if (keys[i + 1] - keys[i] >= 2) queue.push(segment(keys[i], keys[i + 1]));
  const std::size_t before = keys.size();
  while (keys.size() < k && !queue.empty()) {
    const Segment s = queue.top();
    queue.pop();
    const int a = s.start, b = s.start + s.length, m = a + s.length / 2;
    keys.push_back(m);
    if (m - a >= 2) queue.push(segment(a, m));
    if (b - m >= 2) queue.push(segment(m, b));
  }
  if (keys.size() != before) std::sort(keys.begin(), keys.end());
}

// Removes one frame of the closest adjacent pair until `keys` has k frames; of the two, the
// one whose curve value is nearest the line through its neighbours goes (it carries least),
// never the first or last frame.
void drop_closest(const Eigen::VectorXd& curve, std::size_t k, std::vector<int>& keys) {
  const auto n = static_cast<int>(keys.size());
  std::vector<int> prev(static_cast<std::size_t>(n)), next(static_cast<std::size_t>(n));
  std::vector<char> alive(static_cast<std::size_t>(n), 1);
  for (int i = 0; i < n; ++i) {
    prev[static_cast<std::size_t>(i)] = i - 1;
    next[static_cast<std::size_t>(i)] = i + 1;
  }
  struct Pair {
    int gap, left, right;  // positions in keys
    bool operator>(const Pair& o) const { return gap != o.gap ? gap > o.gap : left > o.left; }
  };
  std::priority_queue<Pair, std::vector<Pair>, std::greater<Pair>> queue;
  auto frame = [&](int i) { return keys[static_cast<std::size_t>(i)]; };
  for (int i = 0; i + 1 < n; ++i) queue.push({frame(i + 1) - frame(i), i, i + 1});
  auto deviation = [&](int i) {
    const int p = frame(prev[static_cast<std::size_t>(i)]), q = frame(next[static_cast<std::size_t>(i)]), x = frame(i);
    const double w = static_cast<double>(x - p) / static_cast<double>(q - p);
    return std::abs(curve[x] - (curve[p] + (curve[q] - curve[p]) * w));
  };
  std::size_t count = keys.size();
  while (count > k && !queue.empty()) {
    const Pair pair = queue.top();
    queue.pop();
    const auto l = static_cast<std::size_t>(pair.left), r = static_cast<std::size_t>(pair.right);
    if (!alive[l] || !alive[r] || next[l] != pair.right) continue;
    int victim;
    if (pair.left == 0)
      victim = pair.right;
    else if (pair.right == n - 1)
      victim = pair.left;
    else
      victim = deviation(pair.left) < deviation(pair.right) ? pair.left : pair.right;
    const auto v = static_cast<std::size_t>(victim);
    const int p = prev[v], q = next[v];
    alive[v] = 0;
    next[static_cast<std::size_t>(p)] = q;
    prev[static_cast<std::size_t>(q)] = p;
    queue.push({frame(q) - frame(p), p, q});
    --count;
  }
  std::size_t out = 0;
  for (int i = 0; i < n; ++i)
    if (alive[static_cast<std::size_t>(i)]) keys[out++] = frame(i);
  keys.resize(out);
}

}  // namespace

double curve_sigma(const Eigen::VectorXd& curve) {
  if (curve.size() < 2) return 0.0;
  const double mean = curve.mean();
  return std::sqrt((curve.array() - mean).square().sum() / static_cast<double>(curve.size() - 1));
}

int split_count(double amplitude, double sigma, double tau, double s, int gap) {
  if (gap < 2 || !(sigma > 0.0) || !(amplitude > tau * sigma)) return 0;
  const double q = amplitude / (s * sigma);
  if (!(q < static_cast<double>(gap - 1))) return gap - 1;
  return static_cast<int>(std::floor(q));
}

void split(const Eigen::VectorXd& curve, const std::vector<int>& candidates, double sigma, double tau, double s,
           std::vector<int>& out) {
  out.clear();
  for (std::size_t i = 0; i + 1 < candidates.size(); ++i) {
    const int a = candidates[i], b = candidates[i + 1];
    out.push_back(a);
    const int n = split_count(swing(curve, a, b), sigma, tau, s, b - a);
    for (int j = 1; j <= n; ++j)
      out.push_back(a + static_cast<int>(std::floor(static_cast<double>(b - a) * j / (n + 1) + 0.5)));
  }
  if (!candidates.empty()) out.push_back(candidates.back());
}

void merge(const std::vector<int>& sorted, int min_gap, std::vector<int>& out) {
  out.clear();
  if (sorted.empty()) return;
  out.push_back(sorted.front());
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    const int f = sorted[i];
    if (f - out.back() >= min_gap)
      out.push_back(f);
    else if (i + 1 == sorted.size()) {  // the last frame stays; the crowding one goes
      if (out.size() > 1)
        out.back() = f;
      else
        out.push_back(f);
    }
  }
}

std::vector<int> exactly_k(const Eigen::VectorXd& curve, const std::vector<int>& candidates, double sigma, double tau,
                           int min_gap, int k) {
  const auto frames = static_cast<int>(curve.size());
  if (k >= frames) return all_frames(frames);
  const auto target = static_cast<std::size_t>(k);

  // s above s_high inserts nothing; at s_low every splittable pair is filled to the brim.
  double s_low = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (std::size_t i = 0; i + 1 < candidates.size(); ++i) {
    const int a = candidates[i], b = candidates[i + 1];
    const double amp = swing(curve, a, b);
    if (sigma > 0.0 && amp > tau * sigma && b - a >= 2) {
      s_low = std::min(s_low, 0.5 * amp / (sigma * (b - a - 1)));
      largest = std::max(largest, amp);
    }
  }

  std::vector<int> inserted, keys, best;
  auto run = [&](double s) {
    split(curve, candidates, sigma, tau, s, inserted);
    merge(inserted, min_gap, keys);
    return keys.size();
  };
  auto distance = [&](std::size_t n) { return n > target ? n - target : target - n; };
  if (!std::isfinite(s_low)) {
    run(std::numeric_limits<double>::infinity());
    best = keys;
  } else {
    double low = s_low, high = 2.0 * largest / sigma + 1.0;
    const std::size_t n_high = run(high);
    best = keys;
    if (n_high < target) {
      const std::size_t n_low = run(low);
      if (n_low <= target || distance(n_low) <= distance(best.size())) best = keys;
      // Bisection in log s between a count above k (low) and one below (high).
      for (int iteration = 0; n_low > target && iteration < 100 && high > low * (1.0 + 1e-9); ++iteration) {
        const double mid = std::sqrt(low * high);
        const std::size_t n = run(mid);
        const std::size_t d = distance(n), d_best = distance(best.size());
        if (d < d_best || (d == d_best && n > best.size())) best = keys;
        if (n == target) break;
        (n > target ? low : high) = mid;
      }
    }
  }
  if (best.size() < target)
    add_splits(curve, min_gap, target, best);
  else if (best.size() > target)
    drop_closest(curve, target, best);
  return best;
}

}  // namespace amplitude

void Amplitude::Settings::validate() const {
  if (!(tau >= 0.0)) throw std::invalid_argument("amplitude: tau must be >= 0, got " + std::to_string(tau));
  if (!(s > 0.0)) throw std::invalid_argument("amplitude: s must be > 0, got " + std::to_string(s));
  if (!(min_gap_s >= 0.0))
    throw std::invalid_argument("amplitude: min_gap_s must be >= 0, got " + std::to_string(min_gap_s));
}

std::vector<int> Amplitude::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  const int frames = input.clip.frames();
  const features::FeatureCurve& curve = input.curve;
  if (curve.smoothed.size() != frames)
    throw std::invalid_argument("amplitude: the feature curve has " + std::to_string(curve.smoothed.size()) +
                                " samples for a clip of " + std::to_string(frames) + " frames");
  if (curve.candidates.empty() || curve.candidates.front() != 0 || curve.candidates.back() != frames - 1)
    throw std::invalid_argument("amplitude: the curve's candidates must start at frame 0 and end at the last frame");

  const double sigma = amplitude::curve_sigma(curve.smoothed);
  const int min_gap = gap_frames(settings.min_gap_s, input.clip.fps());
  if (request.k)
    return amplitude::exactly_k(curve.smoothed, curve.candidates, sigma, settings.tau, min_gap, *request.k);
  std::vector<int> inserted, keys;
  amplitude::split(curve.smoothed, curve.candidates, sigma, settings.tau, settings.s, inserted);
  amplitude::merge(inserted, min_gap, keys);
  return keys;
}

}  // namespace mocapkf::keyframes
