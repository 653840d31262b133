// mocapkf query: the index's summary per motion type and method, its clips (filtered by type,
// text, length and method), or its failures; as aligned tables or JSON.
#include <cctype>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include "analysis/analyse.hpp"
#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/index_tables.hpp"
#include "cli/text_output.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "eval/metrics_json.hpp"
#include "keyframes/methods.hpp"

namespace mocapkf::cli {

namespace {

struct QueryOptions {
  std::string db = "mocapkf.sqlite";
  bool summary = false;
  bool failures = false;
  std::string type;
  std::string search;
  int min_frames = 0;
  std::string method;
  int limit = 0;
  bool json = false;
  bool wide = false;
  CLI::Option* type_option = nullptr;
  CLI::Option* search_option = nullptr;
  CLI::Option* min_frames_option = nullptr;
  CLI::Option* method_option = nullptr;
  CLI::Option* limit_option = nullptr;
};

using Align = TextTable::Align;

void add_summary_rows(TextTable& table, const std::vector<db::SummaryRow>& rows, const char* type_label) {
  for (const auto& r : rows) {
    table.add_row(
        {r.motion_type.empty() ? type_label : r.motion_type, analysis::method_with_interpolation(r.method, r.interp),
         std::string(keyframes::role_label(r.method)), format_int(r.clips), format_int(r.frames),
         format_span(r.hours * 3600), format_number(r.mean_ratio_pct, 2), format_number(r.median_ratio_pct, 2),
         format_number(r.mean_paper_error, 3), format_number(r.mean_pos_mean_pct, 2),
         format_number(r.max_pos_max_pct, 2), format_number(r.mean_pos_mean_cm, 2), format_number(r.max_pos_max_cm, 2),
         format_number(r.max_pos_p99_pct, 2), format_number(r.max_pos_p99_cm, 2),
         format_number(r.frame_mean_pos_p99_cm, 2), format_number(r.within_1cm_pct, 1)});
  }
}

// The compact columns fit 80 characters; --wide adds the rest (the JSON has them all).
void print_summary(const db::Summary& s, const TableLayout& layout) {
  if (s.by_type.empty()) {
    std::cout << "No analysed clips in the index.\n";
    return;
  }
  constexpr bool kWide = true;
  TextTable table({{"type"},
                   {"method"},
                   {"role", Align::Left, kWide},
                   {"clips", Align::Right},
                   {"frames", Align::Right, kWide},
                   {"time", Align::Right},
                   {"ratio %", Align::Right},
                   {"median %", Align::Right, kWide},
                   {"paper err", Align::Right, kWide},
                   {"pos mean %", Align::Right},
                   {"pos max %", Align::Right},
                   {"pos mean cm", Align::Right, kWide},
                   {"pos max cm", Align::Right, kWide},
                   {"p99 max %", Align::Right, kWide},
                   {"p99 max cm", Align::Right},
                   {"p99 fw cm", Align::Right, kWide},
                   {"within 1cm %", Align::Right, kWide}});
  add_summary_rows(table, s.by_type, "");
  if (!s.all_types.empty()) {
    table.add_separator();
    add_summary_rows(table, s.all_types, "(all)");
  }
  table.print(std::cout, layout);
  // The columns' names are short; what they mean is said once, under the table.
  std::cout << "budget/cubic: a method and its interpolation, where that is not linear.\n"
               "pos: joint-position error, % of height or cm (clips whose unit is known).\n"
               "p99: a clip's 99th-percentile frame error; max: the worst clip's.\n";
  if (layout.wide)
    std::cout << "fw: the clips' mean weighted by frames. within 1cm: share of the frames whose worst joint is\n"
                 "within 1 cm.\n";
  else
    std::cout << "--wide: every column (frames, median, paper error, p99 %, within 1 cm).\n";
}

void print_clips(const std::vector<db::ClipRow>& clips, const TableLayout& layout) {
  if (clips.empty()) {
    std::cout << "No clips match.\n";
    return;
  }
  using Fit = TextTable::Fit;
  constexpr bool kWide = true;
  TextTable table({{"path", Align::Left, false, Fit::CutStart},
                   {"type"},
                   {"frames", Align::Right},
                   {"description", Align::Left, kWide},
                   {"method"},
                   {"role", Align::Left, kWide},
                   {"K", Align::Right},
                   {"ratio %", Align::Right},
                   {"paper err", Align::Right, kWide},
                   {"pos mean %", Align::Right},
                   {"pos max %", Align::Right},
                   {"pos mean cm", Align::Right, kWide}});
  for (const auto& c : clips) {
    std::vector<std::string> head{c.path, c.motion_type, format_int(c.frames), truncate(c.description, 32)};
    if (c.methods.empty()) table.add_row(head);
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      const db::MethodStats& m = c.methods[i];
      const eval::Metrics& x = m.metrics;
      std::vector<std::string> row = i == 0 ? head : std::vector<std::string>(4);
      row.insert(row.end(),
                 {analysis::method_with_interpolation(m.method, analysis::interpolation_name(m.params)),
                  std::string(keyframes::role_label(m.method)), format_int(x.k), format_number(x.ratio_pct, 2),
                  format_number(eval::known(x.paper_error), 3), format_number(eval::known(x.pos_mean_pct), 2),
                  format_number(eval::known(x.pos_max_pct), 2), format_number(eval::known(x.pos_mean_cm), 2)});
      table.add_row(std::move(row));
    }
  }
  table.print(std::cout, layout);
  std::cout << clips.size() << (clips.size() == 1 ? " clip" : " clips")
            << (layout.wide ? "" : " (pos: joint-position error, % of height; --wide: more columns)") << '\n';
}

// The error as recorded names the file again ("/abs/lib/a.bvh:12:3: bad number"): the table's
// path column already does, so the cell keeps what follows it ("line 12:3: bad number").
std::string error_without_path(const db::FailureRow& f) {
  const std::string& e = f.error;
  for (std::size_t colon = e.find(':'); colon != std::string::npos; colon = e.find(':', colon + 1)) {
    const std::string_view head(e.data(), colon);
    if (!head.ends_with(f.path) || (head.size() > f.path.size() && head[head.size() - f.path.size() - 1] != '/'))
      continue;
    std::string rest = e.substr(colon + 1);
    if (!rest.empty() && std::isdigit(static_cast<unsigned char>(rest.front()))) return "line " + rest;
    return rest.starts_with(' ') ? rest.substr(1) : rest;
  }
  return e;
}

void print_failures(const std::vector<db::FailureRow>& failures) {
  if (failures.empty()) {
    std::cout << "No failures recorded.\n";
    return;
  }
  TextTable table({{"path"}, {"run", Align::Right}, {"at"}, {"error"}});
  for (const auto& f : failures)
    table.add_row({f.path, f.run_id ? format_int(*f.run_id) : "-", f.at, error_without_path(f)});
  table.print(std::cout);
}

// --type as the index spells it (types match without case), or nullopt when not given. A type
// no clip has is a usage error that lists the index's types, not an empty answer.
std::optional<std::string> motion_type(const QueryOptions& o, db::IndexReader& reader) {
  if (!o.type_option->count()) return std::nullopt;
  const std::vector<std::string> types = reader.motion_types();
  const auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  for (const std::string& t : types)
    if (lower(t) == lower(o.type)) return t;
  std::string known;
  for (const std::string& t : types) known += (known.empty() ? "" : ", ") + t;
  throw CLI::ValidationError("--type", "no clip of " + o.db + " has motion type '" + o.type + "' (" +
                                           (types.empty() ? "the index has no clips" : "its types: " + known) + ")");
}

int run_query(const QueryOptions& o) {
  db::IndexReader reader(o.db);
  const std::optional<std::string> type = motion_type(o, reader);
  if (o.summary) {
    auto s = reader.summary(type);
    order_methods(s);
    if (o.json)
      std::cout << json_text(to_json(s), 2) << '\n';
    else
      print_summary(s, table_layout(o.wide));
  } else if (o.failures) {
    const auto f = reader.failures();
    if (o.json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& row : f) out.push_back(to_json(row));
      std::cout << json_text(out, 2) << '\n';
    } else {
      print_failures(f);
    }
  } else {
    db::ClipFilter filter;
    filter.motion_type = type;
    if (o.search_option->count()) filter.search = o.search;
    if (o.min_frames_option->count()) filter.min_frames = o.min_frames;
    if (o.method_option->count()) filter.method = o.method;
    if (o.limit_option->count()) filter.limit = o.limit;
    auto clips = reader.list_clips(filter);
    order_methods(clips);
    if (o.json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& c : clips) out.push_back(to_json(c));
      std::cout << json_text(out, 2) << '\n';
    } else {
      print_clips(clips, table_layout(o.wide));
    }
  }
  return kExitOk;
}

}  // namespace

