// mocapkf synth --out DIR --clips N: a CMU-like synthetic library for throughput tests.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

#include <nlohmann/json.hpp>

#include "analysis/analyse.hpp"
#include "batch/synth_library.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "io/load.hpp"

namespace mocapkf::cli {

namespace fs = std::filesystem;

namespace {

struct SynthArgs {
  std::string out;
  std::string from = std::string(MOCAPKF_SOURCE_DIR) + "/tests/data/cmu_mb";
  batch::SynthOptions options;
  bool json = false;
};

// The source clips: every .bvh under `from` sharing the most common skeleton (by channel count
// and joint names), inserted T-poses removed.
std::vector<motion::Clip> load_sources(const fs::path& from) {
  std::map<std::string, std::vector<motion::Clip>> by_skeleton;
  for (const auto& entry : fs::recursive_directory_iterator(from)) {
    if (!entry.is_regular_file() || io::format_of(entry.path()) != motion::Format::Bvh) continue;
    motion::Clip clip = io::load_clip(entry.path());
    int first = 0;
    clip = analysis::analysed_frames(clip, false, first);
    if (clip.frames() < 30) continue;  // rest poses and stubs make no motion
    std::string key = std::to_string(clip.channels());
    for (const auto& j : clip.skeleton.joints) key += ' ' + j.name;
    by_skeleton[key].push_back(std::move(clip));
  }
  std::vector<motion::Clip> best;
  for (auto& [key, clips] : by_skeleton)
    if (clips.size() > best.size()) best = std::move(clips);
  if (best.empty()) throw std::runtime_error(from.string() + ": no BVH clip of 30+ frames to synthesise from");
  return best;
}

}  // namespace

void add_synth_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SynthArgs>();
  auto* cmd = app.add_subcommand("synth", "Write a synthetic CMU-like library (BVH) made from real clips, for benchmarks");
  cmd->add_option("--out,-o", args->out, "Folder to write (subject folders NN/NN_MM.bvh)")->required();
  cmd->add_option("--clips,-n", args->options.clips, "Number of clips")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--frames-total", args->options.frames_total,
                  "Scale clip lengths so they sum to about this many frames (CMU: 4250000 for 2534 clips)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->options.seed, "Random seed; the same seed writes the same files")->capture_default_str();
  cmd->add_option("--from", args->from, "Folder of real BVH clips to build from (one skeleton)")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--decimals", args->options.decimals, "Digits after the point in the files (CMU: 4)")
      ->check(CLI::Range(0, 12))
      ->capture_default_str();
  cmd->add_flag("!--no-tpose", args->options.insert_tpose, "Do not start each clip with a cgspeed-style T-pose frame");
  cmd->add_flag("--json", args->json, "Print the summary as JSON: clips, frames, bytes, seconds");
  cmd->callback([args, &exit_code] {
    const std::vector<motion::Clip> sources = load_sources(args->from);
    const std::vector<std::string> names = batch::synthetic_trial_names(args->options.clips, {});
    ProgressBar bar;
    const auto start = std::chrono::steady_clock::now();
    const batch::SynthSummary s = batch::write_synthetic_library(
        args->out, sources, names, args->options, [&](int done, int total) {
          const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          bar.update(done, total, elapsed, human_count(done / std::max(elapsed, 1e-9)) + " clips/s", "");
        });
    bar.finish();
    if (args->json) {
      std::cout << nlohmann::json{{"clips", s.clips}, {"frames", s.frames}, {"bytes", s.bytes}, {"seconds", s.seconds}}.dump() << '\n';
    } else {
      std::cout << "wrote " << s.clips << " clips, " << s.frames << " frames, " << human_count(double(s.bytes)) << "B to "
                << args->out << " in " << human_duration(s.seconds) << " (from " << sources.size() << " source clips)\n";
    }
    exit_code = kExitOk;
  });
}

}  // namespace mocapkf::cli
