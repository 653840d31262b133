// Feature-curve stages and the four curve/pose selectors on one long clip, in time per frame.
// Uses tests/data/cmu_mb/01_01.bvh (2,751 frames once its inserted T-pose is left out, 31 joints
// + 7 end sites) when it can be read, else a synthetic 2,000-frame, 19-joint clip.
#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>

#include "analysis/analyse.hpp"
#include "features/curve.hpp"
#include "features/distances.hpp"
#include "features/lowess.hpp"
#include "features/pca.hpp"
#include "features/peaks.hpp"
#include "features/roles.hpp"
#include "io/bvh.hpp"
#include "keyframes/selector.hpp"
#include "motion/fk.hpp"

using namespace mocapkf;

namespace {

motion::Clip synthetic_clip(int frames) {
  motion::Clip clip;
  const char* names[] = {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot",
                         "Spine", "Spine1", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
                         "RightShoulder", "RightArm", "RightForeArm", "RightHand"};
  const int parents[] = {-1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 9, 8, 11, 12, 13, 8, 15, 16, 17};
  using CK = motion::ChannelKind;
  for (int j = 0; j < 19; ++j) {
    motion::Joint joint;
    joint.name = names[j];
    joint.parent = parents[j];
    joint.offset = {j % 3 == 0 ? 5.0 : -3.0, j < 7 ? -20.0 : 12.0, 1.0};
    if (j == 0) joint.channels = {CK::Xposition, CK::Yposition, CK::Zposition};
    joint.channels.insert(joint.channels.end(), {CK::Zrotation, CK::Xrotation, CK::Yrotation});
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (motion::is_rotation(joint.channels[c])) joint.rotation_order.push_back(static_cast<std::uint8_t>(c));
    clip.skeleton.joints.push_back(joint);
  }
  clip.skeleton.assign_channel_columns();
  clip.values.resize(frames, clip.skeleton.channel_count());
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < clip.values.cols(); ++c)
      clip.values(t, c) = 30.0 * std::sin(0.01 * t * (1 + c % 7) + c) + (c == 1 ? 90.0 : 0.0);
  return clip;
}

struct Fixture {
  motion::Clip clip;
  motion::ClipPositions positions;
  double height = 0;
  features::FeatureCurve curve;
  Fixture() {
    try {
      int first = 0;
      clip = analysis::analysed_frames(io::read_bvh(MOCAPKF_TEST_DATA "/cmu_mb/01_01.bvh"), false, first);
    } catch (const std::exception&) {
      clip = synthetic_clip(2000);
    }
    positions = motion::forward_kinematics(clip);
    height = motion::skeleton_height(clip.skeleton);
    if (!(height > 0)) height = 1.0;
    curve = features::compute_curve(clip.skeleton, positions, height);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void per_frame(benchmark::State& state) {
  state.counters["frames"] = fixture().clip.frames();
  state.counters["per_frame"] = benchmark::Counter(static_cast<double>(fixture().clip.frames()),
                                                   benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Roles(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(features::bind_roles(fixture().clip.skeleton));
}
BENCHMARK(BM_Roles);

void BM_Distances(benchmark::State& state) {
  const auto binding = features::bind_roles(fixture().clip.skeleton);
  for (auto _ : state) benchmark::DoNotOptimize(features::joint_distances(fixture().positions, binding, fixture().height));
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
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(features::compute_curve(f.clip.skeleton, f.positions, f.height));
  per_frame(state);
}
BENCHMARK(BM_WholeCurve);

void BM_Selector(benchmark::State& state, const char* method, int k) {
  const Fixture& f = fixture();
  const keyframes::SelectionInput input{f.clip, f.positions, f.curve, f.height};
  keyframes::SelectorParams params;
  if (k > 0) params.k = k;
  const auto selector = keyframes::make_selector(method);
  std::size_t keys = 0;
  for (auto _ : state) {
    const auto frames = selector->select(input, params);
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

BENCHMARK_MAIN();
