#pragma once
// A key-framed animation as a binary glTF 2.0 file (.glb): one node per joint and end site (rest
// offsets, names made valid and unique), a skin over them (inverse bind matrices of the rest
// pose), a small mesh (one octahedron per joint, skinned to it) so that importers make an
// armature and show it, and one animation whose samplers hold only the key times and values.
#include <filesystem>
#include <string>
#include <vector>

#include "gltf/animation.hpp"
#include "io/bvh_names.hpp"
#include "motion/clip.hpp"

namespace mocapkf::gltf {

// glTF lengths are metres: the file's unit when it is known (ASF `:units`, a CMU conversion),
// otherwise 1 (one file unit is written as one metre, and the report says the unit is unknown).
double metres_per_unit(const motion::Skeleton& skeleton);

// Node names: the joint's name with bytes that are not UTF-8 replaced by U+FFFD ("joint<index>"
// when empty), then "_2", "_3", ... while another node already has it. Names that are valid and
// unused are kept.
std::vector<std::string> node_names(const motion::Skeleton& skeleton);
std::vector<io::RenamedJoint> renamed_nodes(const motion::Skeleton& skeleton);

struct GlbSummary {
  std::vector<io::RenamedJoint> renamed;
  double metres_per_unit = 1.0;
  bool unit_known = false;
  int nodes = 0;     // joints and end sites
  int channels = 0;  // animation channels (one per animated rotation or translation)
  std::size_t bytes = 0;
};

// The .glb bytes. Throws std::invalid_argument when the key times do not stay strictly increasing
// in float32 (glTF's requirement).
std::string glb_bytes(const motion::Skeleton& skeleton, const Animation& animation, GlbSummary* summary = nullptr);

// Writes them to `path` (complete or not at all: through a temporary file renamed over it).
GlbSummary write_glb_file(const motion::Skeleton& skeleton, const Animation& animation,
                          const std::filesystem::path& path);

}  // namespace mocapkf::gltf
