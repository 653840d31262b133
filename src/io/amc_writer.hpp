#pragma once
// Acclaim AMC motion writing (the reader is in io/asf_amc.hpp). The skeleton is not written:
// pair the AMC with the ASF the clip's skeleton was read from.
#include <filesystem>
#include <iosfwd>

#include "motion/clip.hpp"

namespace mocapkf::io {

struct AmcWriteOptions {
  int decimals = 6;     // fixed digits after the point (0–12); CMU files carry ~6 significant digits
  int first_frame = 1;  // number of the first frame (CMU files start at 1)
};

// Writes `:FULLY-SPECIFIED`, `:DEGREES`, then per frame its number on a line of its own and one
// line per joint with channels, in skeleton order (the ASF hierarchy, depth first): the joint's
// name and its values in channel order (the ASF `dof` order; the root in its `order`). Values are
// written as stored: degrees and file length units. Throws std::invalid_argument when a joint
// with channels has a name an AMC reader could not read back (empty, whitespace, '#', a leading
// ':' or a plain number) or the clip's columns do not match its skeleton.
void write_amc(const motion::Clip& clip, std::ostream& out, const AmcWriteOptions& options = {});
void write_amc_file(const motion::Clip& clip, const std::filesystem::path& path, const AmcWriteOptions& options = {});

}  // namespace mocapkf::io
