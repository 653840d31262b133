#include "eval/interpolator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "eval/euler_batch.hpp"
#include "motion/quad.hpp"
#include "motion/target_clones.hpp"

namespace mocapkf::eval {

namespace {

// Quads (motion/quad.hpp) hold one quaternion's components, or one column's four moments,
// updated in one operation. GCC reports its ABI note for a 32-byte vector in the baseline clone
// where the translation unit ends; it does not apply, since a Quad never crosses a call.
#pragma GCC diagnostic ignored "-Wpsabi"
using motion::load_quad;
using motion::Quad;
using motion::splat_quad;
using motion::store_quad;
using motion::transpose_quads;

// The Euler angles of `q` (unit) into the track's columns of `out`, which hold an estimate of
// them (the channels' own curves). Every rotation has a second Euler triple: (t0 + π, π − t1,
// t2 + π) for Tait-Bryan orders, (t0 + π, −t1, t2 + π) for proper ones. Of the two, in whole
// turns nearest the estimate, keep the closer, so the curve stays on the branch the file's curves use.
void set_euler(const RotationTrack& s, const Eigen::Quaterniond& q, double* out) {
  const Eigen::Vector3d e = quaternion_to_euler_fast(q.coeffs().data(), s.order);
  const bool proper = s.order.axes[0] == s.order.axes[2];
  const Eigen::Vector3d first(motion::rad_to_deg(e[0]), motion::rad_to_deg(e[1]), motion::rad_to_deg(e[2]));
  // One triple in whole turns nearest the estimate, and its squared distance from it.
  auto nearest = [&](const Eigen::Vector3d& angles, Eigen::Vector3d& v) {
    double distance = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double estimate = out[s.columns[static_cast<std::size_t>(i)]];
      v[i] = nearest_turn(angles[i], estimate);
      distance += (v[i] - estimate) * (v[i] - estimate);
    }
    return distance;
  };
  Eigen::Vector3d best;
  const double best_distance = nearest(first, best);
  // Each angle is within 180° of its estimate, and the second triple's first and last are half
  // a turn from the first's: when the first's are both within 90° (distance below 90²), the
  // second's are both beyond 90° (distance above 2 · 90²), so it cannot be closer.
  if (!(best_distance < 90.0 * 90.0)) {
    const Eigen::Vector3d second(first[0] + 180.0, proper ? -first[1] : 180.0 - first[1], first[2] + 180.0);
    Eigen::Vector3d v;
    if (nearest(second, v) < best_distance) best = v;
  }
  for (int i = 0; i < 3; ++i) out[s.columns[static_cast<std::size_t>(i)]] = best[i];
}

// y0 += w0 · v and y1 += w1 · v over n values: one frame's share of the tangents' weighted sums.
inline void add_weighted(double w0, double w1, const double* __restrict v, std::size_t n, double* __restrict y0,
                         double* __restrict y1) {
  for (std::size_t c = 0; c < n; ++c) {
    y0[c] += w0 * v[c];
    y1[c] += w1 * v[c];
  }
}

bool fits(const KeyValues* shared, const motion::Clip& clip, Interpolation interpolation) {
  return shared && shared->interpolation == interpolation && shared->values.rows() == clip.values.rows() &&
         shared->values.cols() == clip.values.cols();
}

}  // namespace

KeyValues::KeyValues(const motion::Clip& clip, Interpolation interpolation_)
    : interpolation(interpolation_),
      values(interpolation_ == Interpolation::Raw ? clip.values : unwrap_rotation_channels(clip)),
      rotations(interpolation_ == Interpolation::Cubic
                    ? rotation_track_values(rotation_tracks(clip.skeleton, true), values)
                    : motion::ChannelMatrix()) {}

namespace {
// The rows are the clip's and the unwrapping is the same: then `other`'s values are this one's.
bool unwrapped_alike(const motion::Clip& clip, Interpolation interpolation, const KeyValues& other) {
  return interpolation != Interpolation::Raw && other.interpolation != Interpolation::Raw &&
         other.values.rows() == clip.values.rows() && other.values.cols() == clip.values.cols();
}
}  // namespace

