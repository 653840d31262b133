#include "eval/segment_errors.hpp"

namespace mocapkf::eval {

void SegmentErrors::record(int a, int b, const FrameError* interior) {
  if (b - a < 2) return;
  const auto [it, inserted] = offset_.try_emplace(key(a, b), errors_.size());
  if (inserted) errors_.insert(errors_.end(), interior, interior + (b - a - 1));
}

const FrameError* SegmentErrors::find(int a, int b) const {
  const auto it = offset_.find(key(a, b));
  return it == offset_.end() ? nullptr : errors_.data() + it->second;
}

}  // namespace mocapkf::eval
