#pragma once
// The words for the frames an analysis leaves out at the start of a clip (motion/clip.hpp,
// detect_inserted_pose), as extract, show and browse print them.
#include <optional>
#include <string>
#include <vector>

namespace mocapkf::report {

// "inserted T-pose frame 0 and its 4-frame blend-in" (first_frame 5, blend_frames 4);
// "inserted T-pose frame 0" without a blend-in or when its count is not known; "" when
// first_frame is 0 (nothing left out).
std::string left_out_frames(int first_frame, std::optional<int> blend_frames);

// Key frames as frames of the file: each analysed-frame index plus `first_frame`. What every text
// output prints, as the pose strips and the site do; JSON keeps the indices too ("keyframes").
std::vector<int> in_file(const std::vector<int>& analysed_frames, int first_frame);

}  // namespace mocapkf::report
