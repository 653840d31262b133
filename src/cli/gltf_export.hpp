#pragma once
// `--gltf OUT.glb` of `export` and `extract`: one clip's key frames as a binary glTF 2.0 file,
// and what the CLI says about it.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "motion/clip.hpp"

namespace mocapkf::cli {

// Writes `keys` (analysed-frame indices) of `analysed` to `out`, timed on the file's timeline
// (file frame = key + first_frame). `interp` is the interpolation the keys were measured with
// ("linear", "slerp", "cubic"): glTF LINEAR (slerp) samplers for the first two, so for "linear" the
// file plays the slerp rebuild; CUBICSPLINE with the fitted tangents for "cubic". The error printed
// is the file's own (measured by playing it back).
// Prints what it wrote to stderr unless `quiet`, and each renamed joint always (`command`
// prefixes those lines); returns the JSON report:
// {gltf, interp, sampler, keys, nodes, channels, metres_per_unit, unit_known, played: {pos_mean,
// pos_max, pos_mean_cm, pos_max_cm, pos_mean_units, pos_max_units}, renamed_nodes}.
nlohmann::json write_gltf(const motion::Clip& analysed, const std::vector<int>& keys, int first_frame,
                          const std::string& interp, const std::filesystem::path& out, bool quiet,
                          const std::string& command);

}  // namespace mocapkf::cli
