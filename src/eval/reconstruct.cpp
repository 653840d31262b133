#include "eval/reconstruct.hpp"

#include <algorithm>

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
  if (quaternions != nullptr) quaternions->resize(unwrapped.rows(), interpolator.rotations().cols());
  if (interpolation == Interpolation::Cubic) {
    // Every frame's curves and quaternions, then their Euler angles a block of frames at once
    // (the same values as frame(t, out) one by one, in loops that vectorise); the keys' rows are
    // converted too and then set back to the stored values. Only a caller that keeps the
    // quaternions holds every frame's; otherwise a block's are made, converted and reused.
    const Eigen::Index frames = unwrapped.rows();
    const Eigen::Index width = interpolator.rotations().cols();
    constexpr Eigen::Index kBlock = 256;
    motion::ChannelMatrix block;
    if (quaternions == nullptr) block.resize(std::min(kBlock, frames), width);
    Eigen::Index first = 0;   // the block's first frame
    std::size_t segment = 0;  // keys[segment] ≤ t ≤ keys[segment + 1]
    bool segment_set = false;
    for (Eigen::Index t = 0; t < frames; ++t) {
      double* q = quaternions != nullptr ? quaternions->row(t).data() : block.row(t - first).data();
      while (segment + 1 < keys.size() && keys[segment + 1] < t) {
        ++segment;
        segment_set = false;
      }
      if (t == keys[segment] || segment + 1 == keys.size() || t == keys[segment + 1]) {
        const double* stored = interpolator.rotations().row(t).data();
        std::copy(stored, stored + width, q);
      } else {
        if (!segment_set) interpolator.set_segment(keys[segment], keys[segment + 1]);
        segment_set = true;
        interpolator.frame_with_estimates(static_cast<int>(t), out.row(t).data(), q);
      }
      if (quaternions == nullptr && (t + 1 - first == kBlock || t + 1 == frames)) {
        interpolator.set_euler_angles(block.data(), out.row(first).data(), static_cast<std::size_t>(t + 1 - first));
        first = t + 1;
      }
    }
    if (quaternions != nullptr) interpolator.set_euler_angles(*quaternions, out);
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
