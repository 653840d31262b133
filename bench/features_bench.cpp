// Feature-curve stages and the four curve/pose selectors on one long clip, in time per frame.
// Uses tests/data/cmu_mb/01_01.bvh (2,751 frames once its inserted T-pose is left out, 31 joints
// + 7 end sites).
#include <benchmark/benchmark.h>

#include "features/curve.hpp"
#include "features/distances.hpp"
#include "features/lowess.hpp"
#include "features/pca.hpp"
#include "features/peaks.hpp"
#include "features/roles.hpp"
#include "keyframes/methods.hpp"
#include "motion/fk.hpp"
#include "support/analysed_clip.hpp"

using namespace mocapkf;

namespace {

const bench::AnalysedClip& fixture() {
  static const bench::AnalysedClip f(bench::cmu_01_01());
  return f;
}

void per_frame(benchmark::State& state) {
  state.counters["frames"] = fixture().clip.frames();
  state.counters["per_frame"] =
      benchmark::Counter(static_cast<double>(fixture().clip.frames()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Roles(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(features::bind_roles(fixture().clip.skeleton));
}
BENCHMARK(BM_Roles);

void BM_Distances(benchmark::State& state) {
  const auto binding = features::bind_roles(fixture().clip.skeleton);
  for (auto _ : state)
    benchmark::DoNotOptimize(features::joint_distances(fixture().positions, binding, fixture().height));
  per_frame(state);
}
BENCHMARK(BM_Distances);

void BM_Pca(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(features::first_principal_component(fixture().curve.distances));
  per_frame(state);
}
BENCHMARK(BM_Pca);

void BM_Lowess(benchmark::State& state) {
  const int span = features::lowess_span(fixture().clip.frames(), 0.05, 5);
  Eigen::VectorXd out;
  for (auto _ : state) {
    features::lowess(fixture().curve.projected, span, out);
    benchmark::DoNotOptimize(out.data());
  }
  per_frame(state);
  state.counters["span"] = span;
}
BENCHMARK(BM_Lowess);

void BM_Candidates(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(features::extrema_candidates(fixture().curve.smoothed));
  per_frame(state);
}
BENCHMARK(BM_Candidates);

void BM_WholeCurve(benchmark::State& state) {
  const bench::AnalysedClip& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(features::compute_curve(f.clip.skeleton, f.positions, f.height));
  per_frame(state);
}
BENCHMARK(BM_WholeCurve);

void BM_Selector(benchmark::State& state, const char* method, int k) {
  const bench::AnalysedClip& f = fixture();
  const keyframes::SelectionInput input = f.selection_input();
  keyframes::Params params;
  if (k > 0) params.k = k;
  std::size_t keys = 0;
  for (auto _ : state) {
    const auto frames = keyframes::select(method, input, params);
    keys = frames.size();
    benchmark::DoNotOptimize(frames.data());
  }
  per_frame(state);
  state.counters["k"] = static_cast<double>(keys);
}
BENCHMARK_CAPTURE(BM_Selector, amplitude, "amplitude", 0);
BENCHMARK_CAPTURE(BM_Selector, amplitude_k60, "amplitude", 60);
BENCHMARK_CAPTURE(BM_Selector, uniform_k60, "uniform", 60);
BENCHMARK_CAPTURE(BM_Selector, saliency_k60, "saliency", 60);
BENCHMARK_CAPTURE(BM_Selector, quaternion_k60, "quaternion", 60);

}  // namespace
