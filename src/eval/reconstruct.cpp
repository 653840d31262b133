#include "eval/reconstruct.hpp"

#include "eval/interpolator.hpp"
#include "eval/keys.hpp"

namespace mocapkf::eval {

std::string_view to_string(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Slerp: return "slerp";
    case Interpolation::Raw: return "raw";
    case Interpolation::Cubic: return "cubic";
    case Interpolation::Linear: break;
  }
  return "linear";
}

bool parse_interpolation(std::string_view text, Interpolation& out) {
  if (text == "linear") {
    out = Interpolation::Linear;
    return true;
  }
  if (text == "slerp") {
    out = Interpolation::Slerp;
    return true;
  }
  if (text == "raw") {
    out = Interpolation::Raw;
    return true;
  }
  if (text == "cubic") {
    out = Interpolation::Cubic;
    return true;
  }
  return false;
}

motion::ChannelMatrix reconstruct(const motion::Clip& clip, const std::vector<int>& keys, Interpolation interpolation,
                                  const KeyValues* shared, motion::ChannelMatrix* quaternions) {
  check_keys(keys, clip.frames());
  Interpolator interpolator(clip, interpolation, shared);
  if (interpolation != Interpolation::Cubic) quaternions = nullptr;
  // Key rows are the unwrapped values themselves, copied one by one (not the whole matrix: most
  // rows are rebuilt anyway); the rows between keys are interpolated.
  const motion::ChannelMatrix& unwrapped = interpolator.unwrapped();
  motion::ChannelMatrix out(unwrapped.rows(), unwrapped.cols());
  for (const int key : keys) out.row(key) = unwrapped.row(key);
  if (quaternions != nullptr) {
    quaternions->resize(unwrapped.rows(), interpolator.rotations().cols());
    for (const int key : keys) quaternions->row(key) = interpolator.rotations().row(key);
  }
  if (interpolation == Interpolation::Cubic) {
    // Every frame's curves and quaternions, then all their Euler angles at once (the same values
    // as frame(t, out) one by one, in loops that vectorise); the keys' rows are converted too
    // and then set back to the stored values.
    motion::ChannelMatrix own;
    motion::ChannelMatrix& rotations = quaternions != nullptr ? *quaternions : own;
    if (quaternions == nullptr) {
      rotations.resize(unwrapped.rows(), interpolator.rotations().cols());
      for (const int key : keys) rotations.row(key) = interpolator.rotations().row(key);
    }
    for (std::size_t i = 1; i < keys.size(); ++i) {
      const int a = keys[i - 1];
      const int b = keys[i];
      if (b - a < 2) continue;
      interpolator.set_segment(a, b);
      for (int t = a + 1; t < b; ++t) interpolator.frame_with_estimates(t, out.row(t).data(), rotations.row(t).data());
    }
    interpolator.set_euler_angles(rotations, out);
    for (const int key : keys) out.row(key) = unwrapped.row(key);
    return out;
  }
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const int a = keys[i - 1];
    const int b = keys[i];
    if (b - a < 2) continue;
    interpolator.set_segment(a, b);
    for (int t = a + 1; t < b; ++t) interpolator.frame(t, out.row(t).data());
  }
  return out;
}

}  // namespace mocapkf::eval
