// The number parser's fast path must agree with std::from_chars bit for bit.
#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <random>
#include <string>

#include "io/text_scanner.hpp"

using mocapkf::io::parse_finite_number;

namespace {

// Parses `text` both ways; true when both accept it with the same bits and the same end.
void expect_same(const std::string& text) {
  const char* p = text.data();
  const char* end = text.data() + text.size();
  double fast = 0;
  const bool ok = parse_finite_number(p, end, fast);
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  double reference = 0;
  const auto [next, ec] = std::from_chars(first, end, reference);
  const bool reference_ok = ec == std::errc() && (next == end || *next == ' ');
  ASSERT_EQ(ok, reference_ok) << text;
  if (!ok) return;
  EXPECT_EQ(std::memcmp(&fast, &reference, sizeof fast), 0) << text << ": " << fast << " vs " << reference;
  EXPECT_EQ(p, next) << text;
}

}  // namespace

TEST(NumberParser, PlainDecimalsMatchFromCharsBitForBit) {
  for (const char* t : {"0",
                        "-0",
                        "-0.0",
                        "0.0083333",
                        ".0083333",
                        "5.",
                        "+5.25",
                        "-17",
                        "9.3722",
                        "123456789012345",
                        "1234567890.12345",
                        "0.1",
                        "0.3",
                        "2.675",
                        "-179.99999",
                        "1e3",
                        "-2.5E-1",
                        "1234567890123456",
                        "0.12345678901234567",
                        "7 ",
                        "3.14 rest"})
    expect_same(t);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> int_digits(0, 9), frac_digits(0, 9), digit(0, 9), sign(0, 2);
  for (int n = 0; n < 200000; ++n) {
    std::string t = sign(rng) == 0 ? "-" : "";
    const int a = int_digits(rng), b = frac_digits(rng);
    for (int i = 0; i < a; ++i) t += static_cast<char>('0' + digit(rng));
    if (b > 0 || a == 0) {
      t += '.';
      for (int i = 0; i < std::max(b, 1); ++i) t += static_cast<char>('0' + digit(rng));
    }
    expect_same(t);
    if (HasFailure()) return;
  }
}

TEST(NumberParser, RejectsWhatIsNotAFiniteNumber) {
  for (const char* t :
       {"nan", "inf", "-inf", "infinity", ".", "-", "+", "1.5abc", "1,5", "0x10", "--1", "1e999", "abc"}) {
    const char* p = t;
    double v = 0;
    EXPECT_FALSE(parse_finite_number(p, t + std::strlen(t), v)) << t;
    EXPECT_EQ(p, t) << t;
  }
}