KeyValues::KeyValues(const motion::Clip& clip, Interpolation interpolation_, const KeyValues& other)
    : interpolation(interpolation_),
      values(unwrapped_alike(clip, interpolation_, other) ? other.values
             : interpolation_ == Interpolation::Raw       ? clip.values
                                                          : unwrap_rotation_channels(clip)),
      rotations(interpolation_ == Interpolation::Cubic
                    ? rotation_track_values(rotation_tracks(clip.skeleton, true), values)
                    : motion::ChannelMatrix()) {}

Interpolator::Interpolator(const motion::Clip& clip, Interpolation interpolation, const KeyValues* shared)
    : interpolation_(interpolation) {
  if (!fits(shared, clip, interpolation)) {
    owned_.emplace(clip, interpolation);
    shared = &*owned_;
  }
  values_ = &shared->values;
  rotations_ = &shared->rotations;
  if (interpolation == Interpolation::Slerp) {
    tracks_ = rotation_tracks(clip.skeleton, false);
    qa_.resize(tracks_.size());
    qb_.resize(tracks_.size());
    arc_.resize(tracks_.size());
    arc_sin_.resize(tracks_.size());
  } else if (interpolation == Interpolation::Cubic) {
    tracks_ = rotation_tracks(clip.skeleton, true);
    const auto channels = static_cast<std::size_t>(values_->cols());
    const auto components = static_cast<std::size_t>(track_components(tracks_));
    channel_m0_.resize(channels);
    channel_m1_.resize(channels);
    for (std::vector<double>* v : {&rotation_p0_, &rotation_p1_, &rotation_m0_, &rotation_m1_}) v->resize(components);
    moments_.resize(4 * (channels + components));
    std::vector<char> in_quaternion(channels, 0);
    for (const RotationTrack& track : tracks_)
      if (track.kind == RotationTrack::Kind::Quaternion)
        for (const int c : track.columns) in_quaternion[static_cast<std::size_t>(c)] = 1;
    for (std::size_t c = 0; c < channels; ++c)
      if (!in_quaternion[c]) angle_free_channels_.push_back(static_cast<int>(c));
    angle_free_.assign(channels, 0);
    for (const int c : angle_free_channels_) angle_free_[static_cast<std::size_t>(c)] = 1;
    while (leading_quaternions_ < tracks_.size() &&
           tracks_[leading_quaternions_].kind == RotationTrack::Kind::Quaternion &&
           tracks_[leading_quaternions_].first == static_cast<int>(4 * leading_quaternions_))
      ++leading_quaternions_;
    joint_count_ = clip.skeleton.joints.size();
    channel_joint_.assign(channels, 0);
    for (std::size_t j = 0; j < joint_count_; ++j) {
      const motion::Joint& joint = clip.skeleton.joints[j];
      for (std::size_t c = 0; c < joint.channels.size(); ++c)
        channel_joint_[static_cast<std::size_t>(joint.first_channel) + c] = static_cast<int>(j);
    }
  }
}

TangentWeights& Interpolator::weights(int length) {
  TangentWeights& w = weight_cache_[static_cast<std::size_t>(length) % weight_cache_.size()];
  w.set_length(length);  // nothing when it holds this length already
  return w;
}

const TangentWeights& Interpolator::estimate_weights(int length) {
  if (estimate_weight_cache_.empty()) estimate_weight_cache_.resize(kEstimateWeightSlots);
  TangentWeights& w = estimate_weight_cache_[static_cast<std::size_t>(length) % kEstimateWeightSlots];
  w.set_length(length, false);
  return w;
}

void Interpolator::set_segment(int a, int b) {
  a_ = a;
  b_ = b;
  if (interpolation_ == Interpolation::Slerp) set_slerp_segment();
  if (interpolation_ == Interpolation::Cubic) set_cubic_segment();
}

void Interpolator::set_slerp_segment() {
  for (std::size_t j = 0; j < tracks_.size(); ++j) {
    track_rotation(tracks_[j], values_->row(a_).data(), qa_[j].coeffs().data());
    track_rotation(tracks_[j], values_->row(b_).data(), qb_[j].coeffs().data());
    double cosine = qa_[j].dot(qb_[j]);
    if (cosine < 0.0) {
      qb_[j].coeffs() = -qb_[j].coeffs();
      cosine = -cosine;
    }
    arc_[j] = std::acos(std::min(1.0, cosine));
    arc_sin_[j] = std::sin(arc_[j]);
  }
}

