// mocapkf compare FILE...: the paper's Table 3 — every method at the same K, per clip.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "io/load.hpp"

namespace mocapkf::cli {

namespace {

// Budget chooses its own K, so it has no place in an equal-K comparison.
const std::vector<std::string> kCompared{"amplitude", "uniform", "saliency", "quaternion", "optimal"};

struct CompareArgs {
  std::vector<std::string> files;
  bool json = false;
  AnalysisCli analysis;
};

void print_table(const std::string& file, const analysis::ClipAnalysis& r) {
  double best_paper = std::numeric_limits<double>::infinity();
  double best_pos = std::numeric_limits<double>::infinity();
  for (const auto& m : r.methods) {
    best_paper = std::min(best_paper, m.metrics.paper_error);
    best_pos = std::min(best_pos, m.metrics.pos_max_pct);
  }
  const int k = r.methods.empty() ? 0 : r.methods.front().metrics.k;
  std::cout << file << ": " << r.frames << " frames, K = " << k << " (" << std::fixed << std::setprecision(2)
            << (r.methods.empty() ? 0.0 : r.methods.front().metrics.ratio_pct) << " %)\n";
  std::cout << "  " << std::left << std::setw(12) << "method" << std::right << std::setw(14) << "paper error"
            << std::setw(12) << "rmse" << std::setw(16) << "pos mean %h" << std::setw(16) << "pos max %h" << '\n';
  for (const auto& m : r.methods) {
    const eval::Metrics& e = m.metrics;
    const char* star_paper = e.paper_error == best_paper ? " *" : "  ";
    const char* star_pos = e.pos_max_pct == best_pos ? " *" : "  ";
    std::cout << "  " << std::left << std::setw(12) << m.method << std::right << std::setprecision(4) << std::setw(12)
              << e.paper_error << star_paper << std::setw(12) << e.paper_rmse << std::setw(14) << e.pos_mean_pct
              << "  " << std::setw(14) << e.pos_max_pct << star_pos << '\n';
  }
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare", "Every method at the same K on each clip (the paper's Table 3); * marks the best per column");
  cmd->add_option("files", args->files, "One or more .bvh / .amc files")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", args->json,
                "One JSON object per file: file, frames, k, methods: [{method, k, ratio_pct, paper_error, pos_mean, "
                "pos_max}] (pos_* in % of height)");
  add_analysis_options(cmd, args->analysis);
  cmd->callback([args, &exit_code] {
    finish_analysis_options(args->analysis);
    args->analysis.options.methods = kCompared;
    exit_code = kExitOk;
    for (const std::string& file : args->files) {
      try {
        const motion::Clip clip = io::load_clip(file);
        const analysis::ClipAnalysis r = analysis::analyse_clip(clip, args->analysis.options);
        if (args->json) {
          nlohmann::json methods = nlohmann::json::array();
          for (const auto& m : r.methods) {
            nlohmann::json j = metrics_json(m.metrics);
            j["method"] = m.method;
            methods.push_back(std::move(j));
          }
          std::cout << nlohmann::json{{"file", file},
                                      {"frames", r.frames},
                                      {"k", r.methods.empty() ? 0 : r.methods.front().metrics.k},
                                      {"methods", methods}}
                           .dump()
                    << '\n';
        } else {
          print_table(file, r);
        }
      } catch (const std::exception& e) {
        if (args->json) std::cout << nlohmann::json{{"file", file}, {"error", e.what()}}.dump() << '\n';
        std::cerr << "mocapkf compare: " << e.what() << '\n';
        exit_code = kExitInputFailed;
      }
    }
  });
}

}  // namespace mocapkf::cli
