// One clip end to end, split where the issue draws its line: parsing the BVH text versus
// everything after it (FK, feature curve, the default methods amplitude + uniform, and their
// reconstruction and metrics). On tests/data/cmu_mb/01_01.bvh (2752 frames, 96 channels).
// Reported per frame, so the two are directly comparable.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "analysis/analyse.hpp"
#include "io/bvh.hpp"

using namespace mocapkf;

namespace {

const std::string& clip_text() {
  static const std::string text = [] {
    std::ifstream in(std::string(MOCAPKF_TEST_DATA) + "/cmu_mb/01_01.bvh", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}

void per_frame(benchmark::State& state, int frames) {
  state.counters["per_frame"] = benchmark::Counter(
      static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Parse(benchmark::State& state) {
  int frames = 0;
  for (auto _ : state) {
    const motion::Clip clip = io::parse_bvh(clip_text(), "01_01.bvh");
    frames = clip.frames();
    benchmark::DoNotOptimize(clip.values.data());
  }
  per_frame(state, frames);
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);

// Analysis with the given methods (0: the index default amplitude + uniform; 1: amplitude only).
void BM_Analyse(benchmark::State& state) {
  const motion::Clip clip = io::parse_bvh(clip_text(), "01_01.bvh");
  analysis::AnalysisOptions options;
  if (state.range(0) == 1) options.methods = {"amplitude"};
  for (auto _ : state) {
    const analysis::ClipAnalysis result = analysis::analyse_clip(clip, options);
    benchmark::DoNotOptimize(result.methods.data());
  }
  per_frame(state, clip.frames());
}
BENCHMARK(BM_Analyse)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
