#include "analysis/pack.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace mocapkf::analysis {

namespace {

constexpr std::size_t kPackBlock = 16;

// Value i's prediction from the samples before it in the same column.
std::int64_t predicted(const std::int64_t* x, std::size_t i, std::size_t width, Prediction prediction) {
  if (i < width) return 0;
  if (prediction == Prediction::Previous || i < 2 * width) return x[i - width];
  return 2 * x[i - width] - x[i - 2 * width];
}

}  // namespace

std::string pack_values(std::span<const std::int64_t> x, std::size_t width, Prediction prediction) {
  if (width == 0 || x.size() % width != 0) throw std::invalid_argument("pack_values: values are not whole rows");
  std::string bytes;
  bytes.reserve(x.size());
  std::uint64_t buffer = 0;
  int filled = 0;
  auto put = [&](std::uint64_t v, int bits) {
    buffer |= v << filled;
    filled += bits;
    while (filled >= 8) bytes.push_back(static_cast<char>(buffer & 0xff)), buffer >>= 8, filled -= 8;
  };
  std::uint64_t zig[kPackBlock];
  for (std::size_t start = 0; start < x.size(); start += kPackBlock) {
    const std::size_t n = std::min(kPackBlock, x.size() - start);
    std::uint64_t any = 0;  // the widest value's bits: the width of their OR
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t r = x[start + k] - predicted(x.data(), start + k, width, prediction);
      zig[k] = (static_cast<std::uint64_t>(r) << 1) ^ static_cast<std::uint64_t>(r >> 63);
      any |= zig[k];
    }
    const int bits = std::bit_width(any);
    if (bits > 31) throw std::invalid_argument("pack_values: a residual wider than 31 bits");
    put(static_cast<std::uint64_t>(bits), 5);
    for (std::size_t k = 0; k < n; ++k) put(zig[k], bits);
  }
  if (filled > 0) bytes.push_back(static_cast<char>(buffer & 0xff));
  return bytes;
}

std::vector<std::int64_t> unpack_values(std::string_view bytes, std::size_t count, std::size_t width,
                                        Prediction prediction, std::int64_t limit) {
  if (width == 0 || count % width != 0) throw std::invalid_argument("unpack_values: count is not whole rows");
  std::size_t at = 0;
  std::uint64_t buffer = 0;
  int filled = 0;
  auto get = [&](int bits) {
    while (filled < bits) {
      if (at >= bytes.size()) throw std::invalid_argument("unpack_values: the bytes end early");
      buffer |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at++])) << filled;
      filled += 8;
    }
    const auto v = buffer & ((std::uint64_t{1} << bits) - 1);
    buffer >>= bits;
    filled -= bits;
    return v;
  };
  // A residual is at most 2·limit + 2·limit away from a Linear prediction: the widest block
  // an encoding of such values has.
  const int max_bits = std::bit_width(static_cast<std::uint64_t>(8 * limit + 1));
  // Every value checked: crafted bytes cannot overflow the predictions.
  std::vector<std::int64_t> x(count);
  for (std::size_t start = 0; start < count; start += kPackBlock) {
    const int bits = static_cast<int>(get(5));
    if (bits > max_bits) throw std::invalid_argument("unpack_values: a block wider than its values allow");
    for (std::size_t k = start; k < std::min(count, start + kPackBlock); ++k) {
      const std::uint64_t z = get(bits);
      const std::int64_t r = static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
      x[k] = r + predicted(x.data(), k, width, prediction);
      if (x[k] < -limit || x[k] > limit) throw std::invalid_argument("unpack_values: a value out of range");
    }
  }
  return x;
}

std::string pack_positions(const std::vector<std::int16_t>& values, std::size_t width,
                           const std::vector<std::int16_t>* reference) {
  if (width == 0 || values.size() % width != 0 || (reference && reference->size() != values.size()))
    throw std::invalid_argument("pack_positions: values are not whole rows of the reference's size");
  std::vector<std::int64_t> x(values.begin(), values.end());
  if (reference)
    for (std::size_t i = 0; i < x.size(); ++i) x[i] -= (*reference)[i];
  return pack_values(x, width, Prediction::Linear);
}

std::vector<std::int16_t> unpack_positions(std::string_view bytes, std::size_t count, std::size_t width,
                                           const std::vector<std::int16_t>* reference) {
  if (width == 0 || count % width != 0 || (reference && reference->size() != count))
    throw std::invalid_argument("unpack_positions: count is not whole rows of the reference's size");
  // Differences of two int16 lie within ±65535.
  const std::vector<std::int64_t> x = unpack_values(bytes, count, width, Prediction::Linear, 65535);
  std::vector<std::int16_t> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t v = x[i] + (reference ? (*reference)[i] : 0);
    if (v < -32768 || v > 32767) throw std::invalid_argument("unpack_positions: a value outside int16");
    out[i] = static_cast<std::int16_t>(v);
  }
  return out;
}

std::string pack_int_list(const std::vector<int>& values) {
  std::string bytes;
  for (std::uint64_t n = values.size();; n >>= 7) {
    bytes.push_back(static_cast<char>((n & 0x7f) | (n >= 0x80 ? 0x80 : 0)));
    if (n < 0x80) break;
  }
  const std::vector<std::int64_t> x(values.begin(), values.end());
  return bytes + pack_values(x, 1, Prediction::Previous);
}

std::vector<int> unpack_int_list(std::string_view bytes) {
  std::uint64_t count = 0;
  std::size_t at = 0;
  for (int shift = 0;; shift += 7) {
    if (at >= bytes.size() || shift > 28) throw std::invalid_argument("int list: bad length");
    const auto b = static_cast<unsigned char>(bytes[at++]);
    count |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    if ((b & 0x80) == 0) break;
  }
  // Each value costs at least 5 bits / 16 (its block's width): a length the bytes cannot hold is bad.
  if (count > 8 * 16 * bytes.size()) throw std::invalid_argument("int list: longer than its bytes");
  const std::vector<std::int64_t> x =
      unpack_values(bytes.substr(at), static_cast<std::size_t>(count), 1, Prediction::Previous, 0x3fffffff);
  return std::vector<int>(x.begin(), x.end());
}

}  // namespace mocapkf::analysis
