#pragma once
// Output of the index commands (query, show): aligned text tables, number formatting, and the
// JSON form of the db query results (keys documented in docs/index.md).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/queries.hpp"

namespace mocapkf::cli {

// Columns padded to their widest cell; numeric columns right-aligned. Cells go through
// printable(): control characters and invalid UTF-8 in names are printed escaped.
class TextTable {
 public:
  enum class Align { Left, Right };
  struct Column {
    std::string header;
    Align align = Align::Left;
  };
  explicit TextTable(std::vector<Column> columns);
  void add_row(std::vector<std::string> cells);  // missing trailing cells are empty
  void add_separator();
  void print(std::ostream& out) const;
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

// Puts methods in the method table's order (keyframes/methods.hpp), as every output shows them;
// the index returns them by name.
void order_methods(db::Summary& summary);
void order_methods(std::vector<db::ClipRow>& clips);
void order_methods(db::ClipDetail& detail);
// "amplitude (paper)": a method and its role, for text tables.
std::string method_cell(const std::string& method);

nlohmann::json to_json(const db::SummaryRow& row);
nlohmann::json to_json(const db::Summary& summary);
nlohmann::json to_json(const db::MethodStats& stats, bool with_frames);
nlohmann::json to_json(const db::ClipRow& clip);
nlohmann::json to_json(const db::ClipDetail& detail);
nlohmann::json to_json(const db::FailureRow& failure);

}  // namespace mocapkf::cli
