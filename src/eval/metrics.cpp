#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "eval/interpolator.hpp"
#include "eval/keys.hpp"
#include "eval/position_error.hpp"
#include "eval/reconstruct.hpp"
#include "eval/rotation_tracks.hpp"

namespace mocapkf::eval {

double paper_error(const motion::Clip& original, const motion::ChannelMatrix& reconstructed, bool wrap) {
  const motion::ChannelMatrix& values = original.values;
  if (reconstructed.rows() != values.rows() || reconstructed.cols() != values.cols())
    throw std::invalid_argument("paper_error: reconstruction is " + std::to_string(reconstructed.rows()) + " × " +
                                std::to_string(reconstructed.cols()) + ", the clip " + original.source + " is " +
                                std::to_string(values.rows()) + " × " + std::to_string(values.cols()));
  check_channel_columns(original);
  if (values.size() == 0) return 0.0;
  const std::size_t columns = static_cast<std::size_t>(values.cols());
  std::vector<double> is_rotation(columns, 0.0);
  for (const motion::Joint& joint : original.skeleton.joints)
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      is_rotation[static_cast<std::size_t>(joint.first_channel) + c] =
          wrap && motion::is_rotation(joint.channels[c]) ? 1.0 : 0.0;
  // Straight through each row with positions masked in, so the loop vectorises.
  const double* __restrict mask = is_rotation.data();
  double sum = 0.0;
  for (Eigen::Index t = 0; t < values.rows(); ++t) {
    const double* __restrict a = reconstructed.data() + static_cast<std::size_t>(t) * columns;
    const double* __restrict b = values.data() + static_cast<std::size_t>(t) * columns;
    double row = 0.0;
    for (std::size_t c = 0; c < columns; ++c) {
      const double raw = a[c] - b[c];
      const double d = raw + mask[c] * (wrap_degrees(raw) - raw);
      row += d * d;
    }
    sum += row;
  }
  return sum / static_cast<double>(values.size());
}

int nearest_rank(double p, int n) {
  // The small tolerance keeps 0.99 · 100 (99.00000000000001 in binary) at rank 99.
  return std::clamp(static_cast<int>(std::ceil(p / 100.0 * n - 1e-9)), 1, std::max(n, 1));
}

Metrics measure(const motion::Clip& clip, const motion::ClipPositions& original_positions, const std::vector<int>& keys,
                Interpolation interpolation, double height, const KeyValues* shared, const SegmentErrors* known) {
  const int frames = clip.frames();
  check_keys(keys, frames);
  const auto joints = static_cast<Eigen::Index>(clip.skeleton.joints.size());
  if (original_positions.rows() != frames || original_positions.cols() != 3 * joints)
    throw std::invalid_argument("measure: original positions are " + std::to_string(original_positions.rows()) + " × " +
                                std::to_string(original_positions.cols()) + ", expected " + std::to_string(frames) +
                                " × " + std::to_string(3 * joints) + " for " + clip.source);

  Metrics m;
  m.frames = frames;
  m.k = static_cast<int>(keys.size());
  m.ratio_pct = 100.0 * m.k / frames;

  // Each frame's error, from `known` where its segment was recorded, else from FK of the rows
  // left, in one blocked pass (faster per frame than skipping the key frames one at a time, whose
  // error is zero anyway: a key is the stored frame up to whole turns). The buffers keep their
  // capacity across the methods and clips a worker thread measures.
  thread_local std::vector<FrameError> errors;
  thread_local std::vector<char> recorded;
  errors.resize(static_cast<std::size_t>(frames));
  recorded.assign(static_cast<std::size_t>(frames), 0);
  int left = frames;
  if (known != nullptr && known->interpolation() == interpolation)
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (const FrameError* e = known->find(keys[i - 1], keys[i])) {
        std::copy(e, e + (keys[i] - keys[i - 1] - 1), errors.begin() + keys[i - 1] + 1);
        std::fill(recorded.begin() + keys[i - 1] + 1, recorded.begin() + keys[i], 1);
        left -= keys[i] - keys[i - 1] - 1;
      }

  // Cubic: FK from the rebuilt quaternions, as the budget checker judges them (the same bits).
  // When only the keys are left (budget's sets: every segment was recorded), their quaternions
  // are the shared key values' rows, and the rebuild need not keep every frame's.
  const bool cubic = interpolation == Interpolation::Cubic;
  const bool keys_from_shared = cubic && left == static_cast<int>(keys.size()) && shared != nullptr &&
                                shared->interpolation == interpolation && shared->values.rows() == frames &&
                                shared->values.cols() == clip.values.cols();
  motion::ChannelMatrix quaternions;
  const motion::ChannelMatrix rebuilt =
      reconstruct(clip, keys, interpolation, shared, cubic && !keys_from_shared ? &quaternions : nullptr);
  m.paper_error = paper_error(clip, rebuilt, interpolation != Interpolation::Raw);
  m.paper_rmse = std::sqrt(m.paper_error);
  const motion::ChannelMatrix& rotations = keys_from_shared ? shared->rotations : quaternions;

  if (left > 0) {
    // The rows left, in frame order: the whole rebuild when nothing was recorded (no copy).
    motion::ChannelMatrix compact, compact_quaternions;
    if (left < frames) {
      compact.resize(left, rebuilt.cols());
      compact_quaternions.resize(cubic ? left : 0, rotations.cols());
      for (int t = 0, r = 0; t < frames; ++t)
        if (!recorded[static_cast<std::size_t>(t)]) {
          if (cubic) compact_quaternions.row(r) = rotations.row(t);
          compact.row(r++) = rebuilt.row(t);
        }
    }
    motion::ClipPositions rebuilt_positions;
    if (cubic) {
      motion::ForwardKinematics fk(
          clip.skeleton, quaternion_columns(rotation_tracks(clip.skeleton, true), clip.skeleton.joints.size()),
          static_cast<std::size_t>(rotations.cols()));
      fk.clip(left < frames ? compact : rebuilt, left < frames ? compact_quaternions : rotations, rebuilt_positions);
    } else {
      motion::ForwardKinematics fk(clip.skeleton);
      fk.clip(left < frames ? compact : rebuilt, rebuilt_positions);
    }
    for (int t = 0, r = 0; t < frames; ++t)
      if (!recorded[static_cast<std::size_t>(t)])
        errors[static_cast<std::size_t>(t)] =
            frame_position_error(rebuilt_positions.row(r++).data(), original_positions.row(t).data(), joints);
  }
  // Each frame's worst joint, kept for the percentile.
  thread_local std::vector<double> worst;
  worst.resize(static_cast<std::size_t>(frames));
  double sum = 0.0;
  double max = 0.0;
  for (int t = 0; t < frames; ++t) {
    const FrameError& e = errors[static_cast<std::size_t>(t)];
    sum += e.sum;
    max = std::max(max, e.max);
    worst[static_cast<std::size_t>(t)] = e.max;
  }
  if (clip.skeleton.unit_to_cm > 0.0) {
    int within = 0;
    for (const double w : worst) within += length_to_cm(w, clip.skeleton) <= 1.0;
    m.frames_within_1cm = within;
  }
  const auto p99 = worst.begin() + (nearest_rank(99.0, frames) - 1);
  std::nth_element(worst.begin(), p99, worst.end());
  m.pos_p99 = *p99;
  m.pos_mean = joints > 0 ? sum / (static_cast<double>(frames) * static_cast<double>(joints)) : 0.0;
  m.pos_max = max;
  m.pos_mean_pct = length_to_pct(m.pos_mean, height);
  m.pos_max_pct = length_to_pct(m.pos_max, height);
  m.pos_mean_cm = length_to_cm(m.pos_mean, clip.skeleton);
  m.pos_max_cm = length_to_cm(m.pos_max, clip.skeleton);
  m.pos_p99_pct = length_to_pct(m.pos_p99, height);
  m.pos_p99_cm = length_to_cm(m.pos_p99, clip.skeleton);
  return m;
}

}  // namespace mocapkf::eval
