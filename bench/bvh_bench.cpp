// Parser throughput on real CMU clips held in memory: bytes/s of MOTION text and frames/s.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "io/bvh.hpp"

namespace {

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void parse_clip(benchmark::State& state, const char* relative_path) {
  const std::string text = file_text(std::filesystem::path(MOCAPKF_TEST_DATA) / relative_path);
  const std::size_t motion = text.find("MOTION");
  if (text.empty() || motion == std::string::npos) {
    state.SkipWithError("fixture missing");
    return;
  }
  const auto motion_bytes = static_cast<std::int64_t>(text.size() - motion);
  int frames = 0;
  for (auto _ : state) {
    mocapkf::motion::Clip clip = mocapkf::io::parse_bvh(text, relative_path);
    frames = clip.frames();
    benchmark::DoNotOptimize(clip.values.data());
  }
  state.SetBytesProcessed(state.iterations() * motion_bytes);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames) * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
  state.counters["MOTION_MB"] = static_cast<double>(motion_bytes) / 1e6;
}

void write_clip(benchmark::State& state, const char* relative_path) {
  const mocapkf::motion::Clip clip = mocapkf::io::read_bvh(std::filesystem::path(MOCAPKF_TEST_DATA) / relative_path);
  std::int64_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    mocapkf::io::write_bvh(clip, out);
    bytes += static_cast<std::int64_t>(out.tellp());
  }
  state.SetBytesProcessed(bytes);
}

}  // namespace

BENCHMARK_CAPTURE(parse_clip, cmu_01_01, "cmu_mb/01_01.bvh")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parse_clip, cmu_05_06, "cmu_mb/05_06.bvh")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parse_clip, daz_09_06, "cmu_daz/09_06.bvh")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write_clip, cmu_01_01, "cmu_mb/01_01.bvh")->Unit(benchmark::kMillisecond);
