#pragma once
// Each table's columns, written once, in the schema's order (PRAGMA table_info's cid order). The
// schema itself is db/schema.cpp's migrations; a migration that adds a column appends it to its
// list here too, and tests/db/columns_test.cpp fails until both agree.
//
// Statements are built from these lists (select_list, insert_sql), and a column is read, or a
// parameter bound, through its name: kClips["path"] is its 0-based position, worked out at
// compile time, so a read cannot drift from its SELECT and a misspelt name does not compile.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "eval/metrics.hpp"

namespace mocapkf::db {

template <std::size_t N>
struct Columns {
  std::string_view table;
  std::array<std::string_view, N> names;

  static constexpr int size() { return static_cast<int>(N); }
  // The position of `column` in names (= in select_list's result row); a name not listed is no
  // constant expression, so a compile error.
  consteval int operator[](std::string_view column) const {
    for (std::size_t i = 0; i < N; ++i)
      if (names[i] == column) return static_cast<int>(i);
    throw "no such column";
  }
  // The 1-based parameter of `column` in insert_sql's statement.
  consteval int param(std::string_view column) const { return (*this)[column] + 1; }
  // The same lookups for a name known only from a field table: −1 when not listed (field tables
  // check theirs at compile time with static_assert, so −1 never reaches a statement).
  constexpr int index_of(std::string_view column) const {
    for (std::size_t i = 0; i < N; ++i)
      if (names[i] == column) return static_cast<int>(i);
    return -1;
  }
};

template <std::size_t N>
Columns(std::string_view, std::array<std::string_view, N>) -> Columns<N>;

// clang-format off
inline constexpr Columns kRuns{"runs", std::to_array<std::string_view>({
    "id", "started_at", "finished_at", "tool_version", "params", "threads", "seen", "indexed", "skipped",
    "failed"})};

inline constexpr Columns kClips{"clips", std::to_array<std::string_view>({
    "id", "path", "size", "mtime_ns", "format", "asf_path", "subject", "trial", "description", "motion_type",
    "frames", "fps", "joints", "channels", "height", "length_unit", "first_frame", "analysed_frames",
    "explained_variance", "approximated_roles", "params_key", "indexed_at", "run_id", "blend_frames"})};

// One row per (clip, method): the method's key frames and eval::Metrics.
inline constexpr Columns kKeyframes{"keyframes", std::to_array<std::string_view>({
    "clip_id", "method", "params", "k", "ratio_pct", "paper_error", "paper_rmse", "pos_mean", "pos_max",
    "pos_mean_pct", "pos_max_pct", "pos_mean_cm", "pos_max_cm", "frames", "pos_p99", "pos_p99_pct",
    "pos_p99_cm", "frames_within_1cm"})};

// clang-format on

// Every column eval::Metrics::fields names is a keyframes column.
constexpr bool keyframes_hold_every_metric() {
  eval::Metrics m{};
  bool ok = true;
  eval::Metrics::fields(
      m, [&](auto field) { ok = ok && (field.column.empty() || kKeyframes.index_of(field.column) >= 0); });
  return ok;
}
static_assert(keyframes_hold_every_metric(), "a column of eval::Metrics::fields is not in kKeyframes");

// clang-format off
inline constexpr Columns kFailures{"failures", std::to_array<std::string_view>({
    "path", "error", "size", "mtime_ns", "params_key", "run_id", "at"})};

inline constexpr Columns kClipAssets{"clip_assets", std::to_array<std::string_view>({
    "clip_id", "parents", "pose_frames", "poses", "curve_frames", "curve", "candidates"})};

// The shard bookkeeping (db/shards.hpp): a shard file's one row, its runs, a merged index's shards.
inline constexpr Columns kShard{"shard", std::to_array<std::string_view>({
    "id", "shard_index", "shard_count", "params_key", "tool_version"})};

inline constexpr Columns kShardRuns{"shard_runs", std::to_array<std::string_view>({
    "run_id", "shard_index", "shard_count", "host", "complete"})};

inline constexpr Columns kMergedShards{"merged_shards", std::to_array<std::string_view>({
    "shard_index", "shard_count", "params_key", "tool_version", "host", "source", "signature", "merged_at"})};

// The aggregates of the summary views, after their grouping columns (type_summary: motion_type,
// method; method_summary: method). The table name is empty: two views share the list.
inline constexpr Columns kSummaryAggregates{"", std::to_array<std::string_view>({
    "clips", "frames", "hours", "mean_ratio_pct", "median_ratio_pct", "mean_paper_error", "mean_pos_mean_pct",
    "max_pos_max_pct", "mean_pos_mean_cm", "max_pos_max_cm", "clips_with_cm", "max_pos_p99_pct",
    "frame_mean_pos_p99_pct", "max_pos_p99_cm", "frame_mean_pos_p99_cm", "frames_within_1cm", "frames_with_cm",
    "within_1cm_pct"})};
// clang-format on

// "a.x, a.y, ..." (no "a." when `alias` is empty): every column, in order.
std::string select_list(std::span<const std::string_view> names, std::string_view alias = {});
template <std::size_t N>
std::string select_list(const Columns<N>& columns, std::string_view alias = {}) {
  return select_list(std::span<const std::string_view>(columns.names), alias);
}

// A column whose inserted value is an SQL expression (e.g. the current time) instead of a parameter.
struct Computed {
  std::string_view column;
  std::string_view expression;
};

// "<verb> INTO table (every column) VALUES (?1, ?2, ...)": column i is parameter i + 1, so
// Columns::param names it; a parameter left unbound is NULL (for an INTEGER PRIMARY KEY: a new id).
std::string insert_sql(std::string_view table, std::span<const std::string_view> names,
                       const std::vector<Computed>& computed = {}, std::string_view verb = "INSERT");
template <std::size_t N>
std::string insert_sql(const Columns<N>& columns, const std::vector<Computed>& computed = {},
                       std::string_view verb = "INSERT") {
  return insert_sql(columns.table, std::span<const std::string_view>(columns.names), computed, verb);
}

}  // namespace mocapkf::db
