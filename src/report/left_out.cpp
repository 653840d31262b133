#include "report/left_out.hpp"

namespace mocapkf::report {

std::string left_out_frames(int first_frame, std::optional<int> blend_frames) {
  if (first_frame <= 0) return {};
  std::string text = "inserted T-pose frame 0";
  if (blend_frames && *blend_frames > 0) text += " and its " + std::to_string(*blend_frames) + "-frame blend-in";
  return text;
}

std::vector<int> in_file(const std::vector<int>& analysed_frames, int first_frame) {
  std::vector<int> out;
  out.reserve(analysed_frames.size());
  for (int f : analysed_frames) out.push_back(f + first_frame);
  return out;
}

}  // namespace mocapkf::report
