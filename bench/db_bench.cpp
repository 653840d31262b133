// Speed of the index writer: db::IndexWriter::write of realistic clip records (CMU-like
// metadata, 2 methods of ~40 key frames each), committed every 256 records as the indexer does,
// into a fresh database in a temporary folder. Reports clip rows per second (items/s) and
// key-frame rows per second.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "../tests/support/db_fixtures.hpp"
#include "db/writer.hpp"

using namespace mocapkf;

namespace {

constexpr int kCommitEvery = 256;
constexpr int kKeyframes = 40;

// One clip of `frames` frames with amplitude and uniform results of ~40 key frames each.
analysis::ClipRecord realistic_record(int frames, int variant) {
  mocapkf::testing::ClipSpec spec;
  spec.frames = frames;
  spec.trial = "01_01";
  spec.description = "playground - forward jumps, turn around";
  spec.motion_type = "jump";
  spec.size = static_cast<std::int64_t>(frames) * 717;  // CMU's bytes per frame
  for (const char* method : {"amplitude", "uniform"}) {
    mocapkf::testing::MethodSpec m;
    m.method = method;
    const int k = kKeyframes + (variant % 5) - 2;  // 38–42
    for (int i = 0; i < k; ++i)
      m.keyframes.push_back(static_cast<int>(static_cast<long long>(i) * (frames - 1) / (k - 1)));
    m.ratio_pct = 100.0 * k / frames;
    m.paper_error = 1.5;
    m.pos_mean_pct = 0.8;
    m.pos_max_pct = 4.0;
    m.pos_mean_cm = 1.4;
    m.pos_max_cm = 7.0;
    spec.methods.push_back(m);
  }
  return mocapkf::testing::make_record(spec);
}

void BM_IndexWriterWrite(benchmark::State& state) {
  mocapkf::testing::TempDir dir("mocapkf_db_bench");
  db::IndexWriter writer(dir / "index.sqlite");
  writer.begin_run({{"methods", {"amplitude", "uniform"}}}, 1);
  std::vector<analysis::ClipRecord> templates;
  for (int v = 0; v < 16; ++v) templates.push_back(realistic_record(800 + 150 * v, v));  // 800–3050 frames
  std::int64_t written = 0, keyframe_rows = 0;
  for (auto _ : state) {
    analysis::ClipRecord& record = templates[static_cast<std::size_t>(written % 16)];
    const std::int64_t subject = 1 + written / 100;
    record.meta.path =
        std::to_string(subject) + "/" + std::to_string(subject) + "_" + std::to_string(written % 100) + ".bvh";
    writer.write(record);
    for (const auto& m : record.analysis->methods) keyframe_rows += static_cast<std::int64_t>(m.keyframes.size());
    if (++written % kCommitEvery == 0) writer.commit();
  }
  writer.commit();
  state.SetItemsProcessed(written);
  state.counters["keyframe_rows/s"] =
      benchmark::Counter(static_cast<double>(keyframe_rows), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IndexWriterWrite)->Unit(benchmark::kMicrosecond);

}  // namespace
