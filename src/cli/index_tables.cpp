#include "cli/index_tables.hpp"
#include "analysis/analyse.hpp"

#include "cli/text_output.hpp"
#include "eval/metrics_json.hpp"
#include "keyframes/methods.hpp"
#include "report/left_out.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace mocapkf::cli {

namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json optional_json(const std::optional<std::int64_t>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json empty_as_null(const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); }

}  // namespace

TextTable::TextTable(std::vector<Column> columns) : columns_(std::move(columns)) {}

void TextTable::add_row(std::vector<std::string> cells) {
  cells.resize(columns_.size());
  for (std::string& cell : cells) cell = printable(cell);  // names from disk: no raw escape codes
  rows_.push_back(std::move(cells));
}

void TextTable::add_separator() { rows_.emplace_back(); }

TableLayout table_layout(bool wide) {
  TableLayout layout;
  layout.wide = wide;
  if (const char* columns = std::getenv("COLUMNS"); columns && *columns) {
    char* end = nullptr;
    const long n = std::strtol(columns, &end, 10);
    if (*end == '\0' && n > 0) layout.width = static_cast<std::size_t>(n);
  } else if (winsize size{}; ::isatty(STDOUT_FILENO) && ::ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0) {
    layout.width = size.ws_col;
  }
  return layout;
}

void TextTable::print(std::ostream& out) const { print(out, TableLayout{true, 0}); }

void TextTable::print(std::ostream& out, const TableLayout& layout) const {
  std::vector<std::size_t> shown;
  for (std::size_t c = 0; c < columns_.size(); ++c)
    if (layout.wide || !columns_[c].wide_only) shown.push_back(c);
  std::vector<std::size_t> width(shown.size());
  for (std::size_t i = 0; i < shown.size(); ++i) {
    width[i] = columns_[shown[i]].header.size();
    for (const auto& row : rows_)
      if (!row.empty()) width[i] = std::max(width[i], row[shown[i]].size());
  }
  const auto total = [&] {
    std::size_t sum = 2 * (shown.size() - 1);
    for (std::size_t w : width) sum += w;
    return sum;
  };
  // Fit the terminal: shorten the widest column that may be cut, one character at a time.
  constexpr std::size_t kMinimum = 12;
  if (layout.width > 0 && !layout.wide) {
    while (total() > layout.width) {
      std::size_t widest = shown.size();
      for (std::size_t i = 0; i < shown.size(); ++i)
        if (columns_[shown[i]].fit != Fit::Keep && width[i] > kMinimum &&
            (widest == shown.size() || width[i] > width[widest]))
          widest = i;
      if (widest == shown.size()) break;
      --width[widest];
    }
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t i = 0; i < shown.size(); ++i) {
      const Column& column = columns_[shown[i]];
      std::string cell = cells[shown[i]];
      if (cell.size() > width[i])
        cell = column.fit == Fit::CutStart ? truncate_start(cell, width[i]) : truncate(cell, width[i]);
      const std::string pad(width[i] - cell.size(), ' ');
      if (i > 0) text += "  ";
      text += column.align == Align::Right ? pad + cell : cell + pad;
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << '\n';
  };
  std::vector<std::string> headers;
  for (const auto& column : columns_) headers.push_back(column.header);
  line(headers);
  const std::string rule(total(), '-');
  out << rule << '\n';
  for (const auto& row : rows_) {
    if (row.empty())
      out << rule << '\n';
    else
      line(row);
  }
}

std::string format_number(std::optional<double> value, int decimals) {
  if (!value) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, *value);
  return buffer;
}

std::string format_int(long long value) { return std::to_string(value); }

std::string truncate(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  if (width <= 3) return text.substr(0, width);
  return text.substr(0, width - 3) + "...";
}

std::string truncate_start(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  if (width <= 3) return text.substr(text.size() - width);
  return "..." + text.substr(text.size() - (width - 3));
}

std::string format_span(double seconds) {
  char buffer[32];
  if (seconds >= 3600 * 0.995)
    std::snprintf(buffer, sizeof buffer, "%.2f h", seconds / 3600);
  else if (seconds >= 59.5)
    std::snprintf(buffer, sizeof buffer, "%.1f min", seconds / 60);
  else
    std::snprintf(buffer, sizeof buffer, "%.0f s", seconds);
  return buffer;
}

std::string method_cell(const std::string& method) {
  return method + " (" + std::string(keyframes::role_label(method)) + ")";
}

