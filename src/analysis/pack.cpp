#include "analysis/pack.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace mocapkf::analysis {

namespace {

constexpr std::size_t kPackBlock = 16;

// Bits appended LSB first into bytes reserved beforehand (at least 8 beyond the last bit):
// the buffer's 8 bytes are stored after every value and the whole bytes stepped over, which
// has no branch to mispredict (a value's width varies from block to block).
class BitWriter {
 public:
  explicit BitWriter(char* out) : out_(out) {}
  void put(std::uint64_t v, int bits) {  // v < 2^bits, bits ≤ 32
    buffer_ |= v << filled_;
    filled_ += bits;
    if constexpr (std::endian::native == std::endian::little)
      std::memcpy(out_, &buffer_, sizeof buffer_);
    else
      for (int b = 0; b < 8; ++b) out_[b] = static_cast<char>((buffer_ >> (8 * b)) & 0xff);
    const int bytes = filled_ >> 3;  // at most 4: filled_ ≤ 7 + 32
    out_ += bytes;
    buffer_ >>= 8 * bytes;
    filled_ &= 7;
  }
  // The end of the bits (their last byte, when partial, is already stored).
  char* finish() const { return out_ + (filled_ > 0 ? 1 : 0); }

 private:
  char* out_;
  std::uint64_t buffer_ = 0;
  int filled_ = 0;  // < 8 between calls
};

std::uint64_t zigzag(std::int64_t r) {
  return (static_cast<std::uint64_t>(r) << 1) ^ static_cast<std::uint64_t>(r >> 63);
}

// The blocks of `zig` (zigzag residuals): per 16 values a 5-bit width, then each in that width.
// `max_bits` bounds the residuals' width, so the output's size is known beforehand.
template <class Zig>
std::string pack_zigzags(const Zig* zig, std::size_t n, int max_bits) {
  std::string bytes((n * static_cast<std::size_t>(max_bits) + (n / kPackBlock + 1) * 5) / 8 + 8, '\0');
  BitWriter out(bytes.data());
  for (std::size_t start = 0; start < n; start += kPackBlock) {
    const std::size_t m = std::min(kPackBlock, n - start);
    std::uint64_t any = 0;  // the widest value's bits: the width of their OR
    for (std::size_t k = 0; k < m; ++k) any |= zig[start + k];
    const int bits = std::bit_width(any);
    if (bits > 31) throw std::invalid_argument("pack_values: a residual wider than 31 bits");
    out.put(static_cast<std::uint64_t>(bits), 5);
    for (std::size_t k = 0; k < m; ++k) out.put(zig[start + k], bits);
  }
  bytes.resize(static_cast<std::size_t>(out.finish() - bytes.data()));
  return bytes;
}

// Value i's prediction from the samples before it in the same column.
std::int64_t predicted(const std::int64_t* x, std::size_t i, std::size_t width, Prediction prediction) {
  if (i < width) return 0;
  if (prediction == Prediction::Previous || i < 2 * width) return x[i - width];
  return 2 * x[i - width] - x[i - 2 * width];
}

}  // namespace

std::string pack_values(std::span<const std::int64_t> x, std::size_t width, Prediction prediction) {
  if (width == 0 || x.size() % width != 0) throw std::invalid_argument("pack_values: values are not whole rows");
  std::vector<std::uint64_t> zig(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::uint64_t z = zigzag(x[i] - predicted(x.data(), i, width, prediction));
    // Wider than 31 bits: keep it so that pack_zigzags refuses it (its block's width says so).
    zig[i] = z >> 32 ? std::uint64_t{1} << 32 : z;
  }
  return pack_zigzags(zig.data(), zig.size(), 33);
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
  // pack_values(values − reference, Linear) without its int64 copies and per-value branches: the
  // differences lie within ±65535, so a Linear residual within ±4·65535 and its zigzag in 19 bits.
  const std::size_t n = values.size();
  // The residuals straight from the values (no copy of the differences), into a buffer that is
  // written before it is read (not zeroed first).
  const std::unique_ptr<std::uint32_t[]> zig(new std::uint32_t[n]);
  auto residuals = [&](auto x) {
    auto put = [&](std::size_t i, std::int32_t r) {
      zig[i] = (static_cast<std::uint32_t>(r) << 1) ^ static_cast<std::uint32_t>(r >> 31);
    };
    const std::size_t first = std::min(n, width), second = std::min(n, 2 * width);
    for (std::size_t i = 0; i < first; ++i) put(i, x(i));
    for (std::size_t i = first; i < second; ++i) put(i, x(i) - x(i - width));
    for (std::size_t i = second; i < n; ++i) put(i, x(i) - 2 * x(i - width) + x(i - 2 * width));
  };
  const std::int16_t* v = values.data();
  if (reference) {
    const std::int16_t* r = reference->data();
    residuals([v, r](std::size_t i) { return std::int32_t{v[i]} - r[i]; });
  } else {
    residuals([v](std::size_t i) { return std::int32_t{v[i]}; });
  }
  return pack_zigzags(zig.get(), n, 19);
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
