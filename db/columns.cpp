#include "db/columns.hpp"

#include <algorithm>
#include <stdexcept>

namespace mocapkf::db {

std::string select_list(std::span<const std::string_view> names, std::string_view alias) {
  std::string out;
  for (const std::string_view name : names) {
    if (!out.empty()) out += ", ";
    if (!alias.empty()) out.append(alias).push_back('.');
    out += name;
  }
  return out;
}

std::string insert_sql(std::string_view table, std::span<const std::string_view> names,
                       const std::vector<Computed>& computed, std::string_view verb) {
  for (const Computed& c : computed)
    if (std::find(names.begin(), names.end(), c.column) == names.end())
      throw std::logic_error("insert_sql: " + std::string(table) + " has no column " + std::string(c.column));
  std::string values;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) values += ", ";
    const auto it =
        std::find_if(computed.begin(), computed.end(), [&](const Computed& c) { return c.column == names[i]; });
    if (it != computed.end()) {
      values += it->expression;
    } else {  // appended in steps: g++ 12 warns falsely (-Wrestrict) on "?" + std::to_string(...)
      values += '?';
      values += std::to_string(i + 1);
    }
  }
  std::string sql(verb);
  sql.append(" INTO ").append(table).append(" (").append(select_list(names)).append(") VALUES (");
  sql.append(values).append(")");
  return sql;
}

}  // namespace mocapkf::db
