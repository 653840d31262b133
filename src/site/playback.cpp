#include "site/playback.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "analysis/analyse.hpp"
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

constexpr std::size_t kPackBlock = 16;

// Value i's prediction from the two samples before it in the same column.
template <class T>
T predicted(const std::vector<T>& x, std::size_t i, std::size_t width) {
  if (i < width) return 0;
  if (i < 2 * width) return x[i - width];
  return 2 * x[i - width] - x[i - 2 * width];
}

// The values the packing predicts: the positions, or their difference from the reference.
std::vector<std::int32_t> packed_signal(const std::vector<std::int16_t>& values,
                                        const std::vector<std::int16_t>* reference) {
  std::vector<std::int32_t> x(values.begin(), values.end());
  if (reference)
    for (std::size_t i = 0; i < x.size(); ++i) x[i] -= (*reference)[i];
  return x;
}

}  // namespace

std::string pack_positions(const std::vector<std::int16_t>& values, std::size_t width,
                           const std::vector<std::int16_t>* reference) {
  if (width == 0 || values.size() % width != 0 || (reference && reference->size() != values.size()))
    throw std::invalid_argument("pack_positions: values are not whole rows of the reference's size");
  const std::vector<std::int32_t> x = packed_signal(values, reference);
  std::string bytes;
  std::uint64_t buffer = 0;
  int filled = 0;
  auto put = [&](std::uint32_t v, int bits) {
    buffer |= static_cast<std::uint64_t>(v) << filled;
    filled += bits;
    while (filled >= 8) bytes.push_back(static_cast<char>(buffer & 0xff)), buffer >>= 8, filled -= 8;
  };
  std::uint32_t zig[kPackBlock];
  for (std::size_t start = 0; start < x.size(); start += kPackBlock) {
    const std::size_t n = std::min(kPackBlock, x.size() - start);
    int bits = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::int32_t r = x[start + k] - predicted(x, start + k, width);
      zig[k] = (static_cast<std::uint32_t>(r) << 1) ^ static_cast<std::uint32_t>(r >> 31);
      while (bits < 31 && (zig[k] >> bits) != 0) ++bits;
    }
    put(static_cast<std::uint32_t>(bits), 5);
    for (std::size_t k = 0; k < n; ++k) put(zig[k], bits);
  }
  if (filled > 0) bytes.push_back(static_cast<char>(buffer & 0xff));
  return analysis::encode_base64(bytes);
}

std::vector<std::int16_t> unpack_positions(std::string_view text, std::size_t count, std::size_t width,
                                           const std::vector<std::int16_t>* reference) {
  if (width == 0 || count % width != 0 || (reference && reference->size() != count))
    throw std::invalid_argument("unpack_positions: count is not whole rows of the reference's size");
  const std::string bytes = analysis::decode_base64(text);
  std::size_t at = 0;
  std::uint64_t buffer = 0;
  int filled = 0;
  auto get = [&](int bits) {
    while (filled < bits) {
      if (at >= bytes.size()) throw std::invalid_argument("unpack_positions: the text ends early");
      buffer |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at++])) << filled;
      filled += 8;
    }
    const auto v = static_cast<std::uint32_t>(buffer & ((std::uint64_t{1} << bits) - 1));
    buffer >>= bits;
    filled -= bits;
    return v;
  };
  // 64 bit, and every value checked: crafted text cannot overflow the predictions.
  std::vector<std::int64_t> x(count);
  for (std::size_t start = 0; start < count; start += kPackBlock) {
    const int bits = static_cast<int>(get(5));
    if (bits > 20) throw std::invalid_argument("unpack_positions: a block wider than 20 bits");
    for (std::size_t k = start; k < std::min(count, start + kPackBlock); ++k) {
      const std::uint32_t z = get(bits);
      const std::int64_t r = static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
      x[k] = r + predicted(x, k, width);
      if (x[k] < -65535 || x[k] > 65535) throw std::invalid_argument("unpack_positions: a value outside int16");
    }
  }
  std::vector<std::int16_t> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t v = x[i] + (reference ? (*reference)[i] : 0);
    if (v < -32768 || v > 32767) throw std::invalid_argument("unpack_positions: a value outside int16");
    out[i] = static_cast<std::int16_t>(v);
  }
  return out;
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
  std::vector<std::int16_t> positions;
  json interps = json::object(), other_interps = json::object();
  // One packed rebuild per method, as the object `name` holds them: {"method":"stream",...}.
  auto append_rebuilds = [&](const char* name, auto interpolation_of) {
    text.append(",\"").append(name).append("\":{");
    bool first = true;
    for (const db::MethodStats& m : d.clip.methods) {
      const std::optional<eval::Interpolation> interp = interpolation_of(m);
      if (!interp) continue;
      positions.clear();
      sample_positions(clip.skeleton, eval::reconstruct(clip, m.frames, *interp), step, unit, ox, oz, positions);
      if (!first) text += ',';
      text.append(text::json_text(json(m.method)))
          .append(":\"")
          .append(pack_positions(positions, width, &original))
          .append("\"");
      first = false;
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
      .append(",\"keys\":")
      .append(text::json_text(keys))
      .append("};\n");  // analysed frames; sample i shows analysed frame i·step
  return text;
}

}  // namespace mocapkf::site
