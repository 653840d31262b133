#include "db/queries.hpp"

#include <cctype>
#include <filesystem>

#include "db/schema.hpp"
#include "db/sqlite.hpp"

namespace mocapkf::db {

namespace {

std::optional<std::int64_t> optional_int(const Statement& s, int column) {
  if (s.is_null(column)) return std::nullopt;
  return s.int64(column);
}

// The columns of a keyframes row that MethodStats holds, starting at `first`.
constexpr std::string_view kMethodColumns =
    "k.method, k.k, k.ratio_pct, k.paper_error, k.paper_rmse, k.pos_mean, k.pos_max,"
    " k.pos_mean_pct, k.pos_max_pct, k.pos_mean_cm, k.pos_max_cm,"
    " k.pos_p99, k.pos_p99_pct, k.pos_p99_cm, k.frames_within_1cm";
constexpr int kMethodColumnCount = 15;

MethodStats read_method(const Statement& s, int first) {
  MethodStats m;
  m.method = s.text(first);
  m.k = s.integer(first + 1);
  m.ratio_pct = s.real(first + 2);
  m.paper_error = s.optional_real(first + 3);
  m.paper_rmse = s.optional_real(first + 4);
  m.pos_mean = s.optional_real(first + 5);
  m.pos_max = s.optional_real(first + 6);
  m.pos_mean_pct = s.optional_real(first + 7);
  m.pos_max_pct = s.optional_real(first + 8);
  m.pos_mean_cm = s.optional_real(first + 9);
  m.pos_max_cm = s.optional_real(first + 10);
  m.pos_p99 = s.optional_real(first + 11);
  m.pos_p99_pct = s.optional_real(first + 12);
  m.pos_p99_cm = s.optional_real(first + 13);
  m.frames_within_1cm = optional_int(s, first + 14);
  return m;
}

// Columns of the summary views after their grouping columns.
constexpr std::string_view kSummaryColumns =
    "clips, frames, hours, mean_ratio_pct, median_ratio_pct, mean_paper_error, mean_pos_mean_pct,"
    " max_pos_max_pct, mean_pos_mean_cm, max_pos_max_cm, clips_with_cm, max_pos_p99_pct,"
    " frame_mean_pos_p99_pct, max_pos_p99_cm, frame_mean_pos_p99_cm, frames_within_1cm, frames_with_cm,"
    " within_1cm_pct";

void read_summary(const Statement& s, int first, SummaryRow& row) {
  row.clips = s.int64(first);
  row.frames = s.int64(first + 1);
  row.hours = s.is_null(first + 2) ? 0.0 : s.real(first + 2);
  row.mean_ratio_pct = s.real(first + 3);
  row.median_ratio_pct = s.real(first + 4);
  row.mean_paper_error = s.optional_real(first + 5);
  row.mean_pos_mean_pct = s.optional_real(first + 6);
  row.max_pos_max_pct = s.optional_real(first + 7);
  row.mean_pos_mean_cm = s.optional_real(first + 8);
  row.max_pos_max_cm = s.optional_real(first + 9);
  row.clips_with_cm = s.int64(first + 10);
  row.max_pos_p99_pct = s.optional_real(first + 11);
  row.frame_mean_pos_p99_pct = s.optional_real(first + 12);
  row.max_pos_p99_cm = s.optional_real(first + 13);
  row.frame_mean_pos_p99_cm = s.optional_real(first + 14);
  row.frames_within_1cm = s.int64(first + 15);  // SUM of none is NULL: read as 0
  row.frames_with_cm = s.int64(first + 16);
  row.within_1cm_pct = s.optional_real(first + 17);
}

FailureRow read_failure(const Statement& s) {
  return FailureRow{s.text(0), s.text(1), s.int64(2), s.int64(3), optional_int(s, 4), s.text(5)};
}

std::vector<int> parse_frames(const std::string& json_text, const std::filesystem::path& db) {
  try {
    return nlohmann::json::parse(json_text).get<std::vector<int>>();
  } catch (const nlohmann::json::exception& e) {
    throw DbError(db.string() + ": malformed keyframes.frames '" + json_text.substr(0, 40) + "': " + e.what());
  }
}

}  // namespace

std::string fts_query(std::string_view text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    std::string_view word = text.substr(start, i - start);
    if (word.empty()) continue;
    const bool prefix = word.size() > 1 && word.back() == '*';
    if (prefix) word.remove_suffix(1);
    if (!out.empty()) out += ' ';
    out += '"';
    for (char c : word) {
      if (c == '"') out += '"';  // FTS5 string: a quote is doubled
      out += c;
    }
    out += '"';
    if (prefix) out += '*';
  }
  return out;
}

