#pragma once
// The project's compact, lossless encoding of integer signals (rows of `width` values, one row
// per sample): each value is predicted from the samples before it in its column, and the
// residuals are zigzag-coded and bit-packed in blocks of 16 (a 5-bit width, then that many bits
// per value, LSB first). The output is raw bytes: the index stores them as BLOBs, the site as
// base64 (site/playback.hpp; clip.js's MKF_UNPACK decodes Prediction::Linear).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mocapkf::analysis {

enum class Prediction {
  Linear,    // 2·x[t−1] − x[t−2]; x[t−1] for the second sample, 0 for the first: smooth motion
  Previous,  // x[t−1], 0 for the first: sparse samples, sorted lists (deltas)
};

// Throws std::invalid_argument when `values` are not whole rows or a residual needs > 31 bits.
std::string pack_values(std::span<const std::int64_t> values, std::size_t width, Prediction prediction);
// The inverse, for `count` values each within ±limit (limit < 2^31). Throws std::invalid_argument
// for bytes that are not such an encoding (too short, a block wider than the limit allows, a
// value out of range).
std::vector<std::int64_t> unpack_values(std::string_view bytes, std::size_t count, std::size_t width,
                                        Prediction prediction, std::int64_t limit);

// Quantised positions (int16), Linear prediction, minus `reference` when given (the original
// motion, so a reconstruction costs only its error's changes): about a third of int16 in practice.
std::string pack_positions(const std::vector<std::int16_t>& values, std::size_t width,
                           const std::vector<std::int16_t>* reference = nullptr);
std::vector<std::int16_t> unpack_positions(std::string_view bytes, std::size_t count, std::size_t width,
                                           const std::vector<std::int16_t>* reference = nullptr);

// A value in whole steps for int16 data: std::round's rule (the nearest integer, halves away
// from zero), clamped to ±32767; NaN is 0. Inline and without a libm call because playback
// quantises every joint coordinate of every rebuilt row: for |v| ≤ 32767, adding the largest
// double below 0.5 (with v's sign) and truncating gives std::round(v) bit for bit (the sum
// reaches the next integer exactly when v's fraction is ≥ 0.5; 0.5 itself would carry
// 0.49999999999999994 over). The sign by copysign, not a branch: x and z change sign often.
inline std::int16_t quantise_int16(double v) {
  if (!(v == v)) return 0;
  const double c = v < -32767.0 ? -32767.0 : v > 32767.0 ? 32767.0 : v;
  return static_cast<std::int16_t>(static_cast<int>(c + std::copysign(0.49999999999999994, c)));  // no branch
}

// A sorted (or any) list of non-negative ints, self-delimiting: its length as a LEB128 varint,
// then pack_values of the list with Previous prediction (so a sorted list costs its gaps).
std::string pack_int_list(const std::vector<int>& values);
// Throws std::invalid_argument for bytes that are not such an encoding.
std::vector<int> unpack_int_list(std::string_view bytes);

}  // namespace mocapkf::analysis
