// mocapkf info FILE... [--json] [--asf FILE]: a summary of each clip (format, skeleton size,
// frames, timing, rest-pose height), as an aligned table or one JSON object per line.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/text_output.hpp"
#include "io/load.hpp"
#include "io/parse_error.hpp"
#include "motion/fk.hpp"

namespace mocapkf::cli {

namespace {

struct InfoOptions {
  std::vector<std::string> files;
  bool json = false;
  std::string asf;
  io::ReadLimits limits;
};

struct ClipSummary {
  std::string file;
  std::string format;
  int joints = 0;
  int channels = 0;
  int frames = 0;
  double frame_time = 0;
  double fps = 0;
  double duration_s = 0;
  double height = 0;    // file length units, along Y (the axis mocapkf takes as up)
  double z_extent = 0;  // the rest pose's extent along Z, to notice a Z-up file
  motion::LengthUnit unit = motion::LengthUnit::Unknown;
  double unit_to_cm = 0;
};

ClipSummary summarise(const std::string& file, const motion::Clip& clip) {
  ClipSummary s;
  s.file = file;
  s.format = std::string(motion::to_string(clip.format));
  s.joints = clip.skeleton.joint_count();
  s.channels = clip.channels();
  s.frames = clip.frames();
  s.frame_time = clip.frame_time;
  s.fps = clip.fps();
  s.duration_s = clip.duration_s();
  s.height = motion::skeleton_height(clip.skeleton);
  if (!clip.skeleton.joints.empty()) {
    const motion::FramePositions rest = motion::rest_positions(clip.skeleton);
    s.z_extent = rest.row(2).maxCoeff() - rest.row(2).minCoeff();
  }
  s.unit = clip.skeleton.unit;
  s.unit_to_cm = clip.skeleton.unit_to_cm;
  return s;
}

// File names need not be UTF-8: replace invalid bytes instead of throwing.
std::string json_line(const nlohmann::ordered_json& object) { return json_text(object); }

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

void print_table(const std::vector<ClipSummary>& rows) {
  const std::vector<std::string> header = {"file", "format",     "joints",     "channels", "frames",   "frame time",
                                           "fps",  "duration s", "height (Y)", "unit",     "height cm"};
  std::vector<std::vector<std::string>> cells;
  for (const ClipSummary& r : rows) {
    const bool known = r.unit_to_cm > 0;
    cells.push_back({printable(r.file), r.format, std::to_string(r.joints), std::to_string(r.channels),
                     std::to_string(r.frames), fixed(r.frame_time, 6), fixed(r.fps, 2), fixed(r.duration_s, 2),
                     fixed(r.height, 2), known ? std::string(motion::to_string(r.unit)) : "-",
                     known ? fixed(r.height * r.unit_to_cm, 1) : "-"});
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& row : cells) width[c] = std::max(width[c], row[c].size());
  }
  const auto print_row = [&](const std::vector<std::string>& row) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      // Text columns align left, numbers right.
      const bool text = c == 0 || c == 1 || c == 9;
      line += text ? row[c] + pad : pad + row[c];
      if (c + 1 < row.size()) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << line << '\n';
  };
  print_row(header);
  for (const auto& row : cells) print_row(row);
  // Height, thumbnails and % of height errors take Y as up; say so where a file stands along Z.
  for (const ClipSummary& r : rows)
    if (r.z_extent > 2 * r.height)
      std::cout << printable(r.file) << ": the rest pose is " << fixed(r.z_extent, 2) << " units along Z but "
                << fixed(r.height, 2) << " along Y: a Z-up file? mocapkf takes Y as up, so its height and % of "
                << "height errors are not the figure's\n";
}

int run_info(const InfoOptions& options) {
  io::LoadOptions load_options;
  load_options.limits = options.limits;
  if (!options.asf.empty()) load_options.asf = options.asf;
  std::vector<ClipSummary> rows;
  bool failed = false;
  for (const std::string& file : options.files) {
    std::optional<ClipSummary> summary;
    std::string error;
    try {
      summary = summarise(file, io::load_clip(file, load_options));
    } catch (const io::ParseError& e) {
      error = e.what();  // already "file:line:col: detail"
    } catch (const std::exception& e) {
      error = file + ": " + e.what();
    }
    if (!summary) {
      failed = true;
      if (options.json)
        std::cout << json_line({{"file", file}, {"error", error}}) << '\n';
      else
        std::cerr << "mocapkf info: " << printable(error) << '\n';
      continue;
    }
    if (options.json) {
      const ClipSummary& s = *summary;
      const nlohmann::ordered_json line = {{"file", s.file},     {"format", s.format},
                                           {"joints", s.joints}, {"channels", s.channels},
                                           {"frames", s.frames}, {"frame_time", s.frame_time},
                                           {"fps", s.fps},       {"duration_s", s.duration_s},
                                           {"height", s.height}, {"up_axis", "Y"}};
      std::cout << json_line(line) << '\n';
    } else {
      rows.push_back(*summary);
    }
  }
  if (!options.json && !rows.empty()) print_table(rows);
  return failed ? kExitInputFailed : kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<InfoOptions>();
  auto* cmd = app.add_subcommand("info", "Summarise motion files: format, joints, channels, frames, timing, height");
  cmd->add_option("FILE", options->files, "BVH or AMC files (an AMC finds its subject's .asf in its folder)")
      ->required();
  cmd->add_flag("--json", options->json, "one JSON object per file, one per line");
  cmd->add_option("--asf", options->asf, "skeleton for every .amc given (instead of pairing by name)");
  add_read_limit_options(cmd, options->limits);
  cmd->footer("Exit codes: 0 ok, 1 a file could not be read or analysed (named on stderr), 2 usage.");
  set_command(cmd, exit_code, OnError::InputFailed, [options] { return run_info(*options); });
}

}  // namespace mocapkf::cli
