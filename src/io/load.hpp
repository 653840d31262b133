#pragma once
// One entry point for every motion file: picks the reader by extension, pairs AMC with ASF.
#include <filesystem>
#include <optional>

#include "io/limits.hpp"
#include "motion/clip.hpp"

namespace mocapkf::io {

struct LoadOptions {
  std::optional<std::filesystem::path> asf;  // explicit skeleton for an .amc (else paired)
  ReadLimits limits;                         // what a file may declare (io/limits.hpp)
};

// .bvh or .amc (case-insensitive). Throws ParseError; Kind::UnknownFormat for other files,
// Kind::Unreadable for anything that is not a regular file (FIFO, device, socket, link loop):
// those are never opened, so loading never blocks.
motion::Clip load_clip(const std::filesystem::path& path, const LoadOptions& options = {});

// The ASF that goes with `amc`: in the same folder, the .asf whose subject number matches the
// AMC's (NN_MM[-suffix].amc → NN.asf or NN-anything.asf), else the only .asf there.
// Throws ParseError(Kind::MissingSkeleton) naming the AMC and what was looked for, and when the
// matching .asf is not a regular file (a FIFO named 01.asf is refused, never opened).
std::filesystem::path find_asf_for(const std::filesystem::path& amc);

// Sets the length unit of BVH skeletons whose origin fixes it: the CMU conversions that keep the
// ASF bone set (cgspeed MotionBuilder names, or the ASF names) are in the ASF's 1/0.45-inch unit.
// load_clip applies it; read_bvh alone leaves the unit unknown.
void infer_bvh_length_unit(motion::Skeleton& skeleton);

// The format a path's extension names: .bvh → Bvh, .amc → AsfAmc, anything else → Unknown.
motion::Format format_of(const std::filesystem::path& path);

}  // namespace mocapkf::io
