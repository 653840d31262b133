#pragma once
// The words for the frames an analysis leaves out at the start of a clip (motion/clip.hpp,
// detect_inserted_pose), as extract, show and browse print them.
#include <optional>
#include <string>

namespace mocapkf::report {

// "inserted T-pose frame 0 and its 4-frame blend-in" (first_frame 5, blend_frames 4);
// "inserted T-pose frame 0" without a blend-in or when its count is not known; "" when
// first_frame is 0 (nothing left out).
std::string left_out_frames(int first_frame, std::optional<int> blend_frames);

}  // namespace mocapkf::report
