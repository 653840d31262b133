#include "gltf/cubic_animation.hpp"

#include <algorithm>
#include <stdexcept>

#include "eval/cubic_fit.hpp"

namespace mocapkf::gltf {

namespace {

using Vector4 = Eigen::Vector4d;

// A 4-vector of (x, y, z, w) coefficients as a quaternion (not normalised: tangents are vectors).
Eigen::Quaterniond as_quaternion(const Vector4& coeffs) { return Eigen::Quaterniond(coeffs); }

// C · q · C⁻¹ on coefficients: linear in q, so values and tangents are conjugated alike.
Vector4 conjugated(const Eigen::Quaterniond& axis, const Vector4& coeffs) {
  return (axis * as_quaternion(coeffs) * axis.conjugate()).coeffs();
}

// A track's components in `m` row `row` as glTF (x, y, z, w) coefficients: a quaternion track's
// own, an axis track's (cos θ/2, sin θ/2) as a quaternion with only w and that axis.
Vector4 track_coeffs(const eval::RotationTrack& track, const motion::ChannelMatrix& m, Eigen::Index row) {
  const double* p = m.row(row).data() + track.first;
  if (track.kind == eval::RotationTrack::Kind::Quaternion) return Vector4(p[0], p[1], p[2], p[3]);
  Vector4 v = Vector4::Zero();
  v[3] = p[0];
  v[static_cast<int>(track.axis)] = p[1];
  return v;
}

// d/ds of p / |p| where |p| = 1: the tangent's part along p removed (what normalising does to it).
Vector4 normalised_derivative(const Vector4& unit, const Vector4& derivative) {
  return derivative - unit * unit.dot(derivative);
}

// The rotation tracks of one joint, in its rotation order (axis tracks: one per channel).
std::vector<const eval::RotationTrack*> joint_tracks(const motion::Joint& joint, int j,
                                                     const std::vector<eval::RotationTrack>& tracks) {
  std::vector<const eval::RotationTrack*> mine;
  for (const std::uint8_t index : joint.rotation_order)
    for (const eval::RotationTrack& track : tracks)
      if (track.joint == j && (track.kind == eval::RotationTrack::Kind::Quaternion ||
                               track.columns[0] == joint.first_channel + static_cast<int>(index))) {
        if (std::find(mine.begin(), mine.end(), &track) == mine.end()) mine.push_back(&track);
      }
  return mine;
}

}  // namespace

Animation cubic_animation(const motion::Clip& analysed, const std::vector<int>& keys, int first_frame) {
  Animation animation = key_animation(analysed, keys, first_frame, Sampling::CubicSpline);
  const eval::CubicCurves curves = eval::cubic_curves(analysed, keys);
  const auto segments = static_cast<Eigen::Index>(keys.size()) - 1;
  for (JointTrack& out : animation.tracks) {
    const motion::Joint& joint = analysed.skeleton.joints[static_cast<std::size_t>(out.joint)];
    // Positions: the channel's own curve, in its component of the translation.
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      if (motion::is_rotation(joint.channels[c])) continue;
      const int axis = static_cast<int>(motion::axis_of(joint.channels[c]));
      const int column = joint.first_channel + static_cast<int>(c);
      for (Eigen::Index k = 0; k < segments; ++k) {
        const double seconds = curves.segment_seconds(static_cast<int>(k));
        out.translation_out[static_cast<std::size_t>(k)][axis] = curves.channel_out(k, column) / seconds;
        out.translation_in[static_cast<std::size_t>(k) + 1][axis] = curves.channel_in(k, column) / seconds;
      }
    }
    if (out.rotations.empty()) continue;
    const std::vector<const eval::RotationTrack*> mine = joint_tracks(joint, out.joint, curves.tracks);
    const bool product = mine.size() == 2 && mine[0]->kind == eval::RotationTrack::Kind::Axis;
    if (mine.empty() || (mine.size() != 1 && !product))
      throw std::invalid_argument(analysed.source + ": joint '" + joint.name +
                                  "' has rotation channels about no Euler order; its cubic curves have no glTF "
                                  "sampler (use --interp slerp)");
    const auto value = [&](Eigen::Index k) -> Vector4 {
      if (!product) return track_coeffs(*mine[0], curves.rotation_values, k);
      return (as_quaternion(track_coeffs(*mine[0], curves.rotation_values, k)) *
              as_quaternion(track_coeffs(*mine[1], curves.rotation_values, k)))
          .coeffs();
    };
    // A tangent at key `k` from the tracks' tangents `m` (row `row`): the track's own, or for a
    // product a·b the derivative of normalise(a)·normalise(b) there (product rule).
    const auto tangent = [&](Eigen::Index k, const motion::ChannelMatrix& m, Eigen::Index row) -> Vector4 {
      if (!product) return track_coeffs(*mine[0], m, row);
      const Vector4 a = track_coeffs(*mine[0], curves.rotation_values, k);
      const Vector4 b = track_coeffs(*mine[1], curves.rotation_values, k);
      const Vector4 da = normalised_derivative(a, track_coeffs(*mine[0], m, row));
      const Vector4 db = normalised_derivative(b, track_coeffs(*mine[1], m, row));
      return (as_quaternion(da) * as_quaternion(b)).coeffs() + (as_quaternion(a) * as_quaternion(db)).coeffs();
    };
    for (Eigen::Index k = 0; k <= segments; ++k)
      out.rotations[static_cast<std::size_t>(k)] = as_quaternion(conjugated(joint.axis, value(k)));
    for (Eigen::Index k = 0; k < segments; ++k) {
      const double seconds = curves.segment_seconds(static_cast<int>(k));
      out.rotation_out[static_cast<std::size_t>(k)] =
          conjugated(joint.axis, tangent(k, curves.rotation_out, k)) / seconds;
      out.rotation_in[static_cast<std::size_t>(k) + 1] =
          conjugated(joint.axis, tangent(k + 1, curves.rotation_in, k)) / seconds;
    }
  }
  check_tangents(animation);
  return animation;
}

}  // namespace mocapkf::gltf
