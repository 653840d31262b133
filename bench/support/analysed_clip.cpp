#include "support/analysed_clip.hpp"

#include <utility>

#include "analysis/analyse.hpp"
#include "io/bvh.hpp"

namespace mocapkf::bench {

AnalysedClip::AnalysedClip(motion::Clip c)
    : clip(std::move(c)), positions(motion::forward_kinematics(clip)), height(motion::skeleton_height(clip.skeleton)) {
  curve = features::compute_curve(clip.skeleton, positions, height);
}

motion::Clip cmu_01_01() {
  int first = 0;
  return analysis::analysed_frames(io::read_bvh(MOCAPKF_TEST_DATA "/cmu_mb/01_01.bvh"), false, first);
}

}  // namespace mocapkf::bench
