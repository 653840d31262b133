// mocapkf show CLIP: everything the index holds about one clip — metadata and, per method, the
// key frames and their metrics. CLIP is a relative path, a path's tail, or a CMU trial name.
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "analysis/analyse.hpp"
#include "cli/clip_lookup.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/index_tables.hpp"
#include "cli/text_output.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "eval/metrics_json.hpp"
#include "keyframes/methods.hpp"
#include "report/left_out.hpp"

namespace mocapkf::cli {

namespace {

struct ShowOptions {
  std::string db = "mocapkf.sqlite";
  std::string clip;
  bool json = false;
  bool wide = false;
};

using Align = TextTable::Align;

// The key-frame indices, wrapped to lines of at most `width` characters after `indent`.
void print_frames(const std::vector<int>& frames, const std::string& indent, std::size_t width) {
  std::string line;
  for (int f : frames) {
    const std::string item = std::to_string(f);
    if (!line.empty() && line.size() + 1 + item.size() > width) {
      std::cout << indent << line << '\n';
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += item;
  }
  if (!line.empty()) std::cout << indent << line << '\n';
}

// A method's settings as "interp=linear k=18": short enough for the line that names the method.
std::string settings_text(const nlohmann::json& params) {
  if (!params.is_object()) return json_text(params);
  std::string out;
  for (const auto& [name, value] : params.items())
    out += (out.empty() ? "" : " ") + printable(name) + "=" +
           (value.is_string() ? printable(value.get<std::string>()) : json_text(value));
  return out;
}

// The params key (canonical JSON, one long line) as one "name: value" line per setting, a
// method's settings under "settings.METHOD".
void print_params(const std::string& params_key) {
  const nlohmann::json key = nlohmann::json::parse(params_key, nullptr, false);
  if (!key.is_object()) {
    std::cout << "  params        " << printable(params_key) << '\n';
    return;
  }
  std::cout << "  params\n";
  for (const auto& [name, value] : key.items()) {
    if (value.is_object() && !value.empty())
      for (const auto& [inner, setting] : value.items())
        std::cout << "    " << printable(name + "." + inner) << ": " << json_text(setting) << '\n';
    else
      std::cout << "    " << printable(name) << ": " << json_text(value) << '\n';
  }
}

void print_detail(const db::ClipDetail& d, const TableLayout& layout) {
  const db::ClipRow& c = d.clip;
  std::cout << printable(c.path) << '\n';
  auto field = [](const char* name, const std::string& value) {
    std::cout << "  " << name << std::string(14 - std::string(name).size(), ' ') << printable(value) << '\n';
  };
  field("trial", c.trial.empty() ? "-" : c.trial + (d.subject.empty() ? "" : " (subject " + d.subject + ")"));
  field("description", c.description.empty() ? "-" : c.description);
  field("motion type", c.motion_type);
  field("format", c.format + (d.asf_path.empty() ? "" : " (skeleton " + d.asf_path + ")"));
  const double seconds = c.fps > 0 ? c.frames / c.fps : 0.0;
  const std::string left_out = report::left_out_frames(c.first_frame, c.blend_frames);
  field("frames",
        format_int(c.frames) + " at " + format_number(c.fps, 2) + " fps (" + format_number(seconds, 2) + " s)");
  field("analysed", format_int(d.analysed_frames) + " from frame " + format_int(c.first_frame));
  if (!left_out.empty()) field("left out", left_out);
  field("skeleton", format_int(d.joints) + " joints, " + format_int(d.channels) + " channels, height " +
                        format_number(d.height, 2) + " (" + (d.length_unit.empty() ? "unit unknown" : d.length_unit) +
                        ")");
  std::string roles;
  for (const auto& r : d.approximated_roles) roles += (roles.empty() ? "" : ", ") + r;
  field("curve", "explained variance " + format_number(d.explained_variance, 3) +
                     "; approximated roles: " + (roles.empty() ? "none" : roles));
  // An AMC's fingerprint (batch::source_fingerprint) takes its skeleton's mtime when that is later.
  field("file", format_int(d.size) + " bytes, mtime_ns " + format_int(d.mtime_ns) +
                    (d.asf_path.empty() ? "" : " (the later of the AMC's and its skeleton's)"));
  field("indexed", d.indexed_at + (d.run_id ? " (run " + format_int(*d.run_id) + ")" : ""));
  print_params(d.params_key);
  std::cout << '\n';
  if (c.methods.empty()) {
    std::cout << "No key frames recorded.\n";
    return;
  }
  constexpr bool kWide = true;
  TextTable table({{"method"},
                   {"role", Align::Left, kWide},
                   {"K", Align::Right},
                   {"ratio %", Align::Right},
                   {"paper err", Align::Right},
                   {"rmse", Align::Right, kWide},
                   {"pos mean %", Align::Right},
                   {"pos max %", Align::Right},
                   {"p99 %", Align::Right, kWide},
                   {"pos mean cm", Align::Right, kWide},
                   {"pos max cm", Align::Right},
                   {"p99 cm", Align::Right, kWide}});
  for (const auto& m : c.methods) {
    const eval::Metrics& x = m.metrics;
    table.add_row({analysis::method_with_interpolation(m.method, analysis::interpolation_name(m.params)),
                   std::string(keyframes::role_label(m.method)), format_int(x.k), format_number(x.ratio_pct, 2),
                   format_number(eval::known(x.paper_error), 3), format_number(eval::known(x.paper_rmse), 3),
                   format_number(eval::known(x.pos_mean_pct), 2), format_number(eval::known(x.pos_max_pct), 2),
                   format_number(eval::known(x.pos_p99_pct), 2), format_number(eval::known(x.pos_mean_cm), 2),
                   format_number(eval::known(x.pos_max_cm), 2), format_number(eval::known(x.pos_p99_cm), 2)});
  }
  table.print(std::cout, layout);
  std::cout << "budget/cubic: a method and its interpolation, where that is not linear\n"
            << "pos: joint-position error, % of height or cm"
            << (layout.wide ? "; p99: the 99th-percentile frame error (nearest rank over the frames' worst joint)\n"
                            : "; --wide: role, rmse, p99, mean cm\n");
  std::cout << "\nKey frames (frames of the file):\n";
  for (const auto& m : c.methods) {
    std::cout << "  " << m.method << " (" << m.frames.size() << ")  " << settings_text(m.params) << '\n';
    print_frames(report::in_file(m.frames, d.clip.first_frame), "    ", 76);
  }
}

int run_show(const ShowOptions& o) {
  db::IndexReader reader(o.db);
  std::optional<db::ClipDetail> found = find_one_clip(reader, o.clip, o.db, "show");
  if (!found) return kExitInputFailed;
  order_methods(*found);
  if (o.json)
    std::cout << json_text(to_json(*found), 2) << '\n';
  else
    print_detail(*found, table_layout(o.wide));
  return kExitOk;
}

}  // namespace

void add_show_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ShowOptions>();
  auto* cmd = app.add_subcommand("show", "One indexed clip: metadata, each method's key frames and metrics");
  cmd->add_option(
         "CLIP", o->clip,
         "The clip's file (as a path from here, or absolute), its path in the index (or its tail, e.g. 01_01.bvh), or "
         "its CMU trial name (01_01)")
      ->required();
  cmd->add_option("--db", o->db, "Index database file")->capture_default_str();
  cmd->add_flag("--json", o->json, "JSON instead of text");
  cmd->add_flag("--wide", o->wide, "Every column of the methods' table (default: the main ones)");
  cmd->footer("Exit codes: 0 ok, 1 CLIP matches no clip or several (named on stderr), 2 usage, 4 no usable index.");
  set_command(cmd, exit_code, OnError::Fatal, [o] { return run_show(*o); });
}

}  // namespace mocapkf::cli
