#include "site/playback.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "analysis/analyse.hpp"
#include "analysis/pack.hpp"
#include "eval/interpolator.hpp"
#include "eval/reconstruct.hpp"
#include "motion/fk.hpp"
#include "source/reopen.hpp"
#include "text/json_text.hpp"

namespace mocapkf::site {

namespace {

// Positions of every row of `values` in the assets' units (height / 1000, the horizontal origin
// at the first frame's root), appended to `out`. FK goes a block of rows at a time
// (ForwardKinematics::clip, as eval::measure runs it), with the quaternion joints' rotations
// from `quaternions` when given: a cubic rebuild's own rotations, without Euler angles and back.
void quantised_positions(motion::ForwardKinematics& fk, const motion::ChannelMatrix& values,
                         const motion::ChannelMatrix* quaternions, double unit, double ox, double oz,
                         std::vector<std::int16_t>& out) {
  motion::ClipPositions p;
  if (quaternions)
    fk.clip(values, *quaternions, p);
  else
    fk.clip(values, p);
  const std::size_t at = out.size();
  out.resize(at + static_cast<std::size_t>(p.size()));
  std::int16_t* o = out.data() + at;
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    const double* row = p.row(t).data();
    for (Eigen::Index j = 0; j < p.cols(); j += 3, o += 3) {
      o[0] = analysis::quantise_int16((row[j] - ox) / unit);
      o[1] = analysis::quantise_int16(row[j + 1] / unit);
      o[2] = analysis::quantise_int16((row[j + 2] - oz) / unit);
    }
  }
}

// Rows 0, step, 2·step, ... of the clip rebuilt from some keys.
struct SampledRebuild {
  motion::ChannelMatrix values;
  // Cubic: the rows' quaternion tracks (what eval::reconstruct's `quaternions` holds at those
  // rows) and, per joint, its first column there or −1 (what ForwardKinematics takes); empty
  // otherwise. The channels of those joints' rotations in `values` are left unfinished.
  motion::ChannelMatrix quaternions;
  std::vector<int> quaternion_joints;
};

// The rows eval::reconstruct gives at rows 0, step, 2·step, ... (the same Interpolator, segment by
// segment), without rebuilding the rows the player never shows. `shared`: the clip's KeyValues
// for this interpolation, made once for every method.
SampledRebuild sampled_rebuild(const motion::Clip& clip, const std::vector<int>& keys, int step,
                               const eval::KeyValues& shared) {
  const int frames = clip.frames();
  if (keys.empty() || keys.front() != 0 || keys.back() != frames - 1 || !std::is_sorted(keys.begin(), keys.end()))
    eval::reconstruct(clip, keys, shared.interpolation, &shared);  // not keys it accepts: it says why
  const bool cubic = shared.interpolation == eval::Interpolation::Cubic;
  eval::Interpolator interpolator(clip, shared.interpolation, &shared);
  const motion::ChannelMatrix& unwrapped = interpolator.unwrapped();
  const Eigen::Index rows = (frames + step - 1) / step;
  SampledRebuild out;
  out.values.resize(rows, unwrapped.cols());
  if (cubic) {
    out.quaternions.resize(rows, interpolator.rotations().cols());
    out.quaternion_joints = interpolator.quaternion_joints(clip.skeleton.joints.size());
  }
  std::size_t k = 0;                  // keys[k] ≤ t < keys[k + 1] (or t is the last key)
  std::size_t segment = keys.size();  // the segment the interpolator holds
  for (Eigen::Index i = 0; i < rows; ++i) {
    const int t = static_cast<int>(i) * step;
    while (k + 1 < keys.size() && keys[k + 1] <= t) ++k;
    if (keys[k] == t) {  // a key: its own values and rotations, as reconstruct copies them
      out.values.row(i) = unwrapped.row(t);
      if (cubic) out.quaternions.row(i) = interpolator.rotations().row(t);
      continue;
    }
    if (segment != k) interpolator.set_segment(keys[k], keys[k + 1]), segment = k;
    if (cubic)
      interpolator.frame(t, out.values.row(i).data(), out.quaternions.row(i).data());
    else
      interpolator.frame(t, out.values.row(i).data());
  }
  return out;
}

// The residuals of pack_positions's linear prediction (x[t] − 2·x[t−1] + x[t−2]) at every fourth
// row from the third on: what residual_bits estimates a stream's bits from. A stream minus a
// reference has the difference of the two's residuals, so each stream's are made once and a
// reference's (the original's, a method's own rebuild) serve every stream coded against it.
std::vector<std::int32_t> sampled_residuals(const std::vector<std::int16_t>& values, std::size_t width) {
  const std::size_t rows = values.size() / width, sampled = rows > 2 ? (rows - 3) / 4 + 1 : 0;
  std::vector<std::int32_t> out(sampled * width);
  std::int32_t* o = out.data();
  for (std::size_t row = 2 * width; row + width <= values.size(); row += 4 * width, o += width) {
    const std::int16_t* v = values.data() + row;
    for (std::size_t i = 0; i < width; ++i) o[i] = v[i] - 2 * v[i - width] + v[i - 2 * width];
  }
  return out;
}

// About the bits pack_positions spends on a stream (minus `reference`, when given), from their
// sampled_residuals: the sum of the residuals' bit widths, so that a reference is chosen without
// packing each candidate (a quarter of the rows: an estimate).
std::uint64_t residual_bits(const std::vector<std::int32_t>& residuals, const std::vector<std::int32_t>* reference) {
  std::uint64_t bits = 0;
  auto add = [&](std::int32_t e) {
    const std::uint64_t zigzag = (static_cast<std::uint32_t>(e) << 1) ^ static_cast<std::uint32_t>(e >> 31);
    // bit_width(z) as bit_width(2z + 1) − 1: never of 0, so without a branch for it (a zero
    // residual is common and unpredictable).
    bits += static_cast<std::uint64_t>(std::bit_width((zigzag << 1) | 1) - 1);
  };
  if (reference)
    for (std::size_t i = 0; i < residuals.size(); ++i) add(residuals[i] - (*reference)[i]);
  else
    for (const std::int32_t e : residuals) add(e);
  return bits;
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

int playback_step(double fps, double max_fps) {
  return std::max(1, static_cast<int>(std::ceil(fps / std::max(1.0, max_fps) * (1 - 1e-3))));
}

std::string playback_js(const ClipPage& page, double max_fps, const report::Camera& camera,
                        const PlayerOptions& player) {
  using nlohmann::json;
  const db::ClipDetail& d = page.detail;
  const source::Reopened reopened =
      source::reopen(d, {{}, page.source, page.asf, page.source_state}, source::Keep::AnalysedOnly);
  const motion::Clip& clip = reopened.analysed;
  const int first_frame = reopened.first_frame;
  const double fps = clip.fps() > 0 ? clip.fps() : 1.0;
  const int step = playback_step(fps, max_fps);
  const double height = motion::skeleton_height(clip.skeleton);
  const double unit = height > 0 ? height / analysis::kPoseUnitsPerHeight : 1.0;
  motion::ForwardKinematics fk(clip.skeleton);
  motion::FramePositions root(3, static_cast<Eigen::Index>(clip.skeleton.joints.size()));
  fk.frame(clip.values.row(0).data(), root);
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
  {
    motion::ChannelMatrix rows((clip.frames() + step - 1) / step, clip.values.cols());
    for (Eigen::Index i = 0; i < rows.rows(); ++i) rows.row(i) = clip.values.row(i * step);
    quantised_positions(fk, rows, nullptr, unit, ox, oz, original);
  }
  json keys = json::object();
  // The packed streams are base64 (nothing to escape), so they are written as they are rather
  // than through the JSON serialiser, which escaped every character of them.
  std::string text = "window.MKF_PLAY = " + text::json_text(play);
  text.pop_back();  // the closing brace: the streams follow
  text.append(",\"original\":\"").append(pack_positions(original, width)).append("\"");
  json interps = json::object(), other_interps = json::object(), refs = {{"rebuilt", json::object()}};
  if (player.other_curves) refs["other"] = json::object();
  std::array<std::optional<eval::KeyValues>, 4> key_values;        // per interpolation, shared by the methods
  std::map<std::string, std::vector<std::int16_t>> own_rebuilds;   // the "other" streams may be coded against them
  std::map<std::string, std::vector<std::int32_t>> own_residuals;  // their sampled_residuals
  const std::vector<std::int32_t> original_residuals = sampled_residuals(original, width);
  // FK from the cubic rebuilds' quaternions: one per clip (its workspace made once), not one per stream.
  std::optional<motion::ForwardKinematics> quaternion_fk;
  std::vector<int> quaternion_fk_joints;
  // One packed rebuild per method, as the object `name` holds them: {"method":"stream",...},
  // each coded alone or as its difference from the original (or, for the other curve, from the
  // method's own rebuild), whichever packs smallest; refs.<name>.<method> says which.
  auto append_rebuilds = [&](const char* name, auto interpolation_of) {
    text.append(",\"").append(name).append("\":{");
    bool first = true;
    for (const db::MethodStats& m : d.clip.methods) {
      if (!player.carries(m.method)) continue;
      const std::optional<eval::Interpolation> interp = interpolation_of(m);
      if (!interp) continue;
      std::optional<eval::KeyValues>& values = key_values[static_cast<std::size_t>(*interp)];
      if (!values) {
        // The unwrapped values once per clip: a second interpolation takes them from the first.
        const auto made =
            std::find_if(key_values.begin(), key_values.end(), [](const auto& v) { return v.has_value(); });
        if (made != key_values.end())
          values.emplace(clip, *interp, **made);
        else
          values.emplace(clip, *interp);
      }
      std::vector<std::int16_t> positions;
      const SampledRebuild rebuilt = sampled_rebuild(clip, m.frames, step, *values);
      if (rebuilt.quaternion_joints.empty()) {
        quantised_positions(fk, rebuilt.values, nullptr, unit, ox, oz, positions);
      } else {
        if (!quaternion_fk || quaternion_fk_joints != rebuilt.quaternion_joints) {
          quaternion_fk.emplace(clip.skeleton, rebuilt.quaternion_joints,
                                static_cast<std::size_t>(rebuilt.quaternions.cols()));
          quaternion_fk_joints = rebuilt.quaternion_joints;
        }
        quantised_positions(*quaternion_fk, rebuilt.values, &rebuilt.quaternions, unit, ox, oz, positions);
      }
      const std::vector<std::int16_t>* best = &original;
      std::string ref = "original";
      std::vector<std::int32_t> residuals = sampled_residuals(positions, width);
      std::uint64_t best_bits = residual_bits(residuals, &original_residuals);
      auto consider = [&](const std::vector<std::int16_t>* reference, const std::vector<std::int32_t>* of_reference,
                          const char* label) {
        if (const std::uint64_t bits = residual_bits(residuals, of_reference); bits < best_bits)
          best_bits = bits, best = reference, ref = label;
      };
      consider(nullptr, nullptr, "none");
      const auto own = own_rebuilds.find(m.method);
      if (own != own_rebuilds.end()) consider(&own->second, &own_residuals.at(m.method), "rebuilt");
      refs[name][m.method] = ref;
      if (!first) text += ',';
      text.append(text::json_text(json(m.method)))
          .append(":\"")
          .append(pack_positions(positions, width, best))
          .append("\"");
      first = false;
      if (std::string_view(name) == "rebuilt") {
        own_rebuilds[m.method] = std::move(positions);
        own_residuals[m.method] = std::move(residuals);
      }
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
  if (player.other_curves)
    append_rebuilds("other", [&](const db::MethodStats& m) -> std::optional<eval::Interpolation> {
      const eval::Interpolation own = source::stored_interpolation(m);
      if (own == eval::Interpolation::Raw) return std::nullopt;
      const eval::Interpolation other =
          own == eval::Interpolation::Cubic ? eval::Interpolation::Linear : eval::Interpolation::Cubic;
      other_interps[m.method] = std::string(eval::to_string(other));
      return other;
    });
  text.append(",\"interp\":").append(text::json_text(interps));
  if (player.other_curves) text.append(",\"other_interp\":").append(text::json_text(other_interps));
  text.append(",\"refs\":")
      .append(text::json_text(refs))
      .append(",\"keys\":")
      .append(text::json_text(keys))
      .append("};\n");  // analysed frames; sample i shows analysed frame i·step
  return text;
}

}  // namespace mocapkf::site
