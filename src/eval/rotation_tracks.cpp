#include "eval/rotation_tracks.hpp"

#include <algorithm>
#include <cmath>

#include "motion/fast_trig.hpp"
#include "motion/target_clones.hpp"

namespace mocapkf::eval {

namespace {

// Half angles (degrees) up to this go through motion::sincos_degrees, well inside its stated range.
constexpr double kFastHalfAngleLimit = 1e5;

// One track's columns over all frames, each a contiguous array, so that every loop below runs
// over frames with the track's axes fixed (and vectorises).
struct TrackScratch {
  explicit TrackScratch(std::size_t frames)
      : half(3 * frames), sin(3 * frames), cos(3 * frames), q(4 * frames), dot(frames) {}
  std::vector<double> half, sin, cos;  // angle k of frame t at k · frames + t
  std::vector<double> q;               // component i of frame t at i · frames + t, before the sign
  std::vector<double> dot;             // frame t's components · frame t − 1's, both before the sign
};

// The sines and cosines of n half angles (degrees): sincos_degrees, branch-free; libm's for the
// rare angle beyond its tested range (or not finite).
MOCAPKF_AVX2_CLONES
void half_sincos(const double* half, std::size_t n, double* sin, double* cos) {
  for (std::size_t i = 0; i < n; ++i) motion::sincos_degrees(half[i], sin[i], cos[i]);
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::abs(half[i]) < kFastHalfAngleLimit)) {
      const double radians = motion::deg_to_rad(half[i]);
      sin[i] = std::sin(radians);
      cos[i] = std::cos(radians);
    }
}

// q = q1(axis a) · q2(axis b) · q3(axis c) for every frame, each qk = (cos, sin · e_axis) of its
// half angle. q1 · q2 = (c1 c2, s1 c2 e_a + c1 s2 e_b + e s1 s2 e_l), l the third axis and e the
// sign of (a, b, l); times q3 every component is then one sum of two products, the same
// products and sums that Eigen's general quaternion product leaves once its zero terms are
// dropped, so the same bits. Components in Eigen's (x, y, z, w) order.
MOCAPKF_AVX2_CLONES
void compose_euler(bool proper, double e, std::size_t n, const double* __restrict s1, const double* __restrict s2,
                   const double* __restrict s3, const double* __restrict c1, const double* __restrict c2,
                   const double* __restrict c3, double* __restrict qw, double* __restrict qa, double* __restrict qb,
                   double* __restrict ql) {
  if (!proper) {  // Tait-Bryan: q3 turns about l
    for (std::size_t t = 0; t < n; ++t) {
      const double pw = c1[t] * c2[t], pa = s1[t] * c2[t], pb = c1[t] * s2[t], pl = e * (s1[t] * s2[t]);
      qw[t] = pw * c3[t] - pl * s3[t];
      qa[t] = pa * c3[t] + e * (pb * s3[t]);
      qb[t] = pb * c3[t] - e * (pa * s3[t]);
      ql[t] = pw * s3[t] + pl * c3[t];
    }
  } else {  // proper Euler: q3 turns about a again
    for (std::size_t t = 0; t < n; ++t) {
      const double pw = c1[t] * c2[t], pa = s1[t] * c2[t], pb = c1[t] * s2[t], pl = e * (s1[t] * s2[t]);
      qw[t] = pw * c3[t] - pa * s3[t];
      qa[t] = pw * s3[t] + pa * c3[t];
      qb[t] = pb * c3[t] + e * (pl * s3[t]);
      ql[t] = pl * c3[t] - e * (pb * s3[t]);
    }
  }
}

// Track `order`'s quaternions of n frames from its angles' sines and cosines (angle k of frame t
// at k · n + t) into q (component i of frame t at i · n + t).
void compose_euler(motion::EulerOrder order, std::size_t n, const double* s, const double* c, double* q) {
  const auto a = static_cast<std::size_t>(order.axes[0]);
  const auto b = static_cast<std::size_t>(order.axes[1]);
  const std::size_t l = 3 - a - b;
  const double e = (b + 3 - a) % 3 == 1 ? 1.0 : -1.0;
  compose_euler(static_cast<std::size_t>(order.axes[2]) != l, e, n, s, s + n, s + 2 * n, c, c + n, c + 2 * n, q + 3 * n,
                q + a * n, q + b * n, q + l * n);
}

// dot[t] = q(t) · q(t − 1) over `size` component arrays of n ≥ 1 frames (dot[0] = 0), summed in
// component order as the sign test always did.
MOCAPKF_AVX2_CLONES
void neighbour_dots(const std::array<const double*, 4>& q, int size, std::size_t n, double* dot) {
  dot[0] = 0.0;
  const double* q0 = q[0];
  for (std::size_t t = 1; t < n; ++t) dot[t] = q0[t] * q0[t - 1];
  for (std::size_t i = 1; i < static_cast<std::size_t>(size); ++i) {
    const double* qi = q[i];
    for (std::size_t t = 1; t < n; ++t) dot[t] += qi[t] * qi[t - 1];
  }
}

}  // namespace

