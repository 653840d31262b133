#pragma once
// Rows of the index in the method table's order (keyframes/methods.hpp), as every output shows
// them: the CLI's tables and the site's. The index itself returns them by method name.
#include <vector>

#include "db/queries.hpp"

namespace mocapkf::db {

// by_type stays grouped by motion type; within a type, and in all_types, table order.
void order_methods(Summary& summary);
void order_methods(std::vector<ClipRow>& clips);
void order_methods(ClipDetail& detail);

}  // namespace mocapkf::db