void add_query_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<QueryOptions>();
  auto* cmd = app.add_subcommand("query", "List the index's clips, its summary per motion type, or its failures");
  cmd->add_option("--db", o->db, "Index database file")->capture_default_str();
  auto* summary =
      cmd->add_flag("--summary", o->summary,
                    "Per motion type and method: clips, hours, ratio, errors, p99, share of frames within 1 cm");
  auto* failures = cmd->add_flag("--failures", o->failures, "The files that could not be indexed, and why");
  o->type_option =
      cmd->add_option("--type", o->type, "Only this motion type (walk, run, jump, ...; any case; see --summary)");
  o->search_option = cmd->add_option(
      "--search", o->search, "Words that must all occur in description, type, path or trial ('jump*' = prefix)");
  o->min_frames_option = cmd->add_option("--min-frames", o->min_frames, "Only clips with at least N frames")
                             ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  o->method_option =
      cmd->add_option("--method", o->method, method_help("Only this method's results"))->check(method_check(false));
  o->limit_option =
      cmd->add_option("--limit", o->limit, "At most N clips")->check(CLI::Range(1, std::numeric_limits<int>::max()));
  cmd->add_flag("--json", o->json, "JSON instead of a table");
  cmd->add_flag("--wide", o->wide,
                "Every column, however wide (default: the main columns, cut to the terminal's width or COLUMNS)");
  summary->excludes(failures);
  for (CLI::Option* clip_only : {o->search_option, o->min_frames_option, o->method_option, o->limit_option}) {
    summary->excludes(clip_only);
    failures->excludes(clip_only);
  }
  failures->excludes(o->type_option);
  cmd->footer("Exit codes: 0 ok (an empty answer too), 2 usage (an unknown --method or --type), 4 no usable index.");
  set_command(cmd, exit_code, OnError::Fatal, [o] { return run_query(*o); });
}

}  // namespace mocapkf::cli