MOCAPKF_AVX2_CLONES
void Interpolator::set_cubic_segment() {
  weights_ = &weights(b_ - a_);
  const std::size_t channels = channel_m0_.size();
  const std::size_t components = rotation_m0_.size();
  // The weighted sums of the interior frames, row by row (rows are contiguous).
  std::fill(channel_m0_.begin(), channel_m0_.end(), 0.0);
  std::fill(channel_m1_.begin(), channel_m1_.end(), 0.0);
  std::fill(rotation_m0_.begin(), rotation_m0_.end(), 0.0);
  std::fill(rotation_m1_.begin(), rotation_m1_.end(), 0.0);
  for (int t = a_ + 1; t < b_; ++t) {
    const double w0 = weights_->w0()[t - a_ - 1];
    const double w1 = weights_->w1()[t - a_ - 1];
    add_weighted(w0, w1, values_->row(t).data(), channels, channel_m0_.data(), channel_m1_.data());
    add_weighted(w0, w1, rotations_->row(t).data(), components, rotation_m0_.data(), rotation_m1_.data());
  }
  finish_cubic_segment();
}

MOCAPKF_AVX2_CLONES
void Interpolator::finish_cubic_segment(bool estimated) {
  const std::size_t channels = channel_m0_.size();
  const std::size_t components = rotation_m0_.size();
  const double* va = values_->row(a_).data();
  const double* vb = values_->row(b_).data();
  auto channel = [&](std::size_t c) {
    weights_->tangents(va[c], vb[c], channel_m0_[c], channel_m1_[c], channel_m0_[c], channel_m1_[c]);
  };
  if (estimated)
    for (const int c : estimate_channels_) channel(static_cast<std::size_t>(c));
  else
    for (std::size_t c = 0; c < channels; ++c) channel(c);
  if (components == 0) return;
  const double* ra = rotations_->row(a_).data();
  const double* rb = rotations_->row(b_).data();
  const std::size_t tracks = estimated ? estimate_tracks_.size() : tracks_.size();
  for (std::size_t i = 0; i < tracks; ++i) {
    const RotationTrack& track = tracks_[estimated ? static_cast<std::size_t>(estimate_tracks_[i]) : i];
    // The second key on the first one's side: the interior frames follow the first key's side
    // (rotations_ is continuous in time), so the fit sees one smooth curve.
    double dot = 0.0;
    for (int i = 0; i < track.size(); ++i) dot += ra[track.first + i] * rb[track.first + i];
    const double sign = dot < 0.0 ? -1.0 : 1.0;
    if (track.kind == RotationTrack::Kind::Quaternion) {  // the same per component, as vectors
      const auto k = static_cast<std::size_t>(track.first);
      const Quad p0 = load_quad(ra + k), p1 = sign * load_quad(rb + k);
      Quad m0, m1;
      weights_->tangents(p0, p1, load_quad(rotation_m0_.data() + k), load_quad(rotation_m1_.data() + k), m0, m1);
      store_quad(rotation_p0_.data() + k, p0);
      store_quad(rotation_p1_.data() + k, p1);
      store_quad(rotation_m0_.data() + k, m0);
      store_quad(rotation_m1_.data() + k, m1);
      continue;
    }
    for (int i = 0; i < track.size(); ++i) {
      const auto k = static_cast<std::size_t>(track.first + i);
      rotation_p0_[k] = ra[k];
      rotation_p1_[k] = sign * rb[k];
      weights_->tangents(rotation_p0_[k], rotation_p1_[k], rotation_m0_[k], rotation_m1_[k], rotation_m0_[k],
                         rotation_m1_[k]);
    }
  }
}

