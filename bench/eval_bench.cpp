// Speed of reconstruction, metrics and the optimal/budget selectors on the real CMU 01_01 clip
// (tests/data/cmu_mb/01_01.bvh: 2751 frames after its inserted T-pose, 31 joints, 96 channels,
// 120 fps), and on a hand-made CMU-like clip of 2400 frames. Reported per clip frame.
#include <benchmark/benchmark.h>

#include "../tests/support/eval_clips.hpp"
#include "eval/metrics.hpp"
#include "eval/reconstruct.hpp"
#include "keyframes/frame_sets.hpp"
#include "keyframes/methods.hpp"
#include "motion/fk.hpp"
#include "support/analysed_clip.hpp"

using namespace mocapkf;

namespace {

// range(1) of every benchmark: 0 = the real clip, 1 = the hand-made one.
const bench::AnalysedClip& fixture(const benchmark::State& state) {
  static const bench::AnalysedClip real(bench::cmu_01_01());
  static const bench::AnalysedClip synthetic(mocapkf::testing::cmu_like_clip(2400, 7));
  return state.range(1) == 0 ? real : synthetic;
}

void per_frame(benchmark::State& state, int frames) {
  // Seconds of CPU per clip frame (printed with an SI prefix: "3.5u" is 3.5 µs per frame).
  state.counters["per_frame"] = benchmark::Counter(static_cast<double>(state.iterations()) * frames,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ForwardKinematics(benchmark::State& state) {
  const bench::AnalysedClip& f = fixture(state);
  const int frames = f.clip.frames();
  motion::ForwardKinematics fk(f.clip.skeleton);
  motion::ClipPositions p;
  for (auto _ : state) {
    fk.clip(f.clip.values, p);
    benchmark::DoNotOptimize(p.data());
  }
  per_frame(state, frames);
}

void BM_Reconstruct(benchmark::State& state) {
  const bench::AnalysedClip& f = fixture(state);
  const int frames = f.clip.frames();
  const auto interp = static_cast<eval::Interpolation>(state.range(0));
  const std::vector<int> keys = keyframes::uniform_frames(frames, frames / 25);  // 4% of the frames
  for (auto _ : state) benchmark::DoNotOptimize(eval::reconstruct(f.clip, keys, interp).data());
  per_frame(state, frames);
  state.SetLabel(std::string(eval::to_string(interp)));
}

void BM_Measure(benchmark::State& state) {
  const bench::AnalysedClip& f = fixture(state);
  const int frames = f.clip.frames();
  const auto interp = static_cast<eval::Interpolation>(state.range(0));
  const std::vector<int> keys = keyframes::uniform_frames(frames, frames / 25);
  for (auto _ : state) benchmark::DoNotOptimize(eval::measure(f.clip, f.positions, keys, interp, f.height));
  per_frame(state, frames);
  state.SetLabel(std::string(eval::to_string(interp)));
}

void BM_Optimal(benchmark::State& state) {
  const bench::AnalysedClip& f = fixture(state);
  const int frames = f.clip.frames();
  keyframes::Params params;
  params.k = static_cast<int>(state.range(0));
  const keyframes::SelectionInput input = f.selection_input();
  for (auto _ : state) benchmark::DoNotOptimize(keyframes::select("optimal", input, params));
  per_frame(state, frames);
}

void BM_Budget(benchmark::State& state) {
  const bench::AnalysedClip& f = fixture(state);
  const int frames = f.clip.frames();
  keyframes::Params params;
  params.of<keyframes::Budget>().budget = static_cast<double>(state.range(0)) / 10.0;
  const keyframes::SelectionInput input = f.selection_input();
  std::size_t keys = 0;
  for (auto _ : state) {
    const auto k = keyframes::select("budget", input, params);
    keys = k.size();
    benchmark::DoNotOptimize(k.data());
  }
  per_frame(state, frames);
  state.counters["keys"] = static_cast<double>(keys);
}

}  // namespace

// Args: {parameter, clip}; clip 0 = real 01_01, 1 = hand-made.
BENCHMARK(BM_ForwardKinematics)->Args({0, 0})->Args({0, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reconstruct)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Measure)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Optimal)->ArgsProduct({{28, 110, 275}, {0}})->Args({96, 1})->Unit(benchmark::kMillisecond);
// Budget: tolerance in tenths of the clip's unit (% of height for the BVH, cm for the hand-made).
BENCHMARK(BM_Budget)->ArgsProduct({{2, 5, 10}, {0}})->Args({10, 1})->Unit(benchmark::kMillisecond);
