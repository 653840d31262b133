#include "keyframes/hermite_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "eval/interpolator.hpp"
#include "eval/rotation_tracks.hpp"

namespace mocapkf::keyframes {

namespace {

double h10(double s) { return s * (1.0 - s) * (1.0 - s); }
double h11(double s) { return -s * s * (1.0 - s); }

}  // namespace

// The sums in closed form (Faulhaber, factored so that no term cancels): with L the length,
//   Σ s = (L − 1)/2,  Σ s² = (L − 1)(2L − 1)/(6L),
//   Σ h10 s = (L² − 1)(L² + 1)/(30 L³),  Σ h11 s = −(L² − 1)(3L² − 2)/(60 L³),
//   Σ h10² = Σ h11² = (L² − 1)(2L⁴ + 2L² − 5)/(210 L⁵),  Σ h10 h11 = −(L² − 1)(3L⁴ + 3L² + 10)/(420 L⁵).
// G = [p q; q p] has the eigenvectors (1, ±1): gᵀG⁻¹g = (g1 + g2)²/(2(p + q)) + (g1 − g2)²/(2(p − q)),
// p − q = (L² − 1)(L² + 1)/(60 L³) and p + q = (L² − 1)(L⁴ + L² − 20)/(420 L⁵), which is 0 at L = 2
// (one inner frame: there g1 + g2 = 0 too, and the other term alone meets the frame).
HermiteSums::HermiteSums(int length) {
  if (length < 2) return;
  const double l = length, l2 = l * l, l3 = l2 * l, l5 = l3 * l2;
  const double m = l2 - 1.0;
  s1 = (l - 1.0) / 2.0;
  s2 = (l - 1.0) * (2.0 * l - 1.0) / (6.0 * l);
  c1 = m * (l2 + 1.0) / (30.0 * l3);
  c2 = -m * (3.0 * l2 - 2.0) / (60.0 * l3);
  g11 = g22 = m * (2.0 * l2 * l2 + 2.0 * l2 - 5.0) / (210.0 * l5);
  g12 = -m * (3.0 * l2 * l2 + 3.0 * l2 + 10.0) / (420.0 * l5);
  inverse_minus = 30.0 * l3 / (m * (l2 + 1.0));                                // 1 / (2 (p − q))
  inverse_plus = length > 2 ? 210.0 * l5 / (m * (l2 * l2 + l2 - 20.0)) : 0.0;  // 1 / (2 (p + q))
}

double HermiteSums::gain(double d, double m1, double m2, double m3) const {
  const double plus = m1 - 3.0 * m2 + 2.0 * m3 - d * (c1 + c2);  // g1 + g2
  const double minus = m1 - m2 - d * (c1 - c2);                  // g1 − g2
  return plus * plus * inverse_plus + minus * minus * inverse_minus;
}

double hermite_segment_cost(const Trajectory& u, int a, int b) {
  if (b - a < 3) return 0.0;
  const double length = b - a;
  double cost = 0.0;
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    const double xa = u(a, c), d = u(b, c) - xa;
    double p = 0, q = 0, r1 = 0, r2 = 0, s22 = 0;
    for (int t = a + 1; t < b; ++t) {
      const double s = (t - a) / length, r = u(t, c) - xa - s * d;
      p += h10(s) * h10(s);
      q += h10(s) * h11(s);
      s22 += h11(s) * h11(s);
      r1 += h10(s) * r;
      r2 += h11(s) * r;
    }
    const double det = p * s22 - q * q;
    const double d0 = (s22 * r1 - q * r2) / det, d1 = (p * r2 - q * r1) / det;
    for (int t = a + 1; t < b; ++t) {
      const double s = (t - a) / length;
      const double e = u(t, c) - xa - s * d - h10(s) * d0 - h11(s) * d1;
      cost += e * e;
    }
  }
  return cost;
}

