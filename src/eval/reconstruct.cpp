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
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const int a = keys[i - 1];
    const int b = keys[i];
    if (b - a < 2) continue;
    interpolator.set_segment(a, b);
    for (int t = a + 1; t < b; ++t)
      if (quaternions != nullptr)
        interpolator.frame(t, out.row(t).data(), quaternions->row(t).data(), true);
      else
        interpolator.frame(t, out.row(t).data());
  }
  return out;
}

}  // namespace mocapkf::eval
