#include "batch/synth_library.hpp"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "io/bvh.hpp"
#include "synth/synth.hpp"

namespace mocapkf::batch {

std::vector<std::string> synthetic_trial_names(int n, const std::vector<std::string>& known) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(std::max(0, n)));
  for (const auto& k : known) {
    if (static_cast<int>(names.size()) >= n) break;
    names.push_back(k);
  }
  // Past the known trials: subjects from 200 up (beyond CMU's 144), 30 trials each.
  for (int i = 0; static_cast<int>(names.size()) < n; ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%03d_%02d", 200 + i / 30, 1 + i % 30);
    names.emplace_back(buffer);
  }
  return names;
}

SynthSummary write_synthetic_library(const std::filesystem::path& out, const std::vector<motion::Clip>& sources,
                                     const std::vector<std::string>& names, const SynthOptions& options,
                                     const std::function<void(int, int)>& progress) {
  if (static_cast<int>(names.size()) < options.clips) throw std::invalid_argument("write_synthetic_library: too few names");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<synth::ClipRecipe> plan = synth::plan_library(options.clips, options.frames_total, options.seed);
  std::filesystem::create_directories(out);

  std::mutex mutex;  // guards the summary and serialises progress calls
  SynthSummary summary;
  const int threads = options.threads > 0 ? options.threads : oneapi::tbb::info::default_concurrency();
  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    oneapi::tbb::parallel_for(0, options.clips, [&](int i) {
      const std::string& name = names[static_cast<std::size_t>(i)];
      const std::string subject = name.substr(0, name.find('_'));
      const std::filesystem::path dir = out / subject;
      std::filesystem::create_directories(dir);
      const motion::Clip clip = synth::synthesize_clip(sources, plan[static_cast<std::size_t>(i)], options.insert_tpose);
      const std::filesystem::path file = dir / (name + ".bvh");
      io::BvhWriteOptions write;
      write.decimals = options.decimals;
      io::write_bvh_file(clip, file, write);
      const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(file));
      std::lock_guard lock(mutex);
      ++summary.clips;
      summary.frames += clip.frames();
      summary.bytes += bytes;
      if (progress) progress(summary.clips, options.clips);
    });
  });
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace mocapkf::batch