bool Interpolator::select_estimate_columns(const char* joints, bool for_quaternions) {
  const bool all = joints == nullptr;
  if (estimate_selected_ && all == estimate_all_ && for_quaternions == estimate_for_quaternions_ &&
      (all || std::equal(estimate_joints_.begin(), estimate_joints_.end(), joints)))
    return false;
  estimate_selected_ = true;
  estimate_all_ = all;
  estimate_for_quaternions_ = for_quaternions;
  if (all)
    estimate_joints_.clear();
  else
    estimate_joints_.assign(joints, joints + joint_count_);
  estimate_channels_.clear();
  for (std::size_t c = 0; c < channel_joint_.size(); ++c)
    if ((all || joints[channel_joint_[c]] != 0) && (!for_quaternions || angle_free_[c] != 0))
      estimate_channels_.push_back(static_cast<int>(c));
  estimate_tracks_.clear();
  estimate_components_.clear();
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (all || joints[tracks_[i].joint] != 0) {
      estimate_tracks_.push_back(static_cast<int>(i));
      for (int k = 0; k < tracks_[i].size(); ++k) estimate_components_.push_back(tracks_[i].first + k);
    }
  // The same columns as runs of consecutive ones, which move_moments walks without an index each.
  auto runs = [](const std::vector<int>& columns, std::vector<ColumnRun>& out) {
    out.clear();
    for (const int c : columns)
      if (!out.empty() && out.back().first + out.back().count == c)
        ++out.back().count;
      else
        out.push_back({c, 1});
  };
  runs(estimate_channels_, estimate_channel_runs_);
  runs(estimate_components_, estimate_component_runs_);
  return true;
}

MOCAPKF_AVX2_CLONES
void Interpolator::move_moments(int from, int to, double sign) {
  const std::size_t channels = channel_m0_.size();
  double* m = moments_.data();
  for (int t = from; t <= to; ++t) {
    const double p = t - estimate_a_;
    const Quad w{sign, sign * p, sign * p * p, sign * p * p * p};
    // Column c's four moments (at 4c) += w · its value, run by run.
    auto move = [&](const std::vector<ColumnRun>& runs, const double* values, std::size_t offset) {
      for (const ColumnRun& run : runs) {
        const double* x = values + run.first;
        double* k = m + 4 * (offset + static_cast<std::size_t>(run.first));
        for (int n = 0; n < run.count; ++n, k += 4) store_quad(k, load_quad(k) + w * splat_quad(x[n]));
      }
    };
    move(estimate_channel_runs_, values_->row(t).data(), 0);
    move(estimate_component_runs_, rotations_->row(t).data(), channels);
  }
}

