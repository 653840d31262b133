#pragma once
// Output of the index commands (query, show): aligned text tables, number formatting, and the
// JSON form of the db query results (keys documented in docs/index.md).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/method_order.hpp"
#include "db/queries.hpp"

namespace mocapkf::cli {

// How a table meets the terminal: the compact columns, or every one (--wide); and the width
// to fit (0: none, as for a pipe without COLUMNS).
struct TableLayout {
  bool wide = false;
  std::size_t width = 0;
};
// --wide, and the terminal's width: COLUMNS when set, else the terminal's own, else 0.
TableLayout table_layout(bool wide);

// Columns padded to their widest cell; numeric columns right-aligned. Cells go through
// printable(): control characters and invalid UTF-8 in names are printed escaped.
class TextTable {
 public:
  enum class Align { Left, Right };
  enum class Fit { Keep, CutEnd, CutStart };  // how a cell may be shortened to fit the width
  struct Column {
    std::string header;
    Align align = Align::Left;
    bool wide_only = false;  // shown only with --wide
    Fit fit = Fit::Keep;
  };
  explicit TextTable(std::vector<Column> columns);
  void add_row(std::vector<std::string> cells);  // missing trailing cells are empty
  void add_separator();
  // Every column, at full width.
  void print(std::ostream& out) const;
  // The compact columns unless layout.wide; cut to layout.width (when set and not wide) by
  // shortening the columns that may be, widest first, to no less than 12 characters each.
  void print(std::ostream& out, const TableLayout& layout) const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;  // an empty row is a separator
};

// Fixed-point with `decimals` digits; "-" for no value.
std::string format_number(std::optional<double> value, int decimals);
std::string format_int(long long value);
// At most `width` characters, "..." marking a cut.
std::string truncate(const std::string& text, std::size_t width);
// The same, cut at the start ("...daz/13_13.bvh"): a path keeps its file name.
std::string truncate_start(const std::string& text, std::size_t width);
// A length of time in the unit that reads best: "2.35 h", "12.4 min", "41 s".
std::string format_span(double seconds);

// "amplitude (paper)": a method and its role, for text tables.
std::string method_cell(const std::string& method);

nlohmann::json to_json(const db::SummaryRow& row);
nlohmann::json to_json(const db::Summary& summary);
nlohmann::json to_json(const db::MethodStats& stats, bool with_frames);
nlohmann::json to_json(const db::ClipRow& clip);
nlohmann::json to_json(const db::ClipDetail& detail);
nlohmann::json to_json(const db::FailureRow& failure);

}  // namespace mocapkf::cli
