// libFuzzer target: mocapkf::fuzz::asf (tests/fuzz/fuzz_support.hpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mocapkf::fuzz::asf(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
