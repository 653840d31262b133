#pragma once
// Command-line options shared by every subcommand that analyses clips (extract, compare, plot,
// index): the selector parameters of METHOD.md under one spelling everywhere.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/analyse.hpp"
#include "eval/metrics.hpp"
#include "io/limits.hpp"

namespace mocapkf::cli {

struct AnalysisCli {
  analysis::AnalysisOptions options;
  std::string interp = "linear";
  std::optional<int> k;
  std::optional<double> budget;
  io::ReadLimits limits;
};

// Adds --max-file-mb, --max-joints, --max-channels, --max-name-bytes and --max-joint-frames:
// what one motion file may declare (io/limits.hpp), raised for unusual libraries.
void add_read_limit_options(CLI::App* cmd, io::ReadLimits& limits);

// Adds --k, --budget, --interp, --tau, --s, --min-gap, --max-segment, --lowess-span,
// --keep-tpose and the read limits (add_read_limit_options) to `cmd`. `with_k_budget` false leaves out --k/--budget (for commands that set
// them otherwise).
void add_analysis_options(CLI::App* cmd, AnalysisCli& cli, bool with_k_budget = true);

// Folds the parsed strings into cli.options (interp, k, budget). Throws CLI::ValidationError.
void finish_analysis_options(AnalysisCli& cli);

// NaN and inf become null: JSON has no such numbers.
nlohmann::json json_number(double value);

// The keys `ratio_pct, paper_error, paper_rmse, pos_mean, pos_max, pos_mean_cm, pos_max_cm`
// (pos_mean/pos_max in % of skeleton height; *_cm null when the unit is unknown), plus `k`.
nlohmann::json metrics_json(const eval::Metrics& metrics);

}  // namespace mocapkf::cli
