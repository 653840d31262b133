#pragma once
// Per-frame joint-position errors of rebuilt segments, remembered for one clip and one
// interpolation. A segment [a, b] rebuilt from its two ends alone gives frames a+1 … b−1 the same
// values whatever other keys a set has, so their errors are the same too: the budget checker
// computes them while it verifies a segment, and measure() reuses them for every segment of a
// key set that was verified, instead of running FK of those frames a second time.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "eval/position_error.hpp"
#include "eval/reconstruct.hpp"

namespace mocapkf::eval {

class SegmentErrors {
 public:
  explicit SegmentErrors(Interpolation interpolation) : interpolation_(interpolation) {}

  Interpolation interpolation() const { return interpolation_; }

  // The errors of frames a+1 … b−1 (b − a − 1 of them, in time order). A segment recorded twice
  // keeps its first record (the two are the same).
  void record(int a, int b, const FrameError* interior);
  // Frames a+1 … b−1's errors, or nullptr when [a, b] was not recorded.
  const FrameError* find(int a, int b) const;

  std::size_t segments() const { return offset_.size(); }

 private:
  static std::uint64_t key(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  Interpolation interpolation_;
  std::unordered_map<std::uint64_t, std::size_t> offset_;  // segment → its first entry in errors_
  std::vector<FrameError> errors_;
};

}  // namespace mocapkf::eval
