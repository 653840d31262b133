#include "db/method_order.hpp"

#include <algorithm>

#include "keyframes/methods.hpp"

namespace mocapkf::db {
namespace {

template <class Row>
bool before(const Row& a, const Row& b) {
  return keyframes::method_rank(a.method) < keyframes::method_rank(b.method);
}

template <class Row>
void order_by_method(std::vector<Row>& rows) {
  std::stable_sort(rows.begin(), rows.end(), before<Row>);
}

}  // namespace

void order_methods(Summary& summary) {
  std::stable_sort(summary.by_type.begin(), summary.by_type.end(), [](const SummaryRow& a, const SummaryRow& b) {
    if (a.motion_type != b.motion_type) return a.motion_type < b.motion_type;
    return before(a, b);
  });
  order_by_method(summary.all_types);
}

void order_methods(std::vector<ClipRow>& clips) {
  for (ClipRow& c : clips) order_by_method(c.methods);
}

void order_methods(ClipDetail& detail) { order_by_method(detail.clip.methods); }

}  // namespace mocapkf::db
