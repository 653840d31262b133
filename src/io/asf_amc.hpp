#pragma once
// Acclaim ASF (skeleton) and AMC (motion) reading, into the same Clip model as BVH.
#include <filesystem>
#include <string_view>

#include "io/limits.hpp"
#include "motion/clip.hpp"

namespace mocapkf::io {

// Joints: the root and every ASF bone, in :hierarchy depth-first order, plus an end site at the
// tip of every leaf bone. Channels: root 6 (as `:root order`), each bone its dofs in ASF order.
// Joint offsets, bone axes and rotation orders are set so that motion::ForwardKinematics gives
// the joint positions of the CMU reference player. Units from `:units` (length 0.45 → in/0.45).
// Throws ParseError(TooLarge) naming the limit when the file exceeds one of `limits`.
motion::Skeleton read_asf(const std::filesystem::path& path, const ReadLimits& limits = {});
motion::Skeleton parse_asf(std::string_view text, std::string_view file_name, const ReadLimits& limits = {});

// AMC motion for a skeleton read from its ASF. Angles in degrees unless the file says :RADIANS
// (values are then converted to degrees). Frame time: 1/120 s (the CMU capture rate).
motion::Clip read_amc(const std::filesystem::path& path, const motion::Skeleton& skeleton,
                      const ReadLimits& limits = {});
motion::Clip parse_amc(std::string_view text, std::string_view file_name, const motion::Skeleton& skeleton,
                       const ReadLimits& limits = {});

}  // namespace mocapkf::io
