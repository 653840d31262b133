#include "cli/gltf_export.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "cli/text_output.hpp"
#include "eval/position_error.hpp"
#include "gltf/animation.hpp"
#include "gltf/cubic_animation.hpp"
#include "gltf/writer.hpp"

namespace mocapkf::cli {

nlohmann::json write_gltf(const motion::Clip& analysed, const std::vector<int>& keys, int first_frame,
                          const std::string& interp, const std::filesystem::path& out, bool quiet,
                          const std::string& command) {
  const bool cubic = interp == "cubic";
  if (interp != "linear" && interp != "slerp" && !cubic)
    throw std::invalid_argument("--gltf writes LINEAR (slerp) or CUBICSPLINE (cubic) samplers; keys measured under '" +
                                interp + "' interpolation have no glTF sampler (use --interp slerp or cubic)");
  const gltf::Animation animation =
      cubic ? gltf::cubic_animation(analysed, keys, first_frame) : gltf::key_animation(analysed, keys, first_frame);
  const char* sampler = cubic ? "CUBICSPLINE" : "LINEAR";
  const gltf::GlbSummary summary = gltf::write_glb_file(analysed.skeleton, animation, out);
  const gltf::PlaybackError played = gltf::playback_error(analysed, animation);
  const double height = motion::skeleton_height(analysed.skeleton);

  nlohmann::json renamed = nlohmann::json::array();
  for (const io::RenamedJoint& r : summary.renamed) {
    renamed.push_back({{"joint", r.name}, {"written", r.written}});
    std::cerr << "mocapkf " << command << ": joint '" << printable(r.name) << "' is written as '"
              << printable(r.written) << "' (glTF node names are unique UTF-8)\n";
  }
  const auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  nlohmann::json report{{"gltf", out.string()},
                        {"interp", interp},
                        {"sampler", sampler},
                        {"keys", keys.size()},
                        {"nodes", summary.nodes},
                        {"channels", summary.channels},
                        {"metres_per_unit", summary.metres_per_unit},
                        {"unit_known", summary.unit_known},
                        {"played",
                         {{"pos_mean", number(eval::length_to_pct(played.mean, height))},
                          {"pos_max", number(eval::length_to_pct(played.max, height))},
                          {"pos_mean_cm", number(eval::length_to_cm(played.mean, analysed.skeleton))},
                          {"pos_max_cm", number(eval::length_to_cm(played.max, analysed.skeleton))},
                          {"pos_mean_units", played.mean},
                          {"pos_max_units", played.max}}},
                        {"renamed_nodes", renamed}};
  if (quiet) return report;

  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << "wrote " << out.string() << ": " << summary.nodes << " nodes, "
       << keys.size() << " keys (" << sampler << " samplers) at file frames " << keys.front() + first_frame << " to "
       << keys.back() + first_frame << ", " << std::setprecision(6) << analysed.frame_time << " s per frame";
  if (summary.unit_known)
    line << ", lengths in metres";
  else
    line << "; the length unit is unknown: one file unit is written as one metre";
  std::cerr << line.str() << '\n';
  std::ostringstream error;
  error << std::fixed << std::setprecision(4) << "  it plays back with position error mean "
        << eval::length_to_pct(played.mean, height) << " %, max " << eval::length_to_pct(played.max, height)
        << " % of height";
  if (summary.unit_known)
    error << " (mean " << eval::length_to_cm(played.mean, analysed.skeleton) << " cm, max "
          << eval::length_to_cm(played.max, analysed.skeleton) << " cm)";
  if (interp == "linear") error << "; glTF LINEAR is slerp, so this is the slerp rebuild of these keys";
  std::cerr << error.str() << '\n';
  return report;
}

}  // namespace mocapkf::cli