std::vector<RotationTrack> rotation_tracks(const motion::Skeleton& skeleton, bool with_axes) {
  std::vector<RotationTrack> tracks;
  std::vector<RotationTrack> axes;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const motion::Joint& joint = skeleton.joints[j];
    const int rotations = joint.rotation_channel_count();
    if (rotations == 3 && joint.rotation_order.size() == 3) {
      RotationTrack s;
      s.joint = static_cast<int>(j);
      bool valid = true;
      for (std::size_t i = 0; i < 3 && valid; ++i) {
        const std::uint8_t index = joint.rotation_order[i];
        valid = index < joint.channels.size() && motion::is_rotation(joint.channels[index]);
        if (!valid) break;
        s.columns[i] = joint.first_channel + index;
        s.order.axes[i] = motion::axis_of(joint.channels[index]);
      }
      // Two equal neighbouring axes (X X Y) are no Euler order: such a joint stays per channel.
      if (valid && s.order.axes[0] != s.order.axes[1] && s.order.axes[1] != s.order.axes[2]) tracks.push_back(s);
    } else if (with_axes && (rotations == 1 || rotations == 2)) {
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        if (!motion::is_rotation(joint.channels[c])) continue;
        RotationTrack s;
        s.kind = RotationTrack::Kind::Axis;
        s.joint = static_cast<int>(j);
        s.columns[0] = joint.first_channel + static_cast<int>(c);
        s.axis = motion::axis_of(joint.channels[c]);
        axes.push_back(s);
      }
    }
  }
  tracks.insert(tracks.end(), axes.begin(), axes.end());
  int first = 0;
  for (RotationTrack& track : tracks) {
    track.first = first;
    first += track.size();
  }
  return tracks;
}

int track_components(const std::vector<RotationTrack>& tracks) {
  return tracks.empty() ? 0 : tracks.back().first + tracks.back().size();
}

std::vector<int> quaternion_columns(const std::vector<RotationTrack>& tracks, std::size_t joints) {
  std::vector<int> first(joints, -1);
  for (const RotationTrack& track : tracks)
    if (track.kind == RotationTrack::Kind::Quaternion && static_cast<std::size_t>(track.joint) < joints)
      first[static_cast<std::size_t>(track.joint)] = track.first;
  return first;
}

void track_rotation(const RotationTrack& track, const double* row, double* out) {
  if (track.kind == RotationTrack::Kind::Axis) {
    const double half = 0.5 * motion::deg_to_rad(row[track.columns[0]]);
    out[0] = std::cos(half);
    out[1] = std::sin(half);
    return;
  }
  Eigen::Vector3d radians;
  for (int i = 0; i < 3; ++i) radians[i] = motion::deg_to_rad(row[track.columns[static_cast<std::size_t>(i)]]);
  const Eigen::Quaterniond q = motion::euler_to_quaternion(radians, track.order);
  for (int i = 0; i < 4; ++i) out[i] = q.coeffs()[i];
}

motion::ChannelMatrix rotation_track_values(const std::vector<RotationTrack>& tracks,
                                            const motion::ChannelMatrix& values) {
  motion::ChannelMatrix out(values.rows(), track_components(tracks));
  const auto frames = static_cast<std::size_t>(values.rows());
  if (frames == 0) return out;
  // Track by track over all frames: the half angles' sines and cosines in one branch-free loop
  // (motion::sincos_degrees, as FK takes them), the three axis rotations' product in closed form
  // for the track's order, then each frame's sign so that it lies on the previous frame's side
  // of the sphere. This is a cubic analysis's fixed cost per frame.
  TrackScratch scratch(frames);
  const auto in_stride = static_cast<std::size_t>(values.cols());
  const auto out_stride = static_cast<std::size_t>(out.cols());
  for (const RotationTrack& track : tracks) {
    const bool axis = track.kind == RotationTrack::Kind::Axis;
    const std::size_t angles = axis ? 1 : 3;
    for (std::size_t k = 0; k < angles; ++k) {
      const double* __restrict column = values.data() + track.columns[k];
      double* __restrict half = scratch.half.data() + k * frames;
      for (std::size_t t = 0; t < frames; ++t) half[t] = 0.5 * column[t * in_stride];
    }
    half_sincos(scratch.half.data(), angles * frames, scratch.sin.data(), scratch.cos.data());
    std::array<const double*, 4> q{};
    if (axis) {
      q = {scratch.cos.data(), scratch.sin.data(), nullptr, nullptr};
    } else {
      compose_euler(track.order, frames, scratch.sin.data(), scratch.cos.data(), scratch.q.data());
      for (std::size_t i = 0; i < 4; ++i) q[i] = scratch.q.data() + i * frames;
    }
    const auto size = static_cast<std::size_t>(track.size());
    neighbour_dots(q, track.size(), frames, scratch.dot.data());
    double* row = out.data() + track.first;
    double sign = 1.0;  // the frame's dot with the previous frame as stored is sign(t − 1) · dot[t]
    if (size == 4) {
      for (std::size_t t = 0; t < frames; ++t, row += out_stride) {
        sign = (sign * scratch.dot[t] < 0.0) ? -1.0 : 1.0;
        row[0] = sign * q[0][t];
        row[1] = sign * q[1][t];
        row[2] = sign * q[2][t];
        row[3] = sign * q[3][t];
      }
    } else {
      for (std::size_t t = 0; t < frames; ++t, row += out_stride) {
        sign = (sign * scratch.dot[t] < 0.0) ? -1.0 : 1.0;
        row[0] = sign * q[0][t];
        row[1] = sign * q[1][t];
      }
    }
  }
  return out;
}

}  // namespace mocapkf::eval
