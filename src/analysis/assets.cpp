#include "analysis/assets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "analysis/pack.hpp"

namespace mocapkf::analysis {

namespace {

constexpr std::string_view kBase64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Value of each base64 character, −1 for the others (a table: decoding reads every pose of the index).
constexpr std::array<signed char, 256> kBase64Values = [] {
  std::array<signed char, 256> t{};
  t.fill(-1);
  for (std::size_t i = 0; i < kBase64.size(); ++i)
    t[static_cast<unsigned char>(kBase64[i])] = static_cast<signed char>(i);
  return t;
}();

int base64_value(char c) { return kBase64Values[static_cast<unsigned char>(c)]; }

// Joints in an order that puts every parent before its children (by depth), and each joint's
// parent, −1 for roots and for parents that are out of range or in a cycle.
struct JointOrder {
  std::vector<std::size_t> order;
  std::vector<int> parent;
};

JointOrder joint_order(const std::vector<int>& parents) {
  const std::size_t n = parents.size();
  JointOrder o;
  o.parent.assign(n, -1);
  std::vector<std::size_t> depth(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t d = 0;
    int p = parents[j];
    while (p >= 0 && static_cast<std::size_t>(p) < n && d <= n) p = parents[static_cast<std::size_t>(p)], ++d;
    const bool rooted = p < 0 && d <= n;  // the chain ends at a root
    if (rooted && parents[j] >= 0) o.parent[j] = parents[j];
    depth[j] = rooted ? d : 0;
  }
  o.order.resize(n);
  for (std::size_t j = 0; j < n; ++j) o.order[j] = j;
  std::stable_sort(o.order.begin(), o.order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  return o;
}

}  // namespace

std::string pack_poses(const std::vector<std::int16_t>& poses, const std::vector<int>& parents, PoseCoding coding) {
  const std::size_t width = 3 * parents.size();
  if (width == 0) {
    if (!poses.empty()) throw std::invalid_argument("pack_poses: poses of a skeleton without joints");
    return {};
  }
  std::vector<std::int64_t> x(poses.begin(), poses.end());
  if (coding.bones) {
    const JointOrder o = joint_order(parents);
    for (std::size_t row = 0; row + width <= poses.size(); row += width)
      for (std::size_t j = 0; j < parents.size(); ++j)
        if (o.parent[j] >= 0)
          for (std::size_t c = 0; c < 3; ++c)
            x[row + 3 * j + c] -= poses[row + 3 * static_cast<std::size_t>(o.parent[j]) + c];
  }
  if (!coding.by_value) return pack_values(x, width, coding.prediction);
  const std::size_t poses_n = x.size() / width;
  std::vector<std::int64_t> t(x.size());
  for (std::size_t p = 0; p < poses_n; ++p)
    for (std::size_t i = 0; i < width; ++i) t[i * poses_n + p] = x[p * width + i];
  // Each series as one row of width 1: its first value is predicted from the series before it.
  return pack_values(t, 1, coding.prediction);
}

std::vector<std::int16_t> unpack_poses(std::string_view bytes, std::size_t pose_count, const std::vector<int>& parents,
                                       PoseCoding coding) {
  const std::size_t width = 3 * parents.size();
  if (width == 0) {
    if (pose_count > 0) throw std::invalid_argument("unpack_poses: poses of a skeleton without joints");
    return {};
  }
  // A bone vector is the difference of two int16.
  std::vector<std::int64_t> x =
      unpack_values(bytes, pose_count * width, coding.by_value ? 1 : width, coding.prediction, 65535);
  if (coding.by_value) {
    std::vector<std::int64_t> t(x.size());
    for (std::size_t p = 0; p < pose_count; ++p)
      for (std::size_t i = 0; i < width; ++i) t[p * width + i] = x[i * pose_count + p];
    x.swap(t);
  }
  std::vector<std::int16_t> out(x.size());
  const JointOrder o = joint_order(parents);
  for (std::size_t row = 0; row < x.size(); row += width)
    for (std::size_t j : o.order)
      for (std::size_t c = 0; c < 3; ++c) {
        std::int64_t v = x[row + 3 * j + c];
        if (coding.bones && o.parent[j] >= 0) v += out[row + 3 * static_cast<std::size_t>(o.parent[j]) + c];
        if (v < -32768 || v > 32767) throw std::invalid_argument("unpack_poses: a value outside int16");
        out[row + 3 * j + c] = static_cast<std::int16_t>(v);
      }
  return out;
}

std::string pack_curve(const std::vector<float>& curve) {
  const double limit = kCurveLimit / kCurveStep;
  std::vector<std::int64_t> q;
  q.reserve(curve.size());
  // A non-finite sample (none in practice) is stored as 0.
  for (float v : curve)
    q.push_back(std::isfinite(v) ? static_cast<std::int64_t>(std::clamp(std::round(v / kCurveStep), -limit, limit))
                                 : 0);
  return pack_values(q, 1, Prediction::Previous);
}

std::vector<float> unpack_curve(std::string_view bytes, std::size_t count) {
  const std::vector<std::int64_t> q =
      unpack_values(bytes, count, 1, Prediction::Previous, static_cast<std::int64_t>(kCurveLimit / kCurveStep));
  std::vector<float> out;
  out.reserve(count);
  // Through double, as the JSON text of older indexes was read: the same float for the same decimals.
  for (std::int64_t v : q) out.push_back(static_cast<float>(static_cast<double>(v) / 1e4));
  return out;
}

ClipAssets make_assets(const motion::Skeleton& skeleton, const motion::ClipPositions& positions,
                       const features::FeatureCurve& curve, const std::vector<std::vector<int>>& frames,
                       double height) {
  ClipAssets a;
  const int joints = static_cast<int>(skeleton.joints.size());
  const int total = static_cast<int>(positions.rows());
  for (const motion::Joint& j : skeleton.joints) a.parents.push_back(j.parent);
  for (const auto& keys : frames)
    for (int f : keys)
      if (f >= 0 && f < total) a.pose_frames.push_back(f);
  std::sort(a.pose_frames.begin(), a.pose_frames.end());
  a.pose_frames.erase(std::unique(a.pose_frames.begin(), a.pose_frames.end()), a.pose_frames.end());

  const double unit = height > 0 ? height / kPoseUnitsPerHeight : 1.0;
  // Horizontal origin at the first kept pose's root so that travel stays inside int16; the
  // vertical coordinate stays absolute, so a jump keeps its height above the ground.
  const double ox = a.pose_frames.empty() ? 0.0 : positions(a.pose_frames.front(), 0);
  const double oz = a.pose_frames.empty() ? 0.0 : positions(a.pose_frames.front(), 2);
  a.poses.reserve(a.pose_frames.size() * static_cast<std::size_t>(3 * joints));
  for (int f : a.pose_frames)
    for (int j = 0; j < joints; ++j) {
      a.poses.push_back(quantise_int16((positions(f, 3 * j) - ox) / unit));
      a.poses.push_back(quantise_int16(positions(f, 3 * j + 1) / unit));
      a.poses.push_back(quantise_int16((positions(f, 3 * j + 2) - oz) / unit));
    }

  const int n = static_cast<int>(curve.smoothed.size());
  if (n > 0) {
    const int step = std::max(1, (n + kCurveSamples - 1) / kCurveSamples);
    for (int f = 0; f < n; f += step) a.curve_frames.push_back(f);
    a.curve_frames.push_back(n - 1);
    for (int f : curve.candidates)
      if (f >= 0 && f < n) a.curve_frames.push_back(f);
    for (int f : a.pose_frames)
      if (f < n) a.curve_frames.push_back(f);
    std::sort(a.curve_frames.begin(), a.curve_frames.end());
    a.curve_frames.erase(std::unique(a.curve_frames.begin(), a.curve_frames.end()), a.curve_frames.end());
    for (int f : a.curve_frames) a.curve.push_back(static_cast<float>(curve.smoothed[f]));
  }
  a.candidates = curve.candidates;
  return a;
}

std::vector<double> pose_in_heights(const ClipAssets& assets, std::size_t index) {
  const std::size_t width = static_cast<std::size_t>(3 * assets.joint_count());
  if (index >= assets.pose_frames.size() || assets.poses.size() < (index + 1) * width)
    throw std::out_of_range("pose_in_heights: no stored pose " + std::to_string(index));
  std::vector<double> out(width);
  for (std::size_t i = 0; i < width; ++i) out[i] = assets.poses[index * width + i] / kPoseUnitsPerHeight;
  return out;
}

std::string encode_base64(std::string_view bytes) {
  std::string out((bytes.size() + 2) / 3 * 4, '=');
  const auto* in = reinterpret_cast<const unsigned char*>(bytes.data());
  char* o = out.data();
  const std::size_t whole = bytes.size() / 3 * 3;
  // Whole groups of 3 bytes without a per-byte test (a site's playback is megabytes of them).
  for (std::size_t i = 0; i < whole; i += 3, o += 4) {
    const std::uint32_t chunk = (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8) | in[i + 2];
    o[0] = kBase64[chunk >> 18];
    o[1] = kBase64[(chunk >> 12) & 63];
    o[2] = kBase64[(chunk >> 6) & 63];
    o[3] = kBase64[chunk & 63];
  }
  if (const std::size_t n = bytes.size() - whole; n > 0) {  // 1 or 2 bytes left: '=' pads the group
    const std::uint32_t chunk = (std::uint32_t{in[whole]} << 16) | (n == 2 ? std::uint32_t{in[whole + 1]} << 8 : 0u);
    o[0] = kBase64[chunk >> 18];
    o[1] = kBase64[(chunk >> 12) & 63];
    if (n == 2) o[2] = kBase64[(chunk >> 6) & 63];
  }
  return out;
}

std::string decode_base64(std::string_view text) {
  if (text.size() % 4 != 0) throw std::invalid_argument("base64: length is not a multiple of 4");
  std::string bytes;
  bytes.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t chunk = 0;
    int pad = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = text[i + k];
      int v = 0;
      if (c == '=' && i + 4 == text.size() && k >= 2)
        ++pad;
      else if ((v = base64_value(c)) < 0 || pad > 0)
        throw std::invalid_argument("base64: bad character");
      chunk = (chunk << 6) | static_cast<std::uint32_t>(v);
    }
    for (int k = 0; k < 3 - pad; ++k) bytes.push_back(static_cast<char>((chunk >> (16 - 8 * k)) & 0xff));
  }
  return bytes;
}

std::string encode_int16(const std::vector<std::int16_t>& values) {
  std::string bytes;
  bytes.reserve(values.size() * 2);
  for (std::int16_t v : values) {
    const auto u = static_cast<std::uint16_t>(v);
    bytes.push_back(static_cast<char>(u & 0xff));
    bytes.push_back(static_cast<char>(u >> 8));
  }
  return encode_base64(bytes);
}

std::vector<std::int16_t> decode_int16(std::string_view text) {
  std::string bytes;
  try {
    bytes = decode_base64(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("int16 ") + e.what());
  }
  if (bytes.size() % 2 != 0) throw std::invalid_argument("int16 base64: odd number of bytes");
  std::vector<std::int16_t> out(bytes.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[2 * i]) |
                                                                  (static_cast<unsigned char>(bytes[2 * i + 1]) << 8)));
  return out;
}

}  // namespace mocapkf::analysis