struct IndexReader::Impl {
  explicit Impl(const std::filesystem::path& path)
      : connection(open(path)) {
    configure(connection, false);
    const int version = schema_version(connection);
    const int latest = latest_schema_version();
    if (version == 0)
      throw DbError(path.string() + ": not a mocapkf index (no schema version; build one with 'mocapkf index')");
    if (version > latest)
      throw DbError(path.string() + ": index schema version " + std::to_string(version) +
                    " is newer than this mocapkf supports (" + std::to_string(latest) + ")");
    if (version < latest)
      throw DbError(path.string() + ": index schema version " + std::to_string(version) +
                    " is older than this mocapkf's (" + std::to_string(latest) +
                    "); run 'mocapkf index' on it once to upgrade");
  }
  static Connection open(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw DbError(path.string() + ": no index database here (build one with 'mocapkf index DIR --db " +
                    path.string() + "')");
    return Connection(path, Connection::Mode::ReadOnly);
  }
  Connection connection;
};

IndexReader::IndexReader(const std::filesystem::path& db_path) : impl_(std::make_unique<Impl>(db_path)) {}
IndexReader::~IndexReader() = default;

Summary IndexReader::summary(const std::optional<std::string>& motion_type) {
  Summary out;
  Statement by_type(impl_->connection,
                    "SELECT motion_type, method, " + std::string(kSummaryColumns) +
                        " FROM type_summary WHERE ?1 IS NULL OR motion_type = ?1 ORDER BY motion_type, method");
  by_type.bind(1, motion_type);
  while (by_type.step()) {
    SummaryRow row;
    row.motion_type = by_type.text(0);
    row.method = by_type.text(1);
    read_summary(by_type, 2, row);
    out.by_type.push_back(std::move(row));
  }
  if (!motion_type) {
    Statement all(impl_->connection,
                  "SELECT method, " + std::string(kSummaryColumns) + " FROM method_summary ORDER BY method");
    while (all.step()) {
      SummaryRow row;
      row.method = all.text(0);
      read_summary(all, 1, row);
      out.all_types.push_back(std::move(row));
    }
  }
  return out;
}

