#pragma once
// BVH (Biovision Hierarchy) reading and writing.
#include <filesystem>
#include <iosfwd>
#include <string_view>
#include <vector>

#include "io/limits.hpp"
#include "motion/clip.hpp"

namespace mocapkf::io {

// Reads a whole BVH file. Throws ParseError (file, line, column, what was expected), and
// ParseError(TooLarge) naming the limit when the file exceeds one of `limits`.
motion::Clip read_bvh(const std::filesystem::path& path, const ReadLimits& limits = {});

// Parses BVH text already in memory; `file_name` is used in error messages and Clip::source.
motion::Clip parse_bvh(std::string_view text, std::string_view file_name, const ReadLimits& limits = {});

// Only the hierarchy (fast path for `info`-like uses that need no motion); `frames` receives the
// declared frame count and `frame_time` the declared frame time.
motion::Skeleton parse_bvh_header(std::string_view text, std::string_view file_name, int& frames, double& frame_time,
                                  const ReadLimits& limits = {});

struct BvhWriteOptions {
  const std::vector<int>* frames = nullptr;  // write only these frames (in this order); all if null
  double frame_time = 0.0;                   // 0: the clip's own
  int decimals = -1;  // fixed digits after the point (CMU files use 4-6); -1: shortest exact round trip
};

// Writes the clip in the standard layout Blender and MotionBuilder import (tab indentation,
// "Frames:" and "Frame Time:" lines), with enough digits to re-read values to 1e-6 relative.
// Joints a BVH cannot express directly (ASF bone axes, fewer than 3 rotation channels, or a
// rotation order other than the channel order) are written as 3 rotation channels holding the
// same local rotation, so FK of the written file equals FK of the clip. Joint names are those of
// bvh_joint_names() (bvh_names.hpp): single words, unique, so the file reads back.
void write_bvh(const motion::Clip& clip, std::ostream& out, const BvhWriteOptions& options = {});
void write_bvh_file(const motion::Clip& clip, const std::filesystem::path& path, const BvhWriteOptions& options = {});

}  // namespace mocapkf::io
