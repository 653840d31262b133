#include "site/key_poses.hpp"

#include "analysis/assets.hpp"
#include "text/json_text.hpp"

namespace mocapkf::site {

std::string key_poses_js(const ClipPage& page, const report::Camera& camera) {
  if (!page.assets || page.assets->empty()) return "";
  const analysis::ClipAssets& a = *page.assets;
  const analysis::PoseCoding coding;  // bone vectors, each coordinate's series in turn, linear prediction
  nlohmann::json data{{"parents", a.parents},
                      {"units_per_height", analysis::kPoseUnitsPerHeight},
                      {"camera", {camera.ax, camera.az}},
                      {"first_frame", page.detail.clip.first_frame},
                      {"fps", page.detail.clip.fps > 0 ? page.detail.clip.fps : 1.0},
                      {"frames", a.pose_frames},
                      {"coding", {{"bones", coding.bones}, {"by_value", coding.by_value}}},
                      {"poses", analysis::encode_base64(analysis::pack_poses(a.poses, a.parents, coding))}};
  return "window.MKF_POSES = " + text::json_text(data) + ";";
}

}  // namespace mocapkf::site
