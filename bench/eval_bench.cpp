// Speed of reconstruction, metrics and the optimal/budget selectors on a CMU-like clip
// (31 joints, 96 channels, 120 fps). Reported per analysed frame: µs/frame = time / T.
#include <benchmark/benchmark.h>

#include "../tests/eval_clips.hpp"
#include "eval/metrics.hpp"
#include "eval/reconstruct.hpp"
#include "keyframes/selector.hpp"
#include "motion/fk.hpp"

using namespace mocapkf;

namespace {

constexpr int kFrames = 2400;  // 20 s at 120 fps

struct Fixture {
  motion::Clip clip = evalclips::cmu_like_clip(kFrames, 7);
  motion::ClipPositions positions = motion::forward_kinematics(clip);
  features::FeatureCurve curve;
  double height = motion::skeleton_height(clip.skeleton);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

std::vector<int> uniform_keys(int frames, int k) {
  std::vector<int> keys;
  for (int i = 0; i < k; ++i) keys.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (k - 1))));
  return keys;
}

void per_frame(benchmark::State& state) {
  // Seconds of CPU per clip frame (printed with an SI prefix: "3.5u" is 3.5 µs per frame).
  state.counters["per_frame"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Fixture& f = fixture();
  motion::ForwardKinematics fk(f.clip.skeleton);
  motion::ClipPositions p;
  for (auto _ : state) {
    fk.clip(f.clip.values, p);
    benchmark::DoNotOptimize(p.data());
  }
  per_frame(state);
}

void BM_Reconstruct(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto interp = static_cast<eval::Interpolation>(state.range(0));
  const std::vector<int> keys = uniform_keys(kFrames, kFrames / 25);  // 4% of the frames
  for (auto _ : state) benchmark::DoNotOptimize(eval::reconstruct(f.clip, keys, interp).data());
  per_frame(state);
  state.SetLabel(std::string(eval::to_string(interp)));
}

void BM_Measure(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto interp = static_cast<eval::Interpolation>(state.range(0));
  const std::vector<int> keys = uniform_keys(kFrames, kFrames / 25);
  for (auto _ : state) benchmark::DoNotOptimize(eval::measure(f.clip, f.positions, keys, interp, f.height));
  per_frame(state);
  state.SetLabel(std::string(eval::to_string(interp)));
}

void BM_Optimal(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto selector = keyframes::make_selector("optimal");
  keyframes::SelectorParams params;
  params.k = static_cast<int>(state.range(0));
  const keyframes::SelectionInput input{f.clip, f.positions, f.curve, f.height};
  for (auto _ : state) benchmark::DoNotOptimize(selector->select(input, params));
  per_frame(state);
}

void BM_Budget(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto selector = keyframes::make_selector("budget");
  keyframes::SelectorParams params;
  params.budget = static_cast<double>(state.range(0)) / 10.0;  // cm
  const keyframes::SelectionInput input{f.clip, f.positions, f.curve, f.height};
  std::size_t keys = 0;
  for (auto _ : state) {
    const auto k = selector->select(input, params);
    keys = k.size();
    benchmark::DoNotOptimize(k.data());
  }
  per_frame(state);
  state.counters["keys"] = static_cast<double>(keys);
}

}  // namespace

BENCHMARK(BM_ForwardKinematics)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reconstruct)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Measure)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Optimal)->Arg(24)->Arg(96)->Arg(240)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Budget)->Arg(5)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