void hermite_costs_from(const Trajectory& u, int from, int longest, std::vector<double>& out,
                        std::vector<double>& moments) {
  const auto columns = static_cast<std::size_t>(u.cols());
  out.assign(static_cast<std::size_t>(longest) + 1, 0.0);
  moments.assign(3 * columns, 0.0);  // per column Σ τ z, Σ τ² z, Σ τ³ z
  double* m1 = moments.data();
  double* m2 = m1 + columns;
  double* m3 = m2 + columns;
  const double* origin = u.row(from).data();
  double squares = 0.0;  // Σ over columns and inner frames of z²
  for (int len = 2; len <= longest; ++len) {
    // Frame from + len − 1 is now inside.
    const double tau = len - 1;
    const double* row = u.row(from + len - 1).data();
    for (std::size_t c = 0; c < columns; ++c) {
      const double z = row[c] - origin[c];
      squares += z * z;
      m1[c] += tau * z;
      m2[c] += tau * tau * z;
      m3[c] += tau * tau * tau * z;
    }
    if (len < 3) continue;  // one inner frame: met exactly
    const HermiteSums h(len);
    const double l = len, inv1 = 1.0 / l, inv2 = inv1 * inv1, inv3 = inv2 * inv1;
    const double* end = u.row(from + len).data();
    double rest = 0.0;
    for (std::size_t c = 0; c < columns; ++c) {
      const double d = end[c] - origin[c];
      const double s1 = m1[c] * inv1;
      rest += d * (d * h.s2 - 2.0 * s1) - h.gain(d, s1, m2[c] * inv2, m3[c] * inv3);
    }
    // Rounding can take an exactly cubic segment a hair below 0.
    out[static_cast<std::size_t>(len)] = std::max(0.0, squares + rest);
  }
}

HermiteSegmentCosts::HermiteSegmentCosts(const Trajectory& values, const std::vector<double>& weights)
    : frames_(static_cast<int>(values.rows())) {
  const Eigen::Index channels = values.cols();
  if (!weights.empty() && static_cast<Eigen::Index>(weights.size()) != channels)
    throw std::invalid_argument("hermite costs: " + std::to_string(weights.size()) + " channel weights for " +
                                std::to_string(channels) + " channels");
  std::vector<Eigen::Index> kept;
  std::vector<double> scale;
  for (Eigen::Index c = 0; c < channels && frames_ > 0; ++c) {
    const double w = weights.empty() ? 1.0 : std::max(0.0, weights[static_cast<std::size_t>(c)]);
    if (!(values.col(c).maxCoeff() > values.col(c).minCoeff()) || !(w > 0.0)) continue;
    kept.push_back(c);
    scale.push_back(std::sqrt(w));
  }
  columns_ = static_cast<int>(kept.size());
  const auto used = static_cast<Eigen::Index>(columns_);
  x_.resize(frames_, used);
  base_.resize((frames_ + kBlock - 1) / kBlock, used);
  moments_.resize(frames_, 4 * used);
  squares_.assign(static_cast<std::size_t>(frames_), 0.0);
  for (int t = 0; t < frames_; ++t) {
    const int block = t / kBlock;
    const bool start = t % kBlock == 0;
    const double local = t % kBlock;  // time within the block
    const double powers[4] = {1.0, local, local * local, local * local * local};
    double squares = start ? 0.0 : squares_[static_cast<std::size_t>(t) - 1];
    for (Eigen::Index c = 0; c < used; ++c) {
      const auto i = static_cast<std::size_t>(c);
      const double x = values(t, kept[i]) * scale[i];
      x_(t, c) = x;
      if (start) base_(block, c) = x;
      const double v = x - base_(block, c);  // the block's values from its first: small numbers
      squares += v * v;
      for (int k = 0; k < 4; ++k)
        moments_(t, k * used + c) = (start ? 0.0 : moments_(t - 1, k * used + c)) + powers[k] * v;
    }
    squares_[static_cast<std::size_t>(t)] = squares;
  }
  sums_.reserve(static_cast<std::size_t>(frames_));
  for (int l = 0; l < frames_; ++l) sums_.emplace_back(l);
}

namespace {

// Σ τ^k for τ = 1 … n, k = 0 … 3 (0 for n ≤ 0).
void power_sums(double n, double* p) {
  if (n <= 0) {
    p[0] = p[1] = p[2] = p[3] = 0.0;
    return;
  }
  p[0] = n;
  p[1] = n * (n + 1.0) / 2.0;
  p[2] = p[1] * (2.0 * n + 1.0) / 3.0;
  p[3] = p[1] * p[1];
}

}  // namespace