MOCAPKF_AVX2_CLONES
void Interpolator::estimate_segment(int a, int b, const char* joints, bool for_quaternions) {
  const std::size_t channels = channel_m0_.size();
  double* m = moments_.data();
  // Only the columns the caller reads: most of a cubic check's quick rejection is one joint's chain.
  const bool new_columns = select_estimate_columns(joints, for_quaternions);
  // Carried over while that moves fewer frames than summing afresh, and at most 64 times in a
  // row, so the rounding of the differences stays far below the checker's margin.
  const bool carry = !new_columns && estimate_a_ >= 0 && estimate_a_ < estimate_b_ &&
                     std::abs(a - estimate_a_) + std::abs(b - estimate_b_) < b - a && estimate_updates_ < 64;
  if (!carry) {
    // Only the estimate's columns: no other is read until they are chosen and zeroed here.
    for (const int c : estimate_channels_) store_quad(m + 4 * static_cast<std::size_t>(c), splat_quad(0.0));
    for (const int i : estimate_components_)
      store_quad(m + 4 * (channels + static_cast<std::size_t>(i)), splat_quad(0.0));
    estimate_a_ = a;
    estimate_b_ = a + 1;  // no interior frame
    estimate_updates_ = 0;
  } else {
    ++estimate_updates_;
  }
  // Four consecutive columns' moments (16 values from 4k) transposed are one quad per power
  // across the columns: the per-column formulas below then run on the four at once, each lane
  // through the same operations as one column alone, and the quads are transposed back.
  if (a != estimate_a_) {
    // About the new anchor: t − a = (t − estimate_a_) + d.
    const double d = estimate_a_ - a;
    auto shift = [&](auto& j0, auto& j1, auto& j2, auto& j3) {
      j3 += 3.0 * d * j2 + 3.0 * d * d * j1 + d * d * d * j0;
      j2 += 2.0 * d * j1 + d * d * j0;
      j1 += d * j0;
    };
    auto shift_runs = [&](const std::vector<ColumnRun>& runs, std::size_t offset) {
      for (const ColumnRun& run : runs) {
        double* j = m + 4 * (offset + static_cast<std::size_t>(run.first));
        int n = 0;
        for (; n + 4 <= run.count; n += 4, j += 16) {
          Quad j0, j1, j2, j3;
          transpose_quads(load_quad(j), load_quad(j + 4), load_quad(j + 8), load_quad(j + 12), j0, j1, j2, j3);
          shift(j0, j1, j2, j3);
          Quad c0, c1, c2, c3;
          transpose_quads(j0, j1, j2, j3, c0, c1, c2, c3);
          store_quad(j, c0);
          store_quad(j + 4, c1);
          store_quad(j + 8, c2);
          store_quad(j + 12, c3);
        }
        for (; n < run.count; ++n, j += 4) shift(j[0], j[1], j[2], j[3]);
      }
    };
    shift_runs(estimate_channel_runs_, 0);
    shift_runs(estimate_component_runs_, channels);
  }
  const int old_first = estimate_a_ + 1, old_last = estimate_b_ - 1;
  estimate_a_ = a;
  estimate_b_ = b;
  // From interior frames old_first … old_last to a + 1 … b − 1, end by end.
  if (a + 1 < old_first) move_moments(a + 1, std::min(old_first - 1, b - 1), 1.0);
  if (a + 1 > old_first) move_moments(old_first, std::min(a, old_last), -1.0);
  if (b - 1 > old_last) move_moments(std::max(old_last + 1, a + 1), b - 1, 1.0);
  if (b - 1 < old_last) move_moments(std::max(b, old_first), old_last, -1.0);
  a_ = a;
  b_ = b;
  weights_ = &estimate_weights(b - a);
  const std::array<double, 3>& p0 = weights_->poly0();
  const std::array<double, 3>& p1 = weights_->poly1();
  auto sums = [&](const auto& j1, const auto& j2, const auto& j3, auto& y0, auto& y1) {
    y0 = p0[0] * j1 + p0[1] * j2 + p0[2] * j3;
    y1 = p1[0] * j1 + p1[1] * j2 + p1[2] * j3;
  };
  auto sum_runs = [&](const std::vector<ColumnRun>& runs, std::size_t offset, double* m0, double* m1) {
    for (const ColumnRun& run : runs) {
      const auto first = static_cast<std::size_t>(run.first);
      const double* j = m + 4 * (offset + first);
      int n = 0;
      for (; n + 4 <= run.count; n += 4, j += 16) {
        Quad j0, j1, j2, j3, y0, y1;
        transpose_quads(load_quad(j), load_quad(j + 4), load_quad(j + 8), load_quad(j + 12), j0, j1, j2, j3);
        sums(j1, j2, j3, y0, y1);
        store_quad(m0 + first + static_cast<std::size_t>(n), y0);
        store_quad(m1 + first + static_cast<std::size_t>(n), y1);
      }
      for (; n < run.count; ++n, j += 4)
        sums(j[1], j[2], j[3], m0[first + static_cast<std::size_t>(n)], m1[first + static_cast<std::size_t>(n)]);
    }
  };
  sum_runs(estimate_channel_runs_, 0, channel_m0_.data(), channel_m1_.data());
  sum_runs(estimate_component_runs_, channels, rotation_m0_.data(), rotation_m1_.data());
  finish_cubic_segment(true);
}

Interpolator::CubicSegment Interpolator::cubic_segment() const {
  return {channel_m0_.data(),  channel_m1_.data(),  rotation_p0_.data(),
          rotation_p1_.data(), rotation_m0_.data(), rotation_m1_.data()};
}

void Interpolator::frame(int t, double* out) const {
  const Eigen::Index channels = values_->cols();
  const double* ra = values_->row(a_).data();
  const double* rb = values_->row(b_).data();
  if (t == a_ || t == b_) {
    const double* r = t == a_ ? ra : rb;
    for (Eigen::Index c = 0; c < channels; ++c) out[c] = r[c];
    return;
  }
  if (interpolation_ == Interpolation::Cubic) {
    cubic_frame(t, out, nullptr, nullptr, false);
    return;
  }
  const double w = static_cast<double>(t - a_) / static_cast<double>(b_ - a_);
  for (Eigen::Index c = 0; c < channels; ++c) out[c] = (1.0 - w) * ra[c] + w * rb[c];

  for (std::size_t j = 0; j < tracks_.size(); ++j) {
    Eigen::Quaterniond q;
    if (arc_sin_[j] > 1e-9) {
      const double wa = std::sin((1.0 - w) * arc_[j]) / arc_sin_[j];
      const double wb = std::sin(w * arc_[j]) / arc_sin_[j];
      q.coeffs() = wa * qa_[j].coeffs() + wb * qb_[j].coeffs();
    } else {  // (nearly) the same rotation at both keys: the chord is the arc
      q.coeffs() = (1.0 - w) * qa_[j].coeffs() + w * qb_[j].coeffs();
    }
    set_euler(tracks_[j], q, out);
  }
}

