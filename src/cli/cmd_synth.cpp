// mocapkf synth --out DIR --clips N: a CMU-like synthetic library for throughput tests.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "batch/synth_library.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/progress.hpp"
#include "cli/text_output.hpp"
#include "labels/labels.hpp"

namespace mocapkf::cli {

namespace fs = std::filesystem;

namespace {

struct SynthArgs {
  std::string out;
  std::string data = "tests/data";  // relative: the repo's sample, when run from the checkout
  std::string from;                 // default: <data>/cmu_mb
  std::string skeletons = "cmu";
  batch::SynthOptions options;
  bool json = false;
};

batch::SynthSources load_sources(const SynthArgs& args) {
  const fs::path data(args.data);
  // The default is relative to the working folder (the binary carries no checkout path), so
  // name the folder it looked for when it is not there.
  if (!fs::is_directory(data))
    throw std::runtime_error("no folder of source clips at '" + args.data + "' (" + fs::absolute(data).string() +
                             "): run from the repo, or pass --data <repo>/tests/data");
  batch::SynthSources sources;
  const fs::path main_dir = args.from.empty() ? data / "cmu_mb" : fs::path(args.from);
  sources.bvh.push_back({"cmu_mb", batch::load_largest_source_set(main_dir), 0.0});
  if (args.skeletons == "mixed") {
    // CMU's cgspeed DAZ/Poser release (43 joints), and the Bandai-Namco rig (22 joints, 30 fps).
    sources.bvh.push_back(
        {"cmu_daz", batch::load_source_set(batch::source_files(data / "cmu_daz", motion::Format::Bvh)), 0.10});
    sources.bvh.push_back(
        {"bandai", batch::load_source_set(batch::source_files(data / "other", motion::Format::Bvh, "bandai")), 0.05});
  }
  if (args.options.asfamc_share > 0) {
    const fs::path dir = data / "cmu_asfamc";
    sources.amc = batch::load_source_set(batch::source_files(dir, motion::Format::AsfAmc));
    std::vector<fs::path> asf;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().extension() == ".asf") asf.push_back(entry.path());
    std::sort(asf.begin(), asf.end());
    sources.asf_texts = batch::load_asf_texts(asf, sources.amc);
  }
  return sources;
}

}  // namespace

void add_synth_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SynthArgs>();
  auto* cmd = app.add_subcommand("synth", "Write a synthetic CMU-like library made from real clips, for benchmarks");
  cmd->add_option("--out,-o", args->out, "Folder to write (subject folders NN/NN_MM.bvh)")->required();
  cmd->add_option("--clips,-n", args->options.clips, "Number of clips")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--frames-total", args->options.frames_total,
                  "Scale clip lengths so they sum to about this many frames (CMU: 4250000 for 2534 clips)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  cmd->add_option("--seed", args->options.seed, "Random seed; the same seed writes the same files")
      ->capture_default_str();
  cmd->add_option("--asfamc", args->options.asfamc_share,
                  "Share of the clips written as ASF/AMC pairs (NN_MM.amc, one NN.asf per subject folder)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--skeletons", args->skeletons,
                  "cmu: the CMU 31-joint skeleton only; mixed: also 10% CMU DAZ (43 joints) and 5% Bandai-Namco BVH")
      ->check(CLI::IsMember({"cmu", "mixed"}))
      ->capture_default_str();
  cmd->add_option(
         "--data", args->data,
         "Folder of real clips (cmu_mb/, cmu_daz/, other/bandai*, cmu_asfamc/); relative to the working folder")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  cmd->add_option("--from", args->from, "Folder of real BVH clips for the main skeleton (default: DATA/cmu_mb)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--threads", args->options.threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--decimals", args->options.decimals, "Digits after the point in the files (CMU: 4)")
      ->check(CLI::Range(0, 12))
      ->capture_default_str();
  cmd->add_flag("!--no-tpose", args->options.insert_tpose,
                "Do not start BVH clips with the sources' cgspeed T-pose frame");
  cmd->add_flag("--json", args->json, "Print the summary as JSON: clips, frames, bytes, seconds, ...");
  cmd->footer("Exit codes: 0 written, 2 usage, 4 the library cannot be written.");
  set_command(cmd, exit_code, OnError::Fatal, [args] {
    const batch::SynthSources sources = load_sources(*args);
    const labels::CmuTrialIndex index = labels::CmuTrialIndex::builtin();
    std::vector<std::string> cmu;
    for (const auto& [trial, _] : index.trials()) cmu.push_back(trial);
    const std::vector<std::string> names =
        batch::synthetic_trial_names(args->options.clips, batch::in_subject_order(cmu));
    ProgressBar bar;
    const auto start = std::chrono::steady_clock::now();
    const batch::SynthSummary s =
        batch::write_synthetic_library(args->out, sources, names, args->options, [&](int done, int total) {
          const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          bar.update(done, total, elapsed, human_count(done / std::max(elapsed, 1e-9)) + " clips/s", "");
        });
    bar.finish();
    if (args->json) {
      std::cout << json_text(nlohmann::json{{"clips", s.clips},
                                            {"amc_clips", s.amc_clips},
                                            {"asf_files", s.asf_files},
                                            {"frames", s.frames},
                                            {"bytes", s.bytes},
                                            {"seconds", s.seconds},
                                            {"clips_by_source", s.clips_by_source}})
                << '\n';
    } else {
      std::cout << "wrote " << s.clips << " clips";
      if (s.amc_clips > 0) std::cout << " (" << s.amc_clips << " ASF/AMC, " << s.asf_files << " .asf)";
      std::cout << ", " << s.frames << " frames, " << human_count(double(s.bytes)) << "B to " << args->out << " in "
                << human_duration(s.seconds) << " (" << human_count(s.clips / std::max(s.seconds, 1e-9)) << " clips/s, "
                << human_count(s.bytes / std::max(s.seconds, 1e-9)) << "B/s)\n";
      for (const auto& [source, n] : s.clips_by_source) std::cout << "  " << source << ": " << n << " clips\n";
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace mocapkf::cli
