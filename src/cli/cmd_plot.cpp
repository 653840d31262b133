// mocapkf plot FILE --out curve.svg: the paper's Fig. 2 for one clip (and a key-pose strip).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "io/load.hpp"
#include "report/svg.hpp"

namespace mocapkf::cli {

namespace {

struct PlotArgs {
  std::string file;
  std::string out;
  std::optional<std::string> poses_out;
  std::string method = "amplitude";
  bool distances = false;
  AnalysisCli analysis;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlotArgs>();
  auto* cmd =
      app.add_subcommand("plot", "SVG of a clip's feature curve with candidates and key frames (the paper's Fig. 2)");
  cmd->add_option("file", args->file, "A .bvh or .amc file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "SVG file to write")->required();
  cmd->add_option("--method,-m", args->method, method_help("Whose key frames to mark"))
      ->check(method_check(false))
      ->capture_default_str();
  cmd->add_flag("--distances", args->distances, "Also draw the nine raw distances under the curve");
  cmd->add_option("--poses", args->poses_out, "Also write a strip of the key poses (stick figures) to this SVG");
  add_analysis_options(cmd, args->analysis);
  set_command(cmd, exit_code, OnError::InputFailed, [args] {
    finish_analysis_options(args->analysis, {args->method});
    args->analysis.options.keep_curve = true;
    const motion::Clip clip = io::load_clip(args->file, {.asf = {}, .limits = args->analysis.limits});
    const analysis::ClipAnalysis result = analysis::analyse_clip(clip, args->analysis.options);
    report::CurvePlotOptions plot;
    plot.title = std::filesystem::path(args->file).filename().string();
    plot.with_distances = args->distances;
    write_text(args->out, report::feature_curve_svg(result, 0, clip.frame_time, plot));
    std::cerr << "wrote " << args->out << '\n';
    if (args->poses_out) {
      std::vector<int> frames;  // key frames are indices into the analysed frames
      for (int f : result.methods.front().keyframes) frames.push_back(f + result.first_frame);
      const std::vector<report::Pose> poses = report::clip_poses(clip, frames);
      report::PoseStripOptions strip;
      strip.title = plot.title + " — key poses";
      write_text(*args->poses_out,
                 report::key_poses_svg(report::parents_of(clip.skeleton), poses, report::side_camera(poses), strip));
      std::cerr << "wrote " << *args->poses_out << '\n';
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace mocapkf::cli