void Interpolator::frame(int t, double* out, double* quaternions, bool with_angles) const {
  if (interpolation_ != Interpolation::Cubic) {
    frame(t, out);
    return;
  }
  if (t != a_ && t != b_) {
    cubic_frame(t, out, nullptr, quaternions, with_angles);
    return;
  }
  // A key: its stored values, and its rotations as the tracks hold them (the sign of a
  // quaternion does not change its rotation).
  const double* values = values_->row(t).data();
  std::copy(values, values + values_->cols(), out);
  const double* rotations = rotations_->row(t).data();
  std::copy(rotations, rotations + rotations_->cols(), quaternions);
}

void Interpolator::frame_with_estimates(int t, double* out, double* quaternions) const {
  if (interpolation_ == Interpolation::Cubic && t != a_ && t != b_)
    cubic_frame(t, out, nullptr, quaternions, false, true);
  else
    frame(t, out, quaternions);
}

void Interpolator::set_euler_angles(const motion::ChannelMatrix& quaternions, motion::ChannelMatrix& out) const {
  if (quaternions.rows() != out.rows() || quaternions.cols() != rotations_->cols() || out.cols() != values_->cols())
    throw std::invalid_argument("set_euler_angles: " + std::to_string(quaternions.rows()) + " × " +
                                std::to_string(quaternions.cols()) + " quaternion values for " +
                                std::to_string(out.rows()) + " × " + std::to_string(out.cols()) + " values");
  set_euler_angles(quaternions.data(), out.data(), static_cast<std::size_t>(out.rows()));
}

void Interpolator::set_euler_angles(const double* quaternions, double* out, std::size_t rows) const {
  if (interpolation_ != Interpolation::Cubic || rows == 0) return;
  // One track at a time: its rows' components and estimates gathered into runs, converted, and
  // the angles scattered back.
  std::vector<double> buffer(14 * rows);
  double* q = buffer.data();             // x, y, z, w: 4 runs
  double* radians = q + 4 * rows;        // 3 runs
  double* degrees = radians + 3 * rows;  // 3 runs: estimates in, angles out
  double* scratch = degrees + 3 * rows;  // 2 runs
  const auto q_stride = static_cast<std::size_t>(rotations_->cols());
  const auto out_stride = static_cast<std::size_t>(values_->cols());
  for (const RotationTrack& track : tracks_) {
    if (track.kind != RotationTrack::Kind::Quaternion) continue;
    const double* from = quaternions + track.first;
    for (std::size_t t = 0; t < rows; ++t, from += q_stride)
      for (std::size_t i = 0; i < 4; ++i) q[i * rows + t] = from[i];
    const std::array<std::size_t, 3> columns{static_cast<std::size_t>(track.columns[0]),
                                             static_cast<std::size_t>(track.columns[1]),
                                             static_cast<std::size_t>(track.columns[2])};
    const double* row = out;
    for (std::size_t t = 0; t < rows; ++t, row += out_stride)
      for (std::size_t i = 0; i < 3; ++i) degrees[i * rows + t] = row[columns[i]];
    quaternions_to_euler_fast(track.order, rows, q, q + rows, q + 2 * rows, q + 3 * rows, radians, radians + rows,
                              radians + 2 * rows, scratch);
    nearest_euler_triples(track.order.axes[0] == track.order.axes[2], rows, radians, radians + rows, radians + 2 * rows,
                          degrees, degrees + rows, degrees + 2 * rows);
    double* to = out;
    for (std::size_t t = 0; t < rows; ++t, to += out_stride)
      for (std::size_t i = 0; i < 3; ++i) to[columns[i]] = degrees[i * rows + t];
  }
}

