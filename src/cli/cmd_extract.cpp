// mocapkf extract FILE: one clip's key frames and metrics for one method.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/gltf_export.hpp"
#include "cli/output_guard.hpp"
#include "cli/text_output.hpp"
#include "eval/metrics_json.hpp"
#include "io/load.hpp"
#include "report/left_out.hpp"

namespace mocapkf::cli {

namespace {

struct ExtractArgs {
  std::string file;
  std::string method = "amplitude";
  std::optional<std::string> asf;
  std::optional<std::string> gltf_out;
  bool json = false;
  bool force = false;
  AnalysisCli analysis;
};

std::string join(const std::vector<int>& v) {
  std::ostringstream out;
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

int run_extract(ExtractArgs& args) {
  finish_analysis_options(args.analysis, {args.method});
  if (args.gltf_out)
    for (const auto& input : {std::optional<std::string>(args.file), args.asf}) {
      if (!input) continue;
      if (const std::string why = output_refusal(*args.gltf_out, *input, args.force, "the input file"); !why.empty())
        throw std::runtime_error(why);
    }
  io::LoadOptions load;
  load.limits = args.analysis.limits;
  if (args.asf) load.asf = *args.asf;
  const motion::Clip clip = io::load_clip(args.file, load);
  const analysis::ClipAnalysis result = analysis::analyse_clip(clip, args.analysis.options);
  const analysis::MethodResult& m = result.methods.front();
  nlohmann::json gltf_report;
  if (args.gltf_out) {
    int first_frame = 0;
    const motion::Clip analysed = analysis::analysed_frames(clip, args.analysis.options.keep_tpose, first_frame);
    gltf_report = write_gltf(analysed, m.keyframes, first_frame, m.params.value("interp", std::string("linear")),
                             *args.gltf_out, args.json, "extract");
  }

  if (args.json) {
    nlohmann::json j = eval::metrics_json(m.metrics);
    j["file"] = args.file;
    j["frames"] = result.frames;
    j["method"] = m.method;
    j["keyframes"] = m.keyframes;
    j["keyframes_in_file"] = report::in_file(m.keyframes, result.first_frame);
    j["first_frame"] = result.first_frame;
    j["blend_frames"] = result.blend_frames;
    j["file_frames"] = result.file_frames;
    j["explained_variance"] = json_number(result.explained_variance);
    j["approximated_roles"] = result.approximated_roles;
    j["params"] = m.params;
    if (args.gltf_out) j["gltf"] = gltf_report;
    std::cout << json_text(j) << '\n';
    return kExitOk;
  }
  const eval::Metrics& e = m.metrics;
  std::cout << args.file << ": " << result.frames << " frames";
  if (result.first_frame)
    std::cout << " (" << report::left_out_frames(result.first_frame, result.blend_frames) << " left out)";
  std::cout << '\n'
            << std::fixed << std::setprecision(2) << "method " << m.method << ": K = " << e.k << " key frames, ratio "
            << e.ratio_pct << " %\n"
            << "key frames (file frames): " << join(report::in_file(m.keyframes, result.first_frame)) << '\n'
            << std::setprecision(4) << "paper error (eq. 2): " << e.paper_error << "   rmse " << e.paper_rmse << '\n'
            << "position error: mean " << e.pos_mean_pct << " %, max " << e.pos_max_pct << " % of height";
  if (std::isfinite(e.pos_max_cm)) std::cout << "  (mean " << e.pos_mean_cm << " cm, max " << e.pos_max_cm << " cm)";
  std::cout << '\n'
            << std::setprecision(3) << "feature curve: first component explains " << 100 * result.explained_variance
            << " %";
  for (const auto& r : result.approximated_roles) std::cout << "\n  approximated role: " << r;
  std::cout << '\n';
  return kExitOk;
}

}  // namespace

void add_extract_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExtractArgs>();
  auto* cmd = app.add_subcommand("extract", "Key frames and reconstruction metrics of one clip");
  cmd->add_option("file", args->file, "A .bvh or .amc file")->required();
  cmd->add_option("--method,-m", args->method, method_help("Key-frame method"))
      ->check(method_check(false))
      ->capture_default_str();
  cmd->add_option("--asf", args->asf, "Skeleton for an .amc (default: paired by subject number)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--json", args->json,
                "One JSON object: file, frames, method, k, ratio_pct, keyframes, paper_error, pos_mean, pos_max "
                "(pos_* in % of height), plus paper_rmse, pos_*_cm, first_frame, params, ...");
  cmd->add_option("--gltf", args->gltf_out,
                  "Also write the key frames as binary glTF 2.0 (.glb), timed on the file's timeline (LINEAR "
                  "samplers for slerp and linear, CUBICSPLINE with the fitted tangents for cubic)");
  cmd->add_flag("--force", args->force, "Overwrite an existing --gltf file (never the input file)");
  add_analysis_options(cmd, args->analysis);
  cmd->footer("Exit codes: 0 ok, 1 a file could not be read or analysed (named on stderr), 2 usage.");
  set_command(cmd, exit_code, OnError::InputFailed, [args] {
    try {
      return run_extract(*args);
    } catch (const CLI::Error&) {
      throw;
    } catch (const std::exception& e) {
      // --json answers on stdout too; the exit code and the message are the policy's.
      if (args->json) std::cout << json_text(nlohmann::json{{"file", args->file}, {"error", e.what()}}) << '\n';
      throw;
    }
  });
}

}  // namespace mocapkf::cli
