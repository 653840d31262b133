#pragma once
// Command-line options shared by every subcommand that analyses clips (extract, compare, plot,
// index): one spelling per parameter, derived from the method table (keyframes/methods.hpp).
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/analyse.hpp"
#include "eval/metrics.hpp"
#include "io/limits.hpp"

namespace mocapkf::cli {

struct AnalysisCli {
  analysis::AnalysisOptions options;
  std::optional<std::string> interp;  // unset: each method's own (keyframes::interpolation_for)
  io::ReadLimits limits;
};

// Adds --max-file-mb, --max-joints, --max-channels, --max-name-bytes and --max-joint-frames:
// what one motion file may declare (io/limits.hpp), raised for unusual libraries.
void add_read_limit_options(CLI::App* cmd, io::ReadLimits& limits);

// Adds --k, --interp, --lowess-span, --keep-tpose, every method setting that has a flag
// (--tau, --s, --min-gap, --max-segment, --budget, ...; a flag that several methods' settings
// share sets all of them) and the read limits (add_read_limit_options) to `cmd`.
void add_analysis_options(CLI::App* cmd, AnalysisCli& cli);

// Folds the parsed strings into cli.options and checks every method's settings, and that each
// of `methods` can run. Sets cli.options.methods. Throws CLI::ValidationError.
void finish_analysis_options(AnalysisCli& cli, const std::vector<std::string>& methods);

// A CLI11 check that accepts one method id of the table (`list`: or a comma-separated list).
CLI::Validator method_check(bool list);
// Help text naming the methods: "amplitude, uniform, ...".
std::string method_help(const std::string& what);
// "a,b" → {"a", "b"} (empty entries dropped).
std::vector<std::string> split_methods(const std::string& text);

// NaN and inf become null: JSON has no such numbers.
nlohmann::json json_number(double value);

}  // namespace mocapkf::cli