nlohmann::json to_json(const db::SummaryRow& row) {
  nlohmann::json j;
  if (!row.motion_type.empty()) j["motion_type"] = row.motion_type;
  j["method"] = row.method;
  j["role"] = std::string(keyframes::role_label(row.method));
  j["interp"] = row.interp;
  j["clips"] = row.clips;
  j["frames"] = row.frames;
  j["hours"] = row.hours;
  j["mean_ratio_pct"] = row.mean_ratio_pct;
  j["median_ratio_pct"] = row.median_ratio_pct;
  j["mean_paper_error"] = optional_json(row.mean_paper_error);
  j["mean_pos_mean_pct"] = optional_json(row.mean_pos_mean_pct);
  j["max_pos_max_pct"] = optional_json(row.max_pos_max_pct);
  j["mean_pos_mean_cm"] = optional_json(row.mean_pos_mean_cm);
  j["max_pos_max_cm"] = optional_json(row.max_pos_max_cm);
  j["clips_with_cm"] = row.clips_with_cm;
  j["max_pos_p99_pct"] = optional_json(row.max_pos_p99_pct);
  j["frame_mean_pos_p99_pct"] = optional_json(row.frame_mean_pos_p99_pct);
  j["max_pos_p99_cm"] = optional_json(row.max_pos_p99_cm);
  j["frame_mean_pos_p99_cm"] = optional_json(row.frame_mean_pos_p99_cm);
  j["frames_within_1cm"] = row.frames_within_1cm;
  j["frames_with_cm"] = row.frames_with_cm;
  j["within_1cm_pct"] = optional_json(row.within_1cm_pct);
  return j;
}

nlohmann::json to_json(const db::Summary& summary) {
  nlohmann::json by_type = nlohmann::json::array();
  for (const auto& row : summary.by_type) by_type.push_back(to_json(row));
  nlohmann::json all = nlohmann::json::array();
  for (const auto& row : summary.all_types) all.push_back(to_json(row));
  return {{"by_type", by_type}, {"all_types", all}};
}

nlohmann::json to_json(const db::MethodStats& m, bool with_frames) {
  nlohmann::json j = eval::metrics_json(m.metrics);
  j["method"] = m.method;
  j["role"] = std::string(keyframes::role_label(m.method));
  j["interp"] = analysis::interpolation_name(m.params);
  if (with_frames) {
    j["params"] = m.params;
    j["keyframes"] = m.frames;
  }
  return j;
}

nlohmann::json to_json(const db::ClipRow& clip) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& m : clip.methods) methods.push_back(to_json(m, false));
  return {{"path", clip.path},
          {"format", clip.format},
          {"trial", empty_as_null(clip.trial)},
          {"description", empty_as_null(clip.description)},
          {"motion_type", clip.motion_type},
          {"frames", clip.frames},
          {"fps", clip.fps},
          {"first_frame", clip.first_frame},
          {"blend_frames", clip.blend_frames ? nlohmann::json(*clip.blend_frames) : nlohmann::json(nullptr)},
          {"methods", methods}};
}

nlohmann::json to_json(const db::ClipDetail& d) {
  nlohmann::json j = to_json(d.clip);
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& m : d.clip.methods) {
    methods.push_back(to_json(m, true));
    methods.back()["keyframes_in_file"] = report::in_file(m.frames, d.clip.first_frame);
  }
  j["methods"] = methods;
  j["size"] = d.size;
  j["mtime_ns"] = d.mtime_ns;
  j["asf_path"] = empty_as_null(d.asf_path);
  j["subject"] = empty_as_null(d.subject);
  j["joints"] = d.joints;
  j["channels"] = d.channels;
  j["height"] = d.height;
  j["length_unit"] = empty_as_null(d.length_unit);
  j["analysed_frames"] = d.analysed_frames;
  j["explained_variance"] = d.explained_variance;
  j["approximated_roles"] = d.approximated_roles;
  // The params key is canonical JSON; shown as such when it parses.
  nlohmann::json key = nlohmann::json::parse(d.params_key, nullptr, false);
  j["params_key"] = key.is_discarded() ? nlohmann::json(d.params_key) : key;
  j["indexed_at"] = d.indexed_at;
  j["run_id"] = optional_json(d.run_id);
  return j;
}

nlohmann::json to_json(const db::FailureRow& f) {
  return {{"path", f.path},
          {"error", f.error},
          {"size", f.size},
          {"mtime_ns", f.mtime_ns},
          {"run_id", optional_json(f.run_id)},
          {"at", f.at}};
}

}  // namespace mocapkf::cli