std::vector<ClipRow> IndexReader::list_clips(const ClipFilter& filter) {
  // The clips first (filtered, ordered, limited), then their key-frame rows joined on.
  Statement select(impl_->connection,
                   "WITH sel AS (SELECT c.id, c.path, c.format, c.trial, c.description, c.motion_type,"
                   " c.frames, c.fps FROM clips c"
                   " WHERE (?1 IS NULL OR c.motion_type = ?1)"
                   " AND (?2 IS NULL OR c.id IN (SELECT rowid FROM clips_fts WHERE clips_fts MATCH ?2))"
                   " AND (?3 IS NULL OR c.frames >= ?3)"
                   " AND (?4 IS NULL OR EXISTS (SELECT 1 FROM keyframes x WHERE x.clip_id = c.id AND x.method = ?4))"
                   " ORDER BY c.path LIMIT ?5)"
                   " SELECT sel.*, " + std::string(kMethodColumns) + " FROM sel"
                   " LEFT JOIN keyframes k ON k.clip_id = sel.id AND (?4 IS NULL OR k.method = ?4)"
                   " ORDER BY sel.path, k.method");
  std::optional<std::string> match;
  if (filter.search) {
    match = fts_query(*filter.search);
    if (match->empty()) match.reset();
  }
  select.bind(1, filter.motion_type).bind(2, match).bind(3, filter.min_frames).bind(4, filter.method);
  select.bind(5, filter.limit ? std::int64_t{*filter.limit} : std::int64_t{-1});
  std::vector<ClipRow> out;
  while (select.step()) {
    const std::int64_t id = select.int64(0);
    if (out.empty() || out.back().id != id) {
      ClipRow row;
      row.id = id;
      row.path = select.text(1);
      row.format = select.text(2);
      row.trial = select.text(3);
      row.description = select.text(4);
      row.motion_type = select.text(5);
      row.frames = select.integer(6);
      row.fps = select.is_null(7) ? 0.0 : select.real(7);
      out.push_back(std::move(row));
    }
    if (!select.is_null(8)) out.back().methods.push_back(read_method(select, 8));
  }
  return out;
}

namespace {

constexpr std::string_view kDetailColumns =
    "id, path, format, trial, description, motion_type, frames, fps, size, mtime_ns, asf_path, subject,"
    " joints, channels, height, length_unit, first_frame, analysed_frames, explained_variance,"
    " approximated_roles, params_key, indexed_at, run_id";

void read_details(Statement& s, std::vector<ClipDetail>& out) {
  while (s.step()) {
    ClipDetail d;
    d.clip.id = s.int64(0);
    d.clip.path = s.text(1);
    d.clip.format = s.text(2);
    d.clip.trial = s.text(3);
    d.clip.description = s.text(4);
    d.clip.motion_type = s.text(5);
    d.clip.frames = s.integer(6);
    d.clip.fps = s.is_null(7) ? 0.0 : s.real(7);
    d.size = s.int64(8);
    d.mtime_ns = s.int64(9);
    d.asf_path = s.text(10);
    d.subject = s.text(11);
    d.joints = s.integer(12);
    d.channels = s.integer(13);
    d.height = s.is_null(14) ? 0.0 : s.real(14);
    d.length_unit = s.text(15);
    d.first_frame = s.integer(16);
    d.analysed_frames = s.integer(17);
    d.explained_variance = s.is_null(18) ? 0.0 : s.real(18);
    d.approximated_roles = nlohmann::json::parse(s.text(19)).get<std::vector<std::string>>();
    d.params_key = s.text(20);
    d.indexed_at = s.text(21);
    d.run_id = optional_int(s, 22);
    out.push_back(std::move(d));
  }
}

// A keyframes row read with kMethodColumns, then params and frames.
MethodStats read_full_method(const Statement& s, int first, const std::filesystem::path& db) {
  MethodStats m = read_method(s, first);
  m.params = nlohmann::json::parse(s.text(first + kMethodColumnCount), nullptr, false);
  m.frames = parse_frames(s.text(first + kMethodColumnCount + 1), db);
  return m;
}

template <typename T>
std::vector<T> parse_array(const std::string& text, const char* column, const std::filesystem::path& db) {
  try {
    return nlohmann::json::parse(text).get<std::vector<T>>();
  } catch (const nlohmann::json::exception& e) {
    throw DbError(db.string() + ": malformed clip_assets." + column + ": " + e.what());
  }
}

}  // namespace

