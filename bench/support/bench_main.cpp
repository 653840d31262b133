// The main of every micro-benchmark: Google Benchmark's, after the same malloc settings as the
// mocapkf executable, so that buffers are reused the way they are in a real run.
#include <benchmark/benchmark.h>

#include "analysis/heap.hpp"

int main(int argc, char** argv) {
  mocapkf::analysis::keep_clip_buffers_in_heap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
