// libFuzzer target: mocapkf::fuzz::amc (tests/fuzz/fuzz_support.hpp) against CMU subject 09's
// skeleton.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const mocapkf::motion::Skeleton skeleton = mocapkf::io::read_asf(MOCAPKF_FUZZ_SKELETON);
  mocapkf::fuzz::amc(std::string_view(reinterpret_cast<const char*>(data), size), skeleton);
  return 0;
}
