// mocapkf plot FILE --out curve.svg: the paper's Fig. 2 for one clip (and a key-pose strip).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/analysis_options.hpp"
#include "cli/clip_lookup.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/output_guard.hpp"
#include "db/queries.hpp"
#include "io/load.hpp"
#include "report/left_out.hpp"
#include "report/svg.hpp"

namespace mocapkf::cli {

namespace {

struct PlotArgs {
  std::string file;
  std::string db = "mocapkf.sqlite";
  std::string out;
  bool force = false;
  std::optional<std::string> poses_out;
  std::string method = "amplitude";
  bool distances = false;
  AnalysisCli analysis;
};

// What plot reads, which its outputs never replace: a file named on the command line (and its
// ASF), or the indexed library of a clip named from the index.
struct Inputs {
  std::filesystem::path protect;
  std::string what;
  std::filesystem::path asf;
};

// The file to plot: FILE itself, or when no such file exists and the index does, the file of the
// clip it names there (as show and export take it). nullopt: the index said why not (stderr).
std::optional<io::LoadOptions> source(const PlotArgs& args, std::filesystem::path& file, Inputs& inputs) {
  io::LoadOptions load{.asf = {}, .limits = args.analysis.limits};
  file = args.file;
  inputs = {file, "the input file", {}};
  std::error_code ec;
  if (std::filesystem::exists(file, ec) || !std::filesystem::is_regular_file(args.db, ec)) return load;
  db::IndexReader reader(args.db);
  const std::optional<db::ClipDetail> clip = find_one_clip(reader, args.file, args.db, "plot");
  if (!clip) return std::nullopt;
  const std::filesystem::path root = library_root(reader, *clip, std::nullopt);
  if (root.empty()) throw std::runtime_error("the index does not record where " + clip->clip.path + " lives");
  file = root / clip->clip.path;
  if (!clip->asf_path.empty()) load.asf = root / clip->asf_path;
  inputs = {root, "the indexed library", {}};
  return load;
}

// As export's: an existing output needs --force, and no output replaces an input.
void check_writable(const std::optional<std::string>& out, const Inputs& inputs, bool force) {
  if (!out) return;
  std::string refusal = output_refusal(*out, inputs.protect, force, inputs.what);
  if (refusal.empty() && !inputs.asf.empty()) refusal = output_refusal(*out, inputs.asf, force, "the skeleton (.asf)");
  if (!refusal.empty()) throw std::runtime_error(refusal);
}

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
  cmd->add_option("file", args->file, "A .bvh or .amc file, or a clip of the index (--db) named as for 'show'")
      ->required();
  cmd->add_option("--db", args->db, "Index to look the clip up in when FILE is not a file")->capture_default_str();
  cmd->add_option("--out,-o", args->out, "SVG file to write")->required();
  cmd->add_flag("--force", args->force, "Overwrite existing output files (never a file it reads)");
  cmd->add_option("--method,-m", args->method, method_help("Whose key frames to mark"))
      ->check(method_check(false))
      ->capture_default_str();
  cmd->add_flag("--distances", args->distances, "Also draw the nine raw distances under the curve");
  cmd->add_option("--poses", args->poses_out, "Also write a strip of the key poses (stick figures) to this SVG");
  add_analysis_options(cmd, args->analysis);
  cmd->footer(
      "Exit codes: 0 ok, 1 the file could not be read or analysed, or the clip is not in the index (named on "
      "stderr), 2 usage, 4 the index cannot be read.");
  set_command(cmd, exit_code, OnError::InputFailed, [args] {
    finish_analysis_options(args->analysis, {args->method});
    args->analysis.options.keep_curve = true;
    const std::optional<std::string> out = args->out;
    const std::string shared = shared_output_refusal({{"--out", &out}, {"--poses", &args->poses_out}});
    if (!shared.empty()) throw CLI::ValidationError("plot", shared);
    std::filesystem::path file;
    Inputs inputs;
    const std::optional<io::LoadOptions> load = source(*args, file, inputs);
    if (!load) return static_cast<int>(kExitInputFailed);
    if (load->asf) {
      inputs.asf = *load->asf;
    } else if (io::format_of(file) == motion::Format::AsfAmc) {
      try {
        inputs.asf = io::find_asf_for(file);
      } catch (const std::exception&) {
        // No skeleton to protect: loading the clip below says what is missing.
      }
    }
    check_writable(out, inputs, args->force);
    check_writable(args->poses_out, inputs, args->force);
    const motion::Clip clip = io::load_clip(file, *load);
    const analysis::ClipAnalysis result = analysis::analyse_clip(clip, args->analysis.options);
    report::CurvePlotOptions plot;
    plot.title = file.filename().string();
    plot.with_distances = args->distances;
    plot.first_frame = result.first_frame;
    write_text(args->out, report::feature_curve_svg(result, 0, clip.frame_time, plot));
    std::cerr << "wrote " << args->out << '\n';
    if (args->poses_out) {
      const std::vector<int> frames = report::in_file(result.methods.front().keyframes, result.first_frame);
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
