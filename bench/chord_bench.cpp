// The 'chord' selector (uniform keys refined on the joint-position chords) beside 'optimal' at the
// same K, on tests/data/cmu_mb/01_01.bvh (2,751 frames once its inserted T-pose is left out, 38
// joints and end sites = 114 coordinates), in time per clip frame. Counter "sweeps": sweeps run.
#include <benchmark/benchmark.h>

#include "keyframes/chord.hpp"
#include "keyframes/frame_sets.hpp"
#include "keyframes/methods.hpp"
#include "support/analysed_clip.hpp"

using namespace mocapkf;

namespace {

const bench::AnalysedClip& fixture() {
  static const bench::AnalysedClip f(bench::cmu_01_01());
  return f;
}

void run_selector(benchmark::State& state, const char* method) {
  const bench::AnalysedClip& f = fixture();
  keyframes::Params params;
  params.k = static_cast<int>(state.range(0));
  const keyframes::SelectionInput input = f.selection_input();
  for (auto _ : state) benchmark::DoNotOptimize(keyframes::select(method, input, params));
  state.SetItemsProcessed(state.iterations() * f.clip.frames());  // items/s = frames/s
}

void BM_Chord(benchmark::State& state) {
  run_selector(state, "chord");
  const bench::AnalysedClip& f = fixture();
  std::vector<int> keys = keyframes::uniform_frames(f.clip.frames(), static_cast<int>(state.range(0)));
  state.counters["sweeps"] =
      keyframes::chord::refine(f.positions, keys, keyframes::Params{}.of<keyframes::Chord>().max_sweeps);
}
void BM_Optimal(benchmark::State& state) { run_selector(state, "optimal"); }

}  // namespace

BENCHMARK(BM_Chord)->Arg(67)->Arg(110)->Arg(275)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Optimal)->Arg(67)->Unit(benchmark::kMillisecond);
