#include "cli/analysis_options.hpp"

#include <cmath>

namespace mocapkf::cli {

void add_read_limit_options(CLI::App* cmd, io::ReadLimits& limits) {
  const std::string group = "Read limits";
  cmd->add_option_function<std::uint64_t>(
         "--max-file-mb", [&limits](std::uint64_t mb) { limits.max_file_bytes = mb << 20; },
         "Largest motion file read, MiB (default " + std::to_string(limits.max_file_bytes >> 20) + ")")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 20))
      ->group(group);
  cmd->add_option("--max-joints", limits.max_joints, "Most joints (End Sites included) a file may declare")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--max-channels", limits.max_channels, "Most channels a file may declare")
      ->check(CLI::Range(1, 1 << 26))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--max-name-bytes", limits.max_name_bytes, "Longest joint or bone name, bytes")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--max-joint-frames", limits.max_joint_frames, "Most frames × joints per clip (24 bytes each once FK ran)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40))
      ->capture_default_str()
      ->group(group);
}

void add_analysis_options(CLI::App* cmd, AnalysisCli& cli, bool with_k_budget) {
  add_read_limit_options(cmd, cli.limits);
  keyframes::SelectorParams& p = cli.options.params;
  if (with_k_budget) {
    cmd->add_option("--k", cli.k, "Exactly this many key frames (default: the amplitude method's own K)")
        ->check(CLI::Range(2, 1 << 30));
    cmd->add_option("--budget", cli.budget,
                    "For --method budget: max joint-position error, cm (if the file's unit is known) else % of height")
        ->check(CLI::PositiveNumber);
  }
  cmd->add_option("--interp", cli.interp,
                  "Reconstruction: linear (unwrapped), slerp, or raw (the stored values as they are, no unwrapping)")
      ->check(CLI::IsMember({"linear", "slerp", "raw"}))
      ->capture_default_str();
  cmd->add_option("--tau", p.tau, "amplitude: no split below this amplitude (curve std devs)")->capture_default_str();
  cmd->add_option("--s", p.s, "amplitude: one inserted frame per this much amplitude (curve std devs)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--min-gap", p.min_gap_s, "amplitude/saliency: merge key frames closer than this (seconds)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-segment", p.max_segment, "optimal: longest segment considered, frames (0 = automatic)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--lowess-span", cli.options.curve.lowess_span_fraction, "Lowess span as a share of the clip")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--keep-tpose", cli.options.keep_tpose,
                "Analyse an inserted T-pose frame 0 too (cgspeed CMU conversions; left out by default)");
}

void finish_analysis_options(AnalysisCli& cli) {
  if (!eval::parse_interpolation(cli.interp, cli.options.params.interpolation))
    throw CLI::ValidationError("--interp", "must be linear, slerp or raw");
  cli.options.params.k = cli.k;
  cli.options.params.budget = cli.budget;
}

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const eval::Metrics& m) {
  return {{"k", m.k},
          {"ratio_pct", json_number(m.ratio_pct)},
          {"paper_error", json_number(m.paper_error)},
          {"paper_rmse", json_number(m.paper_rmse)},
          {"pos_mean", json_number(m.pos_mean_pct)},
          {"pos_max", json_number(m.pos_max_pct)},
          {"pos_mean_cm", json_number(m.pos_mean_cm)},
          {"pos_max_cm", json_number(m.pos_max_cm)}};
}

}  // namespace mocapkf::cli
