#include "site/playback.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "analysis/analyse.hpp"
#include "analysis/pack.hpp"
#include "eval/reconstruct.hpp"
#include "motion/fk.hpp"
#include "source/reopen.hpp"
#include "text/json_text.hpp"

namespace mocapkf::site {

namespace {

// Positions of `values`' rows t = 0, step, 2·step, ... in the assets' units (height / 1000, the
// horizontal origin at the first frame's root), appended to `out`.
void sample_positions(const motion::Skeleton& skeleton, const motion::ChannelMatrix& values, int step, double unit,
                      double ox, double oz, std::vector<std::int16_t>& out) {
  motion::ForwardKinematics fk(skeleton);
  motion::FramePositions p(3, static_cast<Eigen::Index>(skeleton.joints.size()));
  auto q = [](double v) { return static_cast<std::int16_t>(std::clamp(std::round(v), -32767.0, 32767.0)); };
  for (Eigen::Index t = 0; t < values.rows(); t += step) {
    fk.frame(values.row(t).data(), p);
    for (Eigen::Index j = 0; j < p.cols(); ++j) {
      out.push_back(q((p(0, j) - ox) / unit));
      out.push_back(q(p(1, j) / unit));
      out.push_back(q((p(2, j) - oz) / unit));
    }
  }
}

}  // namespace

std::string pack_positions(const std::vector<std::int16_t>& values, std::size_t width,
                           const std::vector<std::int16_t>* reference) {
  return analysis::encode_base64(analysis::pack_positions(values, width, reference));
}

std::vector<std::int16_t> unpack_positions(std::string_view text, std::size_t count, std::size_t width,
                                           const std::vector<std::int16_t>* reference) {
  return analysis::unpack_positions(analysis::decode_base64(text), count, width, reference);
}

std::string playback_js(const ClipPage& page, double max_fps, const report::Camera& camera) {
  using nlohmann::json;
  const db::ClipDetail& d = page.detail;
  const source::Reopened reopened = source::reopen(d, {{}, page.source, page.asf, page.source_state});
  const motion::Clip& clip = reopened.analysed;
  const int first_frame = reopened.first_frame;
  const double fps = clip.fps() > 0 ? clip.fps() : 1.0;
  const int step = std::max(1, static_cast<int>(std::ceil(fps / std::max(1.0, max_fps) - 1e-9)));
  const double height = motion::skeleton_height(clip.skeleton);
  const double unit = height > 0 ? height / analysis::kPoseUnitsPerHeight : 1.0;
  motion::FramePositions root(3, static_cast<Eigen::Index>(clip.skeleton.joints.size()));
  motion::ForwardKinematics(clip.skeleton).frame(clip.values.row(0).data(), root);
  const double ox = root(0, 0), oz = root(2, 0);

  json play;
  play["slug"] = page.slug;
  play["fps"] = fps / step;
  play["step"] = step;
  play["first_frame"] = first_frame;
  play["frames"] = (clip.frames() + step - 1) / step;
  play["units_per_height"] = analysis::kPoseUnitsPerHeight;
  play["cm_per_height"] = page.cm_per_unit > 0 ? page.cm_per_unit * height : 0.0;
  play["parents"] = report::parents_of(clip.skeleton);
  play["camera"] = {camera.ax, camera.az};
  play["encoding"] = "pack16";  // pack_positions; the rebuilt motions against the original
  const std::size_t width = 3 * clip.skeleton.joints.size();
  std::vector<std::int16_t> original;
  sample_positions(clip.skeleton, clip.values, step, unit, ox, oz, original);
  json keys = json::object();
  // The packed streams are base64 (nothing to escape), so they are written as they are rather
  // than through the JSON serialiser, which escaped every character of them.
  std::string text = "window.MKF_PLAY = " + text::json_text(play);
  text.pop_back();  // the closing brace: the streams follow
  text.append(",\"original\":\"").append(pack_positions(original, width)).append("\"");
  json interps = json::object(), other_interps = json::object(),
       refs = {{"rebuilt", json::object()}, {"other", json::object()}};
  std::map<std::string, std::vector<std::int16_t>> own_rebuilds;  // the "other" streams may be coded against them
  // One packed rebuild per method, as the object `name` holds them: {"method":"stream",...},
  // each coded alone or as its difference from the original (or, for the other curve, from the
  // method's own rebuild), whichever packs smallest; refs.<name>.<method> says which.
  auto append_rebuilds = [&](const char* name, auto interpolation_of) {
    text.append(",\"").append(name).append("\":{");
    bool first = true;
    for (const db::MethodStats& m : d.clip.methods) {
      const std::optional<eval::Interpolation> interp = interpolation_of(m);
      if (!interp) continue;
      std::vector<std::int16_t> positions;
      sample_positions(clip.skeleton, eval::reconstruct(clip, m.frames, *interp), step, unit, ox, oz, positions);
      std::string best = pack_positions(positions, width, &original), ref = "original";
      auto consider = [&](const std::vector<std::int16_t>* reference, const char* label) {
        std::string packed = pack_positions(positions, width, reference);
        if (packed.size() < best.size()) best = std::move(packed), ref = label;
      };
      consider(nullptr, "none");
      const auto own = own_rebuilds.find(m.method);
      if (own != own_rebuilds.end()) consider(&own->second, "rebuilt");
      refs[name][m.method] = ref;
      if (!first) text += ',';
      text.append(text::json_text(json(m.method))).append(":\"").append(best).append("\"");
      first = false;
      if (std::string_view(name) == "rebuilt") own_rebuilds[m.method] = std::move(positions);
    }
    text += '}';
  };
  append_rebuilds("rebuilt", [&](const db::MethodStats& m) {
    const eval::Interpolation own = source::stored_interpolation(m);
    interps[m.method] = std::string(eval::to_string(own));
    keys[m.method] = m.frames;
    return std::optional(own);
  });
  // The same keys under the other kind of curve, for the player's switch: straight segments
  // against fitted cubics.
  append_rebuilds("other", [&](const db::MethodStats& m) -> std::optional<eval::Interpolation> {
    const eval::Interpolation own = source::stored_interpolation(m);
    if (own == eval::Interpolation::Raw) return std::nullopt;
    const eval::Interpolation other =
        own == eval::Interpolation::Cubic ? eval::Interpolation::Linear : eval::Interpolation::Cubic;
    other_interps[m.method] = std::string(eval::to_string(other));
    return other;
  });
  text.append(",\"interp\":")
      .append(text::json_text(interps))
      .append(",\"other_interp\":")
      .append(text::json_text(other_interps))
      .append(",\"refs\":")
      .append(text::json_text(refs))
      .append(",\"keys\":")
      .append(text::json_text(keys))
      .append("};\n");  // analysed frames; sample i shows analysed frame i·step
  return text;
}

}  // namespace mocapkf::site
