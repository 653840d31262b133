#include "eval/channel_decimate.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>

namespace mocapkf::eval::channel_decimate {

namespace {

// The Hermite basis of the two tangents, s ∈ [0, 1].
double h10(double s) { return s * (1.0 - s) * (1.0 - s); }
double h11(double s) { return -s * s * (1.0 - s); }
double h01(double s) { return s * s * (3.0 - 2.0 * s); }

double worst_error(const double* values, int stride, const Segment& segment) {
  double worst = 0.0;
  for (int t = segment.a + 1; t < segment.b; ++t)
    worst = std::max(worst, std::abs(values[static_cast<std::ptrdiff_t>(t) * stride] - segment.at(t)));
  return worst;
}

}  // namespace

double Segment::at(int t) const {
  const double s = static_cast<double>(t - a) / static_cast<double>(b - a);
  return p0 + h01(s) * (p1 - p0) + h10(s) * m0 + h11(s) * m1;
}

Segment fit(const double* values, int stride, int a, int b) {
  Segment g;
  g.a = a;
  g.b = b;
  g.p0 = values[static_cast<std::ptrdiff_t>(a) * stride];
  g.p1 = values[static_cast<std::ptrdiff_t>(b) * stride];
  const double d = g.p1 - g.p0;
  // Tangents m = d + δ: with both at the chord's slope the Hermite is the straight line, so δ
  // fits what the line leaves, r = x − x_a − s·d, by least squares.
  double g11 = 0, g12 = 0, g22 = 0, r1 = 0, r2 = 0;
  const double length = static_cast<double>(b - a);
  for (int t = a + 1; t < b; ++t) {
    const double s = static_cast<double>(t - a) / length;
    const double r = values[static_cast<std::ptrdiff_t>(t) * stride] - g.p0 - s * d;
    const double u = h10(s), v = h11(s);
    g11 += u * u;
    g12 += u * v;
    g22 += v * v;
    r1 += u * r;
    r2 += v * r;
  }
  double d0 = 0, d1 = 0;
  if (b - a >= 3) {  // two or more inner frames: the normal equations are regular
    const double det = g11 * g22 - g12 * g12;
    d0 = (g22 * r1 - g12 * r2) / det;
    d1 = (g11 * r2 - g12 * r1) / det;
  } else if (b - a == 2) {  // one inner frame: the least δ that meets it
    const double norm = g11 + g22;
    d0 = r1 / norm;
    d1 = r2 / norm;
  }
  g.m0 = d + d0;
  g.m1 = d + d1;
  return g;
}

Reduction reduce(const double* values, int frames, int stride) {
  if (frames < 1) throw std::invalid_argument("channel_decimate: a channel of " + std::to_string(frames) + " frames");
  Reduction out;
  out.frames = frames;
  if (frames < 3) return out;
  std::vector<int> prev(static_cast<std::size_t>(frames)), next(static_cast<std::size_t>(frames));
  std::vector<int> version(static_cast<std::size_t>(frames), 0);
  for (int t = 0; t < frames; ++t) {
    prev[static_cast<std::size_t>(t)] = t - 1;
    next[static_cast<std::size_t>(t)] = t + 1;
  }
  struct Candidate {
    double error;
    int frame;
    int version;
    // The least error first; ties: the earlier frame (deterministic).
    bool operator<(const Candidate& o) const { return error != o.error ? error > o.error : frame > o.frame; }
  };
  std::priority_queue<Candidate> heap;
  auto push = [&](int t) {
    const auto i = static_cast<std::size_t>(t);
    const Segment merged = fit(values, stride, prev[i], next[i]);
    heap.push({worst_error(values, stride, merged), t, ++version[i]});
  };
  for (int t = 1; t + 1 < frames; ++t) push(t);
  out.removed.reserve(static_cast<std::size_t>(frames - 2));
  out.error.reserve(static_cast<std::size_t>(frames - 2));
  while (!heap.empty()) {
    const Candidate c = heap.top();
    heap.pop();
    const auto i = static_cast<std::size_t>(c.frame);
    if (c.version != version[i]) continue;  // superseded by a later push
    version[i] = -1;                        // removed
    out.removed.push_back(c.frame);
    out.error.push_back(c.error);
    const int p = prev[i], n = next[i];
    next[static_cast<std::size_t>(p)] = n;
    prev[static_cast<std::size_t>(n)] = p;
    if (p > 0) push(p);
    if (n < frames - 1) push(n);
  }
  return out;
}

int removals(const Reduction& reduction, double tolerance) {
  int n = 0;
  while (n < static_cast<int>(reduction.error.size()) && reduction.error[static_cast<std::size_t>(n)] <= tolerance) ++n;
  return n;
}

std::vector<int> keys(const Reduction& reduction, double tolerance) {
  std::vector<char> gone(static_cast<std::size_t>(reduction.frames), 0);
  const int n = removals(reduction, tolerance);
  for (int i = 0; i < n; ++i) gone[static_cast<std::size_t>(reduction.removed[static_cast<std::size_t>(i)])] = 1;
  std::vector<int> kept;
  for (int t = 0; t < reduction.frames; ++t)
    if (!gone[static_cast<std::size_t>(t)]) kept.push_back(t);
  return kept;
}

void rebuild(const double* values, int frames, int stride, const std::vector<int>& keys, double* out) {
  if (keys.empty() || keys.front() != 0 || keys.back() != frames - 1)
    throw std::invalid_argument("channel_decimate: the keys must run from frame 0 to frame " +
                                std::to_string(frames - 1));
  for (const int k : keys)
    out[static_cast<std::ptrdiff_t>(k) * stride] = values[static_cast<std::ptrdiff_t>(k) * stride];
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const Segment segment = fit(values, stride, keys[i - 1], keys[i]);
    for (int t = segment.a + 1; t < segment.b; ++t) out[static_cast<std::ptrdiff_t>(t) * stride] = segment.at(t);
  }
}

}  // namespace mocapkf::eval::channel_decimate