double HermiteSegmentCosts::operator()(int a, int b) const {
  const int length = b - a;
  if (length < 3 || columns_ == 0) return 0.0;
  const Eigen::Index used = columns_;
  // The inner frames a + 1 … b − 1 fall into blocks; each block's part is [lo, hi]. Within a
  // block, x = base + v: z = x − x(a) = v + e with e = base − x(a).
  auto block_end = [&](int lo) { return std::min(b - 1, lo - lo % kBlock + kBlock - 1); };
  double squares = 0.0;  // Σ over columns of Σ v²
  for (int lo = a + 1; lo < b; lo = block_end(lo) + 1) {
    const int hi = block_end(lo);
    squares +=
        squares_[static_cast<std::size_t>(hi)] - (lo % kBlock ? squares_[static_cast<std::size_t>(lo) - 1] : 0.0);
  }
  const HermiteSums& h = sums_[static_cast<std::size_t>(length)];
  const double inv1 = 1.0 / length, inv2 = inv1 * inv1, inv3 = inv2 * inv1;
  const double* xa = x_.row(a).data();
  const double* xb = x_.row(b).data();
  double rest = 0.0;
  for (Eigen::Index c = 0; c < used; ++c) {
    // Σ τ^k z over the inner frames, τ = u − a: each block's sums of v, in the block's own time,
    // moved to the segment's (Σ ((u − start) + δ)^k v, δ = start − a, by the binomial expansion),
    // plus e · Σ τ^k over the block's part.
    double acc[4] = {0, 0, 0, 0};
    double cross = 0.0;  // Σ over blocks of 2 e Σ v + count · e²: what Σ z² adds to Σ v²
    for (int lo = a + 1; lo < b; lo = block_end(lo) + 1) {
      const int hi = block_end(lo), start = lo - lo % kBlock;
      const double* top = moments_.row(hi).data() + c;
      const double* below = lo > start ? moments_.row(lo - 1).data() + c : nullptr;
      double m[4];
      for (int k = 0; k < 4; ++k) m[k] = top[k * used] - (below ? below[k * used] : 0.0);
      const double d = start - a, d2 = d * d;
      const double e = base_(start / kBlock, c) - xa[c];
      double upto[4], before[4];
      power_sums(hi - a, upto);
      power_sums(lo - 1 - a, before);
      acc[1] += m[1] + d * m[0] + e * (upto[1] - before[1]);
      acc[2] += m[2] + 2.0 * d * m[1] + d2 * m[0] + e * (upto[2] - before[2]);
      acc[3] += m[3] + 3.0 * d * m[2] + 3.0 * d2 * m[1] + d2 * d * m[0] + e * (upto[3] - before[3]);
      cross += e * (2.0 * m[0] + (hi - lo + 1) * e);
    }
    const double d = xb[c] - xa[c];
    const double s1 = acc[1] * inv1;
    rest += cross + d * (d * h.s2 - 2.0 * s1) - h.gain(d, s1, acc[2] * inv2, acc[3] * inv3);
  }
  return std::max(0.0, squares + rest);
}

Trajectory cubic_cost_columns(const motion::Clip& clip, const eval::KeyValues& cubic,
                              const std::vector<double>& weights) {
  const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(clip.skeleton, true);
  const int channels = static_cast<int>(cubic.values.cols());
  auto weight = [&](int c) { return weights.empty() ? 1.0 : std::max(0.0, weights[static_cast<std::size_t>(c)]); };
  std::vector<char> in_track(static_cast<std::size_t>(channels), 0);
  for (const eval::RotationTrack& track : tracks)
    for (int i = 0; i < (track.kind == eval::RotationTrack::Kind::Quaternion ? 3 : 1); ++i)
      in_track[static_cast<std::size_t>(track.columns[static_cast<std::size_t>(i)])] = 1;
  std::vector<int> own;
  for (int c = 0; c < channels; ++c)
    if (!in_track[static_cast<std::size_t>(c)]) own.push_back(c);
  const Eigen::Index rotations = cubic.rotations.cols();
  Trajectory out(cubic.values.rows(), static_cast<Eigen::Index>(own.size()) + rotations);
  for (std::size_t i = 0; i < own.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = cubic.values.col(own[i]) * std::sqrt(weight(own[i]));
  constexpr double kDegreesPerHalfChord = 360.0 / std::numbers::pi;
  for (const eval::RotationTrack& track : tracks)
    for (int i = 0; i < track.size(); ++i)
      out.col(static_cast<Eigen::Index>(own.size()) + track.first + i) =
          cubic.rotations.col(track.first + i) * (kDegreesPerHalfChord * std::sqrt(weight(track.columns[0])));
  return out;
}

}  // namespace mocapkf::keyframes
