#include "db/queries.hpp"

#include <cctype>
#include <filesystem>
#include <type_traits>

#include "db/assets_row.hpp"
#include "db/columns.hpp"
#include "db/schema.hpp"
#include "db/sqlite.hpp"
#include "text/shell_quote.hpp"

namespace mocapkf::db {

namespace {

std::optional<std::int64_t> optional_int(const Statement& s, int column) {
  if (s.is_null(column)) return std::nullopt;
  return s.int64(column);
}

// A keyframes row read with select_list(kKeyframes), from column `first` on, of a clip of
// `analysed_frames` frames. The key frames and parameters (JSON to parse) only `with_frames`:
// query does not show them.
MethodStats read_method(const Statement& s, int first, int analysed_frames, bool with_frames,
                        const std::filesystem::path& db);

// The summary views' aggregates (kSummaryAggregates), from column `first` on.
void read_summary(const Statement& s, int first, SummaryRow& row) {
  const auto at = [first](int column) { return first + column; };
  constexpr const auto& c = kSummaryAggregates;
  row.clips = s.int64(at(c["clips"]));
  row.frames = s.int64(at(c["frames"]));
  row.hours = s.is_null(at(c["hours"])) ? 0.0 : s.real(at(c["hours"]));
  row.mean_ratio_pct = s.real(at(c["mean_ratio_pct"]));
  row.median_ratio_pct = s.real(at(c["median_ratio_pct"]));
  row.mean_paper_error = s.optional_real(at(c["mean_paper_error"]));
  row.mean_pos_mean_pct = s.optional_real(at(c["mean_pos_mean_pct"]));
  row.max_pos_max_pct = s.optional_real(at(c["max_pos_max_pct"]));
  row.mean_pos_mean_cm = s.optional_real(at(c["mean_pos_mean_cm"]));
  row.max_pos_max_cm = s.optional_real(at(c["max_pos_max_cm"]));
  row.clips_with_cm = s.int64(at(c["clips_with_cm"]));
  row.max_pos_p99_pct = s.optional_real(at(c["max_pos_p99_pct"]));
  row.frame_mean_pos_p99_pct = s.optional_real(at(c["frame_mean_pos_p99_pct"]));
  row.max_pos_p99_cm = s.optional_real(at(c["max_pos_p99_cm"]));
  row.frame_mean_pos_p99_cm = s.optional_real(at(c["frame_mean_pos_p99_cm"]));
  row.frames_within_1cm = s.int64(at(c["frames_within_1cm"]));  // SUM of none is NULL: read as 0
  row.frames_with_cm = s.int64(at(c["frames_with_cm"]));
  row.within_1cm_pct = s.optional_real(at(c["within_1cm_pct"]));
}

// A failures row read with select_list(kFailures).
FailureRow read_failure(const Statement& s) {
  constexpr const auto& c = kFailures;
  return FailureRow{s.text(c["path"]),      s.text(c["error"]),           s.int64(c["size"]),
                    s.int64(c["mtime_ns"]), optional_int(s, c["run_id"]), s.text(c["at"])};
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
  explicit Impl(const std::filesystem::path& path) : connection(open(path)) {
    configure(connection, false);
    const int version = schema_version(connection);
    const int latest = latest_schema_version();
    if (version == 0)
      throw DbError(path.string() + ": not a mocapkf index (no schema version; build one with 'mocapkf index')");
    if (version > latest)
      throw DbError(path.string() + ": index schema version " + std::to_string(version) +
                    " is newer than this mocapkf supports (" + std::to_string(latest) + ")");
    if (version < oldest_readable_schema_version())
      throw DbError(path.string() + ": index schema version " + std::to_string(version) +
                    " is older than this mocapkf's (" + std::to_string(latest) +
                    "); run 'mocapkf index' on it once to upgrade");
  }
  static Connection open(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw DbError(path.string() + ": no index database here (build one with: mocapkf index DIR --db " +
                    text::shell_quote(path.string()) + ")");
    return Connection(path, Connection::Mode::ReadOnly);
  }
  Connection connection;
};

IndexReader::IndexReader(const std::filesystem::path& db_path) : impl_(std::make_unique<Impl>(db_path)) {}
IndexReader::~IndexReader() = default;

Summary IndexReader::summary(const std::optional<std::string>& motion_type) {
  Summary out;
  const std::string aggregates = select_list(kSummaryAggregates);
  Statement by_type(impl_->connection,
                    "SELECT motion_type, method, " + aggregates +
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
    Statement all(impl_->connection, "SELECT method, " + aggregates + " FROM method_summary ORDER BY method");
    while (all.step()) {
      SummaryRow row;
      row.method = all.text(0);
      read_summary(all, 1, row);
      out.all_types.push_back(std::move(row));
    }
  }
  // Each group's interpolations, from the rows' parameters (the views predate them).
  Statement interps(impl_->connection,
                    "SELECT DISTINCT c.motion_type, k.method,"
                    " COALESCE(CASE WHEN json_valid(k.params) THEN json_extract(k.params, '$.interp') END, 'linear')"
                    " FROM keyframes k JOIN clips c ON c.id = k.clip_id ORDER BY 3");
  auto add = [](std::string& list, const std::string& interp) {
    if (("," + list + ",").find("," + interp + ",") == std::string::npos) list += (list.empty() ? "" : ",") + interp;
  };
  while (interps.step()) {
    const std::string type = interps.text(0), method = interps.text(1), interp = interps.text(2);
    for (SummaryRow& row : out.by_type)
      if (row.motion_type == type && row.method == method) add(row.interp, interp);
    for (SummaryRow& row : out.all_types)
      if (row.method == method) add(row.interp, interp);
  }
  return out;
}

namespace {

// The ClipRow part of a clips row read with select_list(kClips), from column `first` on.
ClipRow read_clip_row(const Statement& s, int first) {
  const auto at = [first](int column) { return first + column; };
  constexpr const auto& c = kClips;
  ClipRow row;
  row.id = s.int64(at(c["id"]));
  row.path = s.text(at(c["path"]));
  row.format = s.text(at(c["format"]));
  row.trial = s.text(at(c["trial"]));
  row.description = s.text(at(c["description"]));
  row.motion_type = s.text(at(c["motion_type"]));
  row.frames = s.integer(at(c["frames"]));
  row.fps = s.is_null(at(c["fps"])) ? 0.0 : s.real(at(c["fps"]));
  row.first_frame = s.integer(at(c["first_frame"]));
  if (!s.is_null(at(c["blend_frames"]))) row.blend_frames = s.integer(at(c["blend_frames"]));
  return row;
}

// A whole clips row read with select_list(kClips).
ClipDetail read_detail(const Statement& s) {
  constexpr const auto& c = kClips;
  ClipDetail d;
  d.clip = read_clip_row(s, 0);
  d.size = s.int64(c["size"]);
  d.mtime_ns = s.int64(c["mtime_ns"]);
  d.asf_path = s.text(c["asf_path"]);
  d.subject = s.text(c["subject"]);
  d.joints = s.integer(c["joints"]);
  d.channels = s.integer(c["channels"]);
  d.height = s.is_null(c["height"]) ? 0.0 : s.real(c["height"]);
  d.length_unit = s.text(c["length_unit"]);
  d.analysed_frames = s.integer(c["analysed_frames"]);
  d.explained_variance = s.is_null(c["explained_variance"]) ? 0.0 : s.real(c["explained_variance"]);
  d.approximated_roles = nlohmann::json::parse(s.text(c["approximated_roles"])).get<std::vector<std::string>>();
  d.params_key = s.text(c["params_key"]);
  d.indexed_at = s.text(c["indexed_at"]);
  d.run_id = optional_int(s, c["run_id"]);
  return d;
}

void read_details(Statement& s, std::vector<ClipDetail>& out) {
  while (s.step()) out.push_back(read_detail(s));
}

}  // namespace

std::vector<ClipRow> IndexReader::list_clips(const ClipFilter& filter) {
  // The clips first (filtered, ordered, limited), then their key-frame rows joined on: each
  // result row is a clips row (kClips), then a keyframes row (kKeyframes; NULL for a clip
  // without one).
  Statement select(
      impl_->connection,
      "WITH sel AS (SELECT " + select_list(kClips, "c") +
          " FROM clips c"
          " WHERE (?1 IS NULL OR c.motion_type = ?1)"
          " AND (?2 IS NULL OR c.id IN (SELECT rowid FROM clips_fts WHERE clips_fts MATCH ?2))"
          " AND (?3 IS NULL OR c.frames >= ?3)"
          " AND (?4 IS NULL OR EXISTS (SELECT 1 FROM keyframes x WHERE x.clip_id = c.id AND x.method = ?4))"
          " ORDER BY c.path LIMIT ?5)"
          " SELECT " +
          select_list(kClips, "sel") + ", " + select_list(kKeyframes, "k") +
          " FROM sel"
          " LEFT JOIN keyframes k ON k.clip_id = sel.id AND (?4 IS NULL OR k.method = ?4)"
          " ORDER BY sel.path, k.method");
  std::optional<std::string> match;
  if (filter.search) {
    match = fts_query(*filter.search);
    if (match->empty()) match.reset();
  }
  select.bind(1, filter.motion_type).bind(2, match).bind(3, filter.min_frames).bind(4, filter.method);
  select.bind(5, filter.limit ? std::int64_t{*filter.limit} : std::int64_t{-1});
  constexpr int kMethodAt = kClips.size();
  std::vector<ClipRow> out;
  while (select.step()) {
    const std::int64_t id = select.int64(kClips["id"]);
    if (out.empty() || out.back().id != id) out.push_back(read_clip_row(select, 0));
    if (!select.is_null(kMethodAt + kKeyframes["method"]))
      out.back().methods.push_back(
          read_method(select, kMethodAt, select.integer(kClips["analysed_frames"]), false, impl_->connection.path()));
  }
  return out;
}

namespace {

MethodStats read_method(const Statement& s, int first, int analysed_frames, bool with_frames,
                        const std::filesystem::path& db) {
  const auto at = [first](int column) { return first + column; };
  constexpr const auto& c = kKeyframes;
  MethodStats m;
  m.method = s.text(at(c["method"]));
  eval::Metrics& x = m.metrics;  // Statement::real reads NULL as NaN
  x.frames = analysed_frames;
  eval::Metrics::fields(x, [&](auto field) {
    if (field.column.empty()) return;
    const int column = at(c.index_of(field.column));
    using T = std::remove_cvref_t<decltype(field.value)>;
    if constexpr (std::is_same_v<T, double>)
      field.value = s.real(column);
    else if constexpr (std::is_same_v<T, std::optional<int>>)
      field.value = s.is_null(column) ? std::nullopt : std::optional<int>(static_cast<int>(s.integer(column)));
    else
      field.value = static_cast<T>(s.integer(column));
  });
  m.params = nlohmann::json::parse(s.text(at(c["params"])), nullptr, false);  // small; holds "interp"
  if (with_frames) {
    m.frames = parse_frames(s.text(at(c["frames"])), db);
  }
  return m;
}

// One clip's keyframes rows in method order: the statement, prepared once and bound per clip by
// read_methods.
std::string methods_of_clip_sql() {
  return "SELECT " + select_list(kKeyframes) + " FROM keyframes WHERE clip_id = ?1 ORDER BY method";
}

// Appends clip d's methods, with their key frames, read through a methods_of_clip_sql() statement.
void read_methods(Statement& methods, ClipDetail& d, const std::filesystem::path& db) {
  methods.bind(1, d.clip.id);
  while (methods.step()) d.clip.methods.push_back(read_method(methods, 0, d.analysed_frames, true, db));
  methods.reset();
}

}  // namespace

std::vector<IndexReader::TypedPath> IndexReader::typed_paths(std::string_view clip) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path typed(clip);
  if (clip.empty() || !fs::is_regular_file(typed, ec)) return {};
  const fs::path file = fs::weakly_canonical(fs::absolute(typed, ec), ec);
  if (ec) return {};
  // Each run records its library folder (runs.params.dir, absolute); paths are relative to it.
  Statement runs(impl_->connection,
                 "SELECT DISTINCT json_extract(params, '$.dir') FROM runs"
                 " WHERE json_valid(params) AND json_type(params, '$.dir') = 'text'");
  std::vector<TypedPath> out;
  while (runs.step()) {
    const std::string dir = runs.text(0);
    const fs::path root = fs::weakly_canonical(fs::path(dir), ec);
    if (ec) continue;
    const fs::path relative = file.lexically_relative(root);
    if (relative.empty() || *relative.begin() == "..") continue;
    out.push_back({relative.generic_string(), dir});
  }
  return out;
}

std::vector<ClipDetail> IndexReader::find_clips(std::string_view clip) {
  const std::string clip_columns = select_list(kClips);
  Statement exact(impl_->connection, "SELECT " + clip_columns + " FROM clips WHERE path = ?1");
  Statement loose(impl_->connection, "SELECT " + clip_columns +
                                         " FROM clips WHERE trial = ?1"
                                         " OR substr(path, -length(?1) - 1) = '/' || ?1 ORDER BY path");
  std::vector<ClipDetail> out;
  // A file as the user typed it (relative to the working folder, or absolute) under a library
  // folder the index knows: that clip, whatever else its name matches.
  for (const TypedPath& typed : typed_paths(clip)) {
    std::vector<ClipDetail> found;
    exact.bind(1, typed.relative);
    read_details(exact, found);
    exact.reset();
    for (ClipDetail& d : found) {
      const nlohmann::json params = d.run_id ? run_params(*d.run_id) : nlohmann::json();
      if (params.is_object() && params.value("dir", std::string()) == typed.root) out.push_back(std::move(d));
    }
  }
  if (out.empty()) {
    exact.bind(1, clip);
    read_details(exact, out);
  }
  if (out.empty()) {  // only when no path is exactly CLIP
    loose.bind(1, clip);
    read_details(loose, out);
  }
  Statement methods(impl_->connection, methods_of_clip_sql());
  for (ClipDetail& d : out) read_methods(methods, d, impl_->connection.path());
  return out;
}

std::vector<ClipDetail> IndexReader::all_clips() {
  Statement clips(impl_->connection, "SELECT " + select_list(kClips) + " FROM clips ORDER BY path");
  std::vector<ClipDetail> out;
  read_details(clips, out);
  std::map<std::int64_t, std::size_t> at;
  for (std::size_t i = 0; i < out.size(); ++i) at[out[i].clip.id] = i;
  Statement methods(impl_->connection,
                    "SELECT " + select_list(kKeyframes) + " FROM keyframes ORDER BY clip_id, method");
  while (methods.step()) {
    const auto it = at.find(methods.int64(kKeyframes["clip_id"]));
    if (it == at.end()) continue;
    ClipDetail& d = out[it->second];
    d.clip.methods.push_back(read_method(methods, 0, d.analysed_frames, true, impl_->connection.path()));
  }
  return out;
}

void IndexReader::for_each_clip(const std::function<void(ClipDetail&)>& visit) {
  Statement clips(impl_->connection, "SELECT " + select_list(kClips) + " FROM clips ORDER BY path");
  Statement methods(impl_->connection, methods_of_clip_sql());
  while (clips.step()) {
    ClipDetail d = read_detail(clips);
    read_methods(methods, d, impl_->connection.path());
    visit(d);
  }
}

std::vector<ClipDetail> IndexReader::clips_of(std::span<const std::int64_t> clip_ids) {
  Statement clips(impl_->connection, "SELECT " + select_list(kClips) + " FROM clips WHERE id = ?1");
  Statement methods(impl_->connection, methods_of_clip_sql());
  std::vector<ClipDetail> out;
  for (const std::int64_t id : clip_ids) {
    clips.bind(1, id);
    if (clips.step()) read_methods(methods, out.emplace_back(read_detail(clips)), impl_->connection.path());
    clips.reset();
  }
  return out;
}

std::map<std::int64_t, analysis::ClipAssets> IndexReader::all_assets() {
  const std::filesystem::path& db = impl_->connection.path();
  constexpr const auto& c = kClipAssets;
  Statement select(impl_->connection, "SELECT " + select_list(c) + " FROM clip_assets");
  std::map<std::int64_t, analysis::ClipAssets> out;
  while (select.step()) {
    out.emplace(select.int64(c["clip_id"]), read_assets(select, db));
  }
  return out;
}

std::map<std::int64_t, analysis::ClipAssets> IndexReader::assets_of(std::span<const std::int64_t> clip_ids) {
  const std::filesystem::path& db = impl_->connection.path();
  constexpr const auto& c = kClipAssets;
  Statement select(impl_->connection, "SELECT " + select_list(c) + " FROM clip_assets WHERE clip_id = ?1");
  std::map<std::int64_t, analysis::ClipAssets> out;
  for (const std::int64_t id : clip_ids) {
    select.bind(1, id);
    if (select.step()) out.emplace(id, read_assets(select, db));
    select.reset();
  }
  return out;
}

std::vector<FailureRow> IndexReader::failures() {
  Statement select(impl_->connection, "SELECT " + select_list(kFailures) + " FROM failures ORDER BY path");
  std::vector<FailureRow> out;
  while (select.step()) out.push_back(read_failure(select));
  return out;
}

std::vector<std::string> IndexReader::motion_types() {
  Statement select(impl_->connection, "SELECT DISTINCT motion_type FROM clips ORDER BY motion_type");
  std::vector<std::string> out;
  while (select.step()) out.push_back(select.text(0));
  return out;
}

std::vector<FailureRow> IndexReader::find_failures(std::string_view clip) {
  Statement select(impl_->connection,
                   "SELECT " + select_list(kFailures) +
                       " FROM failures"
                       " WHERE path = ?1 OR substr(path, -length(?1) - 1) = '/' || ?1 ORDER BY path");
  std::vector<FailureRow> out;
  for (const TypedPath& typed : typed_paths(clip)) {  // as find_clips: the typed file first
    select.bind(1, typed.relative);
    while (select.step()) out.push_back(read_failure(select));
    select.reset();
    if (!out.empty()) return out;
  }
  select.bind(1, clip);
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