std::vector<ClipDetail> IndexReader::find_clips(std::string_view clip) {
  Statement exact(impl_->connection, "SELECT " + std::string(kDetailColumns) + " FROM clips WHERE path = ?1");
  Statement loose(impl_->connection,
                  "SELECT " + std::string(kDetailColumns) + " FROM clips WHERE trial = ?1"
                  " OR substr(path, -length(?1) - 1) = '/' || ?1 ORDER BY path");
  std::vector<ClipDetail> out;
  exact.bind(1, clip);
  read_details(exact, out);
  if (out.empty()) {  // only when no path is exactly CLIP
    loose.bind(1, clip);
    read_details(loose, out);
  }
  Statement methods(impl_->connection,
                    "SELECT " + std::string(kMethodColumns) + ", k.params, k.frames FROM keyframes k"
                    " WHERE k.clip_id = ?1 ORDER BY k.method");
  for (ClipDetail& d : out) {
    methods.bind(1, d.clip.id);
    while (methods.step()) d.clip.methods.push_back(read_full_method(methods, 0, impl_->connection.path()));
    methods.reset();
  }
  return out;
}

std::vector<ClipDetail> IndexReader::all_clips() {
  Statement clips(impl_->connection, "SELECT " + std::string(kDetailColumns) + " FROM clips ORDER BY path");
  std::vector<ClipDetail> out;
  read_details(clips, out);
  std::map<std::int64_t, std::size_t> at;
  for (std::size_t i = 0; i < out.size(); ++i) at[out[i].clip.id] = i;
  Statement methods(impl_->connection,
                    "SELECT k.clip_id, " + std::string(kMethodColumns) + ", k.params, k.frames FROM keyframes k"
                    " ORDER BY k.clip_id, k.method");
  while (methods.step()) {
    const auto it = at.find(methods.int64(0));
    if (it != at.end()) out[it->second].clip.methods.push_back(read_full_method(methods, 1, impl_->connection.path()));
  }
  return out;
}

std::map<std::int64_t, analysis::ClipAssets> IndexReader::all_assets() {
  const std::filesystem::path& db = impl_->connection.path();
  Statement select(impl_->connection,
                   "SELECT clip_id, parents, pose_frames, poses, curve_frames, curve, candidates FROM clip_assets");
  std::map<std::int64_t, analysis::ClipAssets> out;
  while (select.step()) {
    analysis::ClipAssets a;
    a.parents = parse_array<int>(select.text(1), "parents", db);
    a.pose_frames = parse_array<int>(select.text(2), "pose_frames", db);
    try {
      a.poses = analysis::decode_int16(select.text(3));
    } catch (const std::invalid_argument& e) {
      throw DbError(db.string() + ": malformed clip_assets.poses: " + e.what());
    }
    a.curve_frames = parse_array<int>(select.text(4), "curve_frames", db);
    a.curve = parse_array<float>(select.text(5), "curve", db);
    a.candidates = parse_array<int>(select.text(6), "candidates", db);
    if (a.poses.size() != a.pose_frames.size() * 3 * a.parents.size() || a.curve.size() != a.curve_frames.size())
      throw DbError(db.string() + ": clip_assets row of clip " + std::to_string(select.int64(0)) +
                    " has inconsistent sizes");
    out.emplace(select.int64(0), std::move(a));
  }
  return out;
}

std::vector<FailureRow> IndexReader::failures() {
  Statement select(impl_->connection,
                   "SELECT path, error, size, mtime_ns, run_id, at FROM failures ORDER BY path");
  std::vector<FailureRow> out;
  while (select.step()) out.push_back(read_failure(select));
  return out;
}

std::vector<FailureRow> IndexReader::find_failures(std::string_view clip) {
  Statement select(impl_->connection,
                   "SELECT path, error, size, mtime_ns, run_id, at FROM failures"
                   " WHERE path = ?1 OR substr(path, -length(?1) - 1) = '/' || ?1 ORDER BY path");
  select.bind(1, clip);
  std::vector<FailureRow> out;
  while (select.step()) out.push_back(read_failure(select));
  return out;
}

nlohmann::json IndexReader::run_params(std::int64_t run_id) {
  Statement select(impl_->connection, "SELECT params FROM runs WHERE id = ?1");
  select.bind(1, run_id);
  if (!select.step() || select.is_null(0)) return nullptr;
  return nlohmann::json::parse(select.text(0), nullptr, false);
}

}  // namespace mocapkf::db
