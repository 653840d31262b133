// 'nearopt' beside 'optimal' at the same K, in time per clip frame, on the real CMU 01_01
// (2,751 frames, 96 channels; arg 1 = 0) and a hand-made CMU-like clip of 10,000 frames (arg 1 =
// 1). K: 67 is amplitude's own K on 01_01; the others are 1 %, 2.4 % and 10 % of the frames.
#include <benchmark/benchmark.h>

#include "../tests/support/eval_clips.hpp"
#include "keyframes/methods.hpp"
#include "support/analysed_clip.hpp"

using namespace mocapkf;

namespace {

const bench::AnalysedClip& fixture(int which) {
  static const bench::AnalysedClip real(bench::cmu_01_01());
  static const bench::AnalysedClip synthetic(mocapkf::testing::cmu_like_clip(10000, 11));
  return which == 0 ? real : synthetic;
}

void run_selector(benchmark::State& state, const char* method, bool position_cost) {
  const bench::AnalysedClip& f = fixture(static_cast<int>(state.range(1)));
  keyframes::Params params;
  params.k = static_cast<int>(state.range(0));
  params.of<keyframes::Nearopt>().position_cost = position_cost;
  const keyframes::SelectionInput input = f.selection_input();
  for (auto _ : state) benchmark::DoNotOptimize(keyframes::select(method, input, params));
  state.SetItemsProcessed(state.iterations() * f.clip.frames());  // items/s = frames/s
}

void BM_Nearopt(benchmark::State& state) { run_selector(state, "nearopt", false); }
void BM_NearoptPosition(benchmark::State& state) { run_selector(state, "nearopt", true); }
void BM_Optimal(benchmark::State& state) { run_selector(state, "optimal", false); }

}  // namespace

BENCHMARK(BM_Nearopt)
    ->Args({28, 0})
    ->Args({67, 0})
    ->Args({275, 0})
    ->Args({100, 1})
    ->Args({240, 1})
    ->Args({1000, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearoptPosition)->Args({67, 0})->Args({240, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Optimal)->Args({67, 0})->Args({240, 1})->Unit(benchmark::kMillisecond);