std::vector<int> Interpolator::quaternion_joints(std::size_t joints) const {
  if (interpolation_ != Interpolation::Cubic) return std::vector<int>(joints, -1);
  return quaternion_columns(tracks_, joints);
}

void Interpolator::frame_of_joints(int t, double* out, double* quaternions, const char* joints) const {
  if (interpolation_ == Interpolation::Cubic && t != a_ && t != b_)
    cubic_frame(t, out, joints, quaternions, false);
  else
    frame(t, out, quaternions);
}

void Interpolator::frame_of_joints(int t, double* out, const char* joints) const {
  if (interpolation_ == Interpolation::Cubic && t != a_ && t != b_)
    cubic_frame(t, out, joints, nullptr, false);
  else
    frame(t, out);
}

MOCAPKF_AVX2_CLONES
void Interpolator::cubic_frame(int t, double* out, const char* joints, double* quaternions, bool with_angles,
                               bool estimates) const {
  const std::size_t channels = channel_m0_.size();
  const double s = static_cast<double>(t - a_) / static_cast<double>(b_ - a_);
  const HermiteBasis h = hermite_basis(s);
  const double* ra = values_->row(a_).data();
  const double* rb = values_->row(b_).data();
  auto flagged = [&](std::size_t c) { return joints == nullptr || joints[channel_joint_[c]] != 0; };
  if (quaternions != nullptr && !with_angles && !estimates) {
    // A quaternion track's channels would only pick its Euler triple: not needed here.
    for (const int c : angle_free_channels_)
      if (flagged(static_cast<std::size_t>(c))) out[c] = hermite(h, ra[c], channel_m0_[c], rb[c], channel_m1_[c]);
  } else if (joints == nullptr) {
    for (std::size_t c = 0; c < channels; ++c) out[c] = hermite(h, ra[c], channel_m0_[c], rb[c], channel_m1_[c]);
  } else {
    for (std::size_t c = 0; c < channels; ++c)
      if (flagged(c)) out[c] = hermite(h, ra[c], channel_m0_[c], rb[c], channel_m1_[c]);
  }
  const double* p0 = rotation_p0_.data();
  const double* m0 = rotation_m0_.data();
  const double* p1 = rotation_p1_.data();
  const double* m1 = rotation_m1_.data();
  // One track from its components' curve values q (size() of them; overwritten by the chord when
  // the curve passes through zero): its rotation, normalised, as angles and/or a quaternion.
  auto finish = [&](const RotationTrack& track, double* q) {
    double norm = 0.0;
    for (int i = 0; i < track.size(); ++i) norm += q[i] * q[i];
    if (!(norm > 1e-24)) {
      // Tangents so wild the curve passes through zero: the chord instead (the keys are on one
      // side, so it is at least 1/√2 long).
      norm = 0.0;
      for (int i = 0; i < track.size(); ++i) {
        const auto k = static_cast<std::size_t>(track.first + i);
        q[i] = (1.0 - s) * p0[k] + s * p1[k];
        norm += q[i] * q[i];
      }
    }
    if (track.kind == RotationTrack::Kind::Axis) {
      const double degrees = motion::rad_to_deg(2.0 * std::atan2(q[1], q[0]));
      out[track.columns[0]] = nearest_turn(degrees, out[track.columns[0]]);
      return;
    }
    const double inverse = 1.0 / std::sqrt(norm);
    if (quaternions != nullptr) {
      for (int i = 0; i < 4; ++i) quaternions[track.first + i] = q[i] * inverse;
      if (!with_angles) return;
    }
    Eigen::Quaterniond rotation;
    rotation.coeffs() << q[0] * inverse, q[1] * inverse, q[2] * inverse, q[3] * inverse;
    set_euler(track, rotation, out);
  };
  if (joints != nullptr) {
    // A quaternion track wanted as a quaternion (the checker's quick rejection): its curve as one
    // quad, then finish()'s norm, inverse and scaling, the same operations.
    const bool as_quaternions = quaternions != nullptr && !with_angles && !estimates;
    const Quad h00 = splat_quad(h.h00), h10 = splat_quad(h.h10), h01 = splat_quad(h.h01), h11 = splat_quad(h.h11);
    for (const RotationTrack& track : tracks_) {
      if (joints[track.joint] == 0) continue;
      if (as_quaternions && track.kind == RotationTrack::Kind::Quaternion) {
        const auto k = static_cast<std::size_t>(track.first);
        const Quad c =
            h00 * load_quad(p0 + k) + h10 * load_quad(m0 + k) + h01 * load_quad(p1 + k) + h11 * load_quad(m1 + k);
        const double norm = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
        if (norm > 1e-24) {
          store_quad(quaternions + k, c * splat_quad(1.0 / std::sqrt(norm)));
          continue;
        }
      }
      std::array<double, 4> q{};
      for (int i = 0; i < track.size(); ++i) {
        const auto k = static_cast<std::size_t>(track.first + i);
        q[static_cast<std::size_t>(i)] = hermite(h, p0[k], m0[k], p1[k], m1[k]);
      }
      finish(track, q.data());
    }
    return;
  }
  // Quaternions without angles: the leading quaternion tracks straight into `quaternions`, each
  // step (curves, norms, the chord where a curve passes through zero, inverses, scaling) one loop
  // over the tracks, which vectorises. The same operations in the same order as finish() per
  // track, so the same bits.
  std::size_t done = 0;
  if (quaternions != nullptr && !with_angles) {
    done = leading_quaternions_;
    for (std::size_t k = 0; k < 4 * done; ++k) quaternions[k] = hermite(h, p0[k], m0[k], p1[k], m1[k]);
    constexpr std::size_t kChunk = 32;
    std::array<double, kChunk> norm, inverse;
    for (std::size_t first = 0; first < done; first += kChunk) {
      const std::size_t count = std::min(kChunk, done - first);
      double* q = quaternions + 4 * first;
      // Squared norms four tracks at a time: their quads transposed to one per component, then
      // ((x² + y²) + z²) + w² in each lane, as one track alone; the last few one by one.
      std::size_t i = 0;
      for (; i + 4 <= count; i += 4) {
        Quad x, y, z, w;
        transpose_quads(load_quad(q + 4 * i), load_quad(q + 4 * i + 4), load_quad(q + 4 * i + 8),
                        load_quad(q + 4 * i + 12), x, y, z, w);
        store_quad(norm.data() + i, x * x + y * y + z * z + w * w);
      }
      for (; i < count; ++i)
        norm[i] = q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] + q[4 * i + 2] * q[4 * i + 2] +
                  q[4 * i + 3] * q[4 * i + 3];
      int degenerate = 0;
      for (std::size_t i = 0; i < count; ++i) degenerate |= !(norm[i] > 1e-24);
      for (std::size_t i = 0; i < count && degenerate != 0; ++i)
        if (!(norm[i] > 1e-24)) {
          norm[i] = 0.0;
          for (std::size_t c = 0; c < 4; ++c) {
            const std::size_t k = 4 * (first + i) + c;
            q[4 * i + c] = (1.0 - s) * p0[k] + s * p1[k];
            norm[i] += q[4 * i + c] * q[4 * i + c];
          }
        }
      for (std::size_t i = 0; i < count; ++i) inverse[i] = 1.0 / std::sqrt(norm[i]);
      for (std::size_t i = 0; i < count; ++i) store_quad(q + 4 * i, load_quad(q + 4 * i) * splat_quad(inverse[i]));
    }
  }
  // Every other track: the curves of a run of whole tracks' components in one loop (it
  // vectorises; the tracks' components lie one after another), then each track of the run.
  constexpr std::size_t kRun = 128;
  std::array<double, kRun> curve;
  for (std::size_t i = done; i < tracks_.size();) {
    const auto begin = static_cast<std::size_t>(tracks_[i].first);
    std::size_t next = i;
    while (next < tracks_.size() &&
           static_cast<std::size_t>(tracks_[next].first + tracks_[next].size()) - begin <= kRun)
      ++next;
    const auto end = static_cast<std::size_t>(tracks_[next - 1].first + tracks_[next - 1].size());
    for (std::size_t k = begin; k < end; ++k) curve[k - begin] = hermite(h, p0[k], m0[k], p1[k], m1[k]);
    for (; i < next; ++i) finish(tracks_[i], curve.data() + (static_cast<std::size_t>(tracks_[i].first) - begin));
  }
}

}  // namespace mocapkf::eval
