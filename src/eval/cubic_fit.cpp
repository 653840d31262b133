#include "eval/cubic_fit.hpp"

#include "eval/interpolator.hpp"
#include "eval/keys.hpp"

namespace mocapkf::eval {

CubicCurves cubic_curves(const motion::Clip& clip, const std::vector<int>& keys, const KeyValues* shared) {
  check_keys(keys, clip.frames());
  Interpolator interpolator(clip, Interpolation::Cubic, shared);
  const motion::ChannelMatrix& values = interpolator.unwrapped();
  const motion::ChannelMatrix& rotations = interpolator.rotations();
  CubicCurves out;
  out.keys = keys;
  out.frame_time = clip.frame_time;
  out.tracks = interpolator.tracks();
  const auto k = static_cast<Eigen::Index>(keys.size());
  const Eigen::Index channels = values.cols();
  const Eigen::Index components = track_components(out.tracks);
  out.channel_values.resize(k, channels);
  out.channel_out.resize(k - 1, channels);
  out.channel_in.resize(k - 1, channels);
  out.rotation_values.resize(k, components);
  out.rotation_out.resize(k - 1, components);
  out.rotation_in.resize(k - 1, components);
  for (Eigen::Index i = 0; i < k; ++i) out.channel_values.row(i) = values.row(keys[static_cast<std::size_t>(i)]);
  std::vector<double> sign(out.tracks.size(), 1.0);  // the chain's sign of the current segment's first key
  for (Eigen::Index i = 0; i + 1 < k; ++i) {
    interpolator.set_segment(keys[static_cast<std::size_t>(i)], keys[static_cast<std::size_t>(i) + 1]);
    const Interpolator::CubicSegment s = interpolator.cubic_segment();
    for (Eigen::Index c = 0; c < channels; ++c) {
      out.channel_out(i, c) = s.channel_m0[c];
      out.channel_in(i, c) = s.channel_m1[c];
    }
    for (std::size_t j = 0; j < out.tracks.size(); ++j) {
      const RotationTrack& track = out.tracks[j];
      for (int c = track.first; c < track.first + track.size(); ++c) {
        // The segment's own curve has its first key as rotation_track_values holds it; the chain
        // may hold that key negated, and the whole segment (values and tangents) with it.
        if (i == 0) out.rotation_values(0, c) = s.rotation_p0[c];
        out.rotation_values(i + 1, c) = sign[j] * s.rotation_p1[c];
        out.rotation_out(i, c) = sign[j] * s.rotation_m0[c];
        out.rotation_in(i, c) = sign[j] * s.rotation_m1[c];
      }
      // The next segment starts from that key as the track values hold it, which set_segment
      // took negated here when it lay on the far side of this segment's first key (the same test).
      const double* ra = rotations.row(keys[static_cast<std::size_t>(i)]).data();
      const double* rb = rotations.row(keys[static_cast<std::size_t>(i) + 1]).data();
      double dot = 0.0;
      for (int c = 0; c < track.size(); ++c) dot += ra[track.first + c] * rb[track.first + c];
      if (dot < 0.0) sign[j] = -sign[j];
    }
  }
  return out;
}

}  // namespace mocapkf::eval
