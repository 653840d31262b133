#include "db/assets_row.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <zstd.h>
#include <nlohmann/json.hpp>

#include "analysis/pack.hpp"
#include "db/columns.hpp"
#include "text/int_array_json.hpp"

namespace mocapkf::db {

namespace {

std::string int_array_json(const std::vector<int>& values) {
  std::string out;
  text::write_int_array_json(out, values);
  return out;
}

// What went wrong where: "<db>: malformed clip_assets.<column> of clip <id>: <what>".
[[noreturn]] void malformed(const std::filesystem::path& db, std::int64_t clip_id, const char* column,
                            const std::string& what) {
  throw DbError(db.string() + ": malformed clip_assets." + column + " of clip " + std::to_string(clip_id) + ": " +
                what);
}

template <typename T>
std::vector<T> parse_json_array(const std::string& text) {
  try {
    return nlohmann::json::parse(text).get<std::vector<T>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

// A frame list: packed (BLOB) or, before schema 6, a JSON array.
std::vector<int> read_int_list(const Statement& s, int column) {
  if (s.is_blob(column)) return analysis::unpack_int_list(s.blob(column));
  return parse_json_array<int>(s.text(column));
}

// The packed poses through zstd (level 3): 12 % fewer bytes on the synthetic library, for
// about 0.1 ms a clip (docs/performance.md, "Index size").
std::string zip_poses(const std::string& packed) {
  std::string out(ZSTD_compressBound(packed.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), packed.data(), packed.size(), 3);
  if (ZSTD_isError(n)) throw DbError(std::string("clip_assets.poses: zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

// The inverse, for the poses of `values` int16 values: packed, those take at most 21 bits a value
// (a 5-bit width per 16 values of at most 20 bits), so a frame that claims more is not ours.
std::string unzip_poses(const std::string& zipped, std::size_t values) {
  const std::size_t most = (values * 21 + 7) / 8 + 1;
  const unsigned long long size = ZSTD_getFrameContentSize(zipped.data(), zipped.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > most)
    throw std::invalid_argument("not a zstd frame of packed poses");
  std::string out(static_cast<std::size_t>(size), '\0');
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), zipped.data(), zipped.size());
  if (ZSTD_isError(n)) throw std::invalid_argument(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != out.size()) throw std::invalid_argument("zstd: a short frame");
  return out;
}

}  // namespace

void bind_assets(Statement& insert, std::int64_t clip_id, const analysis::ClipAssets& a) {
  constexpr const auto& c = kClipAssets;
  insert.bind(c.param("clip_id"), clip_id)
      .bind(c.param("parents"), int_array_json(a.parents))
      .bind_blob(c.param("pose_frames"), analysis::pack_int_list(a.pose_frames))
      .bind_blob(c.param("poses"), zip_poses(analysis::pack_poses(a.poses, a.parents)))
      .bind_blob(c.param("curve_frames"), analysis::pack_int_list(a.curve_frames))
      .bind_blob(c.param("curve"), analysis::pack_curve(a.curve))
      .bind_blob(c.param("candidates"), analysis::pack_int_list(a.candidates));
}

analysis::ClipAssets read_assets(const Statement& s, const std::filesystem::path& db) {
  constexpr const auto& c = kClipAssets;
  const std::int64_t clip_id = s.int64(c["clip_id"]);
  analysis::ClipAssets a;
  const char* column = "parents";
  try {
    a.parents = parse_json_array<int>(s.text(c["parents"]));
    column = "pose_frames";
    a.pose_frames = read_int_list(s, c["pose_frames"]);
    column = "curve_frames";
    a.curve_frames = read_int_list(s, c["curve_frames"]);
    column = "candidates";
    a.candidates = read_int_list(s, c["candidates"]);
    column = "poses";
    if (s.is_blob(c["poses"]))
      a.poses = analysis::unpack_poses(unzip_poses(s.blob(c["poses"]), a.pose_frames.size() * 3 * a.parents.size()),
                                       a.pose_frames.size(), a.parents);
    else
      a.poses = analysis::decode_int16(s.text(c["poses"]));
    column = "curve";
    if (s.is_blob(c["curve"]))
      a.curve = analysis::unpack_curve(s.blob(c["curve"]), a.curve_frames.size());
    else
      a.curve = parse_json_array<float>(s.text(c["curve"]));
  } catch (const std::invalid_argument& e) {
    malformed(db, clip_id, column, e.what());
  }
  if (a.poses.size() != a.pose_frames.size() * 3 * a.parents.size() || a.curve.size() != a.curve_frames.size())
    throw DbError(db.string() + ": clip_assets row of clip " + std::to_string(clip_id) + " has inconsistent sizes");
  return a;
}

}  // namespace mocapkf::db
