// mocapkf show CLIP: everything the index holds about one clip — metadata and, per method, the
// key frames and their metrics. CLIP is a relative path, a path's tail, or a CMU trial name.
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/index_tables.hpp"
#include "cli/text_output.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "eval/metrics_json.hpp"
#include "report/left_out.hpp"

namespace mocapkf::cli {

namespace {

struct ShowOptions {
  std::string db = "mocapkf.sqlite";
  std::string clip;
  bool json = false;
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

void print_detail(const db::ClipDetail& d) {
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
  field("frames", format_int(c.frames) + " at " + format_number(c.fps, 2) + " fps (" + format_number(seconds, 2) +
                      " s); analysed " + format_int(d.analysed_frames) + " from frame " + format_int(c.first_frame) +
                      (left_out.empty() ? "" : " (" + left_out + " left out)"));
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
  field("params", d.params_key);
  std::cout << '\n';
  if (c.methods.empty()) {
    std::cout << "No key frames recorded.\n";
    return;
  }
  TextTable table({{"method"},
                   {"K", Align::Right},
                   {"ratio %", Align::Right},
                   {"paper err", Align::Right},
                   {"rmse", Align::Right},
                   {"pos mean %", Align::Right},
                   {"pos max %", Align::Right},
                   {"p99 %", Align::Right},
                   {"pos mean cm", Align::Right},
                   {"pos max cm", Align::Right},
                   {"p99 cm", Align::Right}});
  for (const auto& m : c.methods) {
    const eval::Metrics& x = m.metrics;
    table.add_row({method_cell(m.method), format_int(x.k), format_number(x.ratio_pct, 2),
                   format_number(eval::known(x.paper_error), 3), format_number(eval::known(x.paper_rmse), 3),
                   format_number(eval::known(x.pos_mean_pct), 2), format_number(eval::known(x.pos_max_pct), 2),
                   format_number(eval::known(x.pos_p99_pct), 2), format_number(eval::known(x.pos_mean_cm), 2),
                   format_number(eval::known(x.pos_max_cm), 2), format_number(eval::known(x.pos_p99_cm), 2)});
  }
  table.print(std::cout);
  std::cout << "p99: the 99th-percentile frame error (nearest rank over the frames' worst joint)\n";
  std::cout << "\nKey frames (indices into the analysed frames; file frame = index + " << d.clip.first_frame << "):\n";
  for (const auto& m : c.methods) {
    std::cout << "  " << m.method << " (" << m.frames.size() << ")  " << json_text(m.params) << '\n';
    print_frames(m.frames, "    ", 96);
  }
}

int run_show(const ShowOptions& o) {
  db::IndexReader reader(o.db);
  auto found = reader.find_clips(o.clip);
  for (db::ClipDetail& d : found) order_methods(d);
  if (found.size() == 1) {
    if (o.json)
      std::cout << json_text(to_json(found[0]), 2) << '\n';
    else
      print_detail(found[0]);
    return kExitOk;
  }
  if (found.size() > 1) {
    std::cerr << "mocapkf show: '" << o.clip << "' is ambiguous; " << found.size() << " clips match:\n";
    for (const auto& d : found) std::cerr << "  " << printable(d.clip.path) << '\n';
    std::cerr << "Give the relative path to choose one.\n";
    return kExitInputFailed;
  }
  const auto failed = reader.find_failures(o.clip);
  if (!failed.empty()) {
    for (const auto& f : failed)
      std::cerr << "mocapkf show: " << printable(f.path) << " could not be indexed: " << printable(f.error) << '\n';
  } else {
    std::cerr << "mocapkf show: no clip matches '" << o.clip << "' in " << o.db << '\n';
  }
  return kExitInputFailed;
}

}  // namespace

void add_show_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ShowOptions>();
  auto* cmd = app.add_subcommand("show", "One indexed clip: metadata, each method's key frames and metrics");
  cmd->add_option("CLIP", o->clip, "Relative path (or its tail, e.g. 01_01.bvh) or CMU trial name (01_01)")->required();
  cmd->add_option("--db", o->db, "Index database file")->capture_default_str();
  cmd->add_flag("--json", o->json, "JSON instead of text");
  set_command(cmd, exit_code, OnError::Fatal, [o] { return run_show(*o); });
}

}  // namespace mocapkf::cli
