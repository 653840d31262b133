// Replays every input the fuzzers ever found a fault with (tests/fuzz/crashers/<target>/),
// and the hand-made broken corpus (tests/data/bad/), through the fuzz targets' own bodies: each
// must end in a clean, documented failure or a result. Under --sanitize this is the same check
// the fuzzers make.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "support/test_support.hpp"

using namespace mocapkf;

namespace {

namespace fs = std::filesystem;
const fs::path kData = MOCAPKF_TEST_DATA;

int replay(const fs::path& folder, const std::function<void(std::string_view)>& body) {
  int n = 0;
  if (!fs::is_directory(folder)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    SCOPED_TRACE(e.path().string());
    body(mocapkf::testing::read_file(e.path()));
    ++n;
  }
  return n;
}

}  // namespace

TEST(FuzzCrashers, EveryRecordedInputFailsCleanly) {
  const motion::Skeleton skeleton = io::read_asf(kData / "cmu_asfamc/09-run.asf");
  const fs::path crashers = MOCAPKF_FUZZ_CRASHERS;
  int n = replay(crashers / "bvh", mocapkf::fuzz::bvh) + replay(crashers / "analysis", mocapkf::fuzz::analysis) +
          replay(crashers / "asf", mocapkf::fuzz::asf) +
          replay(crashers / "amc", [&](std::string_view t) { mocapkf::fuzz::amc(t, skeleton); });
  EXPECT_GE(n, 1);
}

TEST(FuzzCrashers, TheBrokenCorpusGoesThroughEveryTarget) {
  const motion::Skeleton skeleton = io::read_asf(kData / "cmu_asfamc/09-run.asf");
  const int n = replay(fs::path(MOCAPKF_ERROR_CORPUS), [&](std::string_view text) {
    mocapkf::fuzz::bvh(text);
    mocapkf::fuzz::asf(text);
    mocapkf::fuzz::amc(text, skeleton);
    mocapkf::fuzz::analysis(text);
  });
  EXPECT_GT(n, 20);
}
