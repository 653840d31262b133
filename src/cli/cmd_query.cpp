// mocapkf query: the index's summary per motion type and method, its clips (filtered by type,
// text, length and method), or its failures; as aligned tables or JSON.
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/index_tables.hpp"
#include "cli/text_output.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "eval/metrics_json.hpp"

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
  CLI::Option* type_option = nullptr;
  CLI::Option* search_option = nullptr;
  CLI::Option* min_frames_option = nullptr;
  CLI::Option* method_option = nullptr;
  CLI::Option* limit_option = nullptr;
};

using Align = TextTable::Align;

void add_summary_rows(TextTable& table, const std::vector<db::SummaryRow>& rows, const char* type_label) {
  for (const auto& r : rows) {
    table.add_row({r.motion_type.empty() ? type_label : r.motion_type, method_cell(r.method), format_int(r.clips),
                   format_int(r.frames), format_number(r.hours, 2), format_number(r.mean_ratio_pct, 2),
                   format_number(r.median_ratio_pct, 2), format_number(r.mean_paper_error, 3),
                   format_number(r.mean_pos_mean_pct, 2), format_number(r.max_pos_max_pct, 2),
                   format_number(r.mean_pos_mean_cm, 2), format_number(r.max_pos_max_cm, 2),
                   format_number(r.max_pos_p99_pct, 2), format_number(r.max_pos_p99_cm, 2),
                   format_number(r.frame_mean_pos_p99_cm, 2), format_number(r.within_1cm_pct, 1)});
  }
}

void print_summary(const db::Summary& s) {
  if (s.by_type.empty()) {
    std::cout << "No analysed clips in the index.\n";
    return;
  }
  TextTable table({{"type"},
                   {"method"},
                   {"clips", Align::Right},
                   {"frames", Align::Right},
                   {"hours", Align::Right},
                   {"ratio %", Align::Right},
                   {"median %", Align::Right},
                   {"paper err", Align::Right},
                   {"pos mean %", Align::Right},
                   {"pos max %", Align::Right},
                   {"pos mean cm", Align::Right},
                   {"pos max cm", Align::Right},
                   {"p99 max %", Align::Right},
                   {"p99 max cm", Align::Right},
                   {"p99 fw cm", Align::Right},
                   {"within 1cm %", Align::Right}});
  add_summary_rows(table, s.by_type, "");
  if (!s.all_types.empty()) {
    table.add_separator();
    add_summary_rows(table, s.all_types, "(all)");
  }
  table.print(std::cout);
  // The columns' names are short; what they mean is said once, under the table.
  std::cout
      << "p99: a clip's 99th-percentile frame error (nearest rank over its frames' worst joint); max: the worst\n"
         "clip's, an upper bound on the group's; fw: the clips' mean weighted by frames. within 1cm: share of the\n"
         "frames whose worst joint is within 1 cm. cm columns: over the clips whose length unit is known.\n";
}

void print_clips(const std::vector<db::ClipRow>& clips) {
  if (clips.empty()) {
    std::cout << "No clips match.\n";
    return;
  }
  TextTable table({{"path"},
                   {"type"},
                   {"frames", Align::Right},
                   {"description"},
                   {"method"},
                   {"K", Align::Right},
                   {"ratio %", Align::Right},
                   {"paper err", Align::Right},
                   {"pos mean %", Align::Right},
                   {"pos max %", Align::Right},
                   {"pos mean cm", Align::Right}});
  for (const auto& c : clips) {
    std::vector<std::string> head{c.path, c.motion_type, format_int(c.frames), truncate(c.description, 32)};
    if (c.methods.empty()) table.add_row(head);
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      const db::MethodStats& m = c.methods[i];
      const eval::Metrics& x = m.metrics;
      std::vector<std::string> row = i == 0 ? head : std::vector<std::string>(4);
      row.insert(row.end(),
                 {method_cell(m.method), format_int(x.k), format_number(x.ratio_pct, 2),
                  format_number(eval::known(x.paper_error), 3), format_number(eval::known(x.pos_mean_pct), 2),
                  format_number(eval::known(x.pos_max_pct), 2), format_number(eval::known(x.pos_mean_cm), 2)});
      table.add_row(std::move(row));
    }
  }
  table.print(std::cout);
  std::cout << clips.size() << (clips.size() == 1 ? " clip\n" : " clips\n");
}

void print_failures(const std::vector<db::FailureRow>& failures) {
  if (failures.empty()) {
    std::cout << "No failures recorded.\n";
    return;
  }
  TextTable table({{"path"}, {"run", Align::Right}, {"at"}, {"error"}});
  for (const auto& f : failures) table.add_row({f.path, f.run_id ? format_int(*f.run_id) : "-", f.at, f.error});
  table.print(std::cout);
}

int run_query(const QueryOptions& o) {
  db::IndexReader reader(o.db);
  if (o.summary) {
    auto s = reader.summary(o.type_option->count() ? std::optional<std::string>(o.type) : std::nullopt);
    order_methods(s);
    if (o.json)
      std::cout << json_text(to_json(s), 2) << '\n';
    else
      print_summary(s);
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
    if (o.type_option->count()) filter.motion_type = o.type;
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
      print_clips(clips);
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
  o->type_option = cmd->add_option("--type", o->type, "Only this motion type (walk, run, jump, ...)");
  o->search_option = cmd->add_option(
      "--search", o->search, "Words that must all occur in description, type, path or trial ('jump*' = prefix)");
  o->min_frames_option = cmd->add_option("--min-frames", o->min_frames, "Only clips with at least N frames")
                             ->check(CLI::NonNegativeNumber);
  o->method_option = cmd->add_option("--method", o->method, "Only this method's results (amplitude, uniform, ...)");
  o->limit_option = cmd->add_option("--limit", o->limit, "At most N clips")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "JSON instead of a table");
  summary->excludes(failures);
  for (CLI::Option* clip_only : {o->search_option, o->min_frames_option, o->method_option, o->limit_option}) {
    summary->excludes(clip_only);
    failures->excludes(clip_only);
  }
  failures->excludes(o->type_option);
  set_command(cmd, exit_code, OnError::Fatal, [o] { return run_query(*o); });
}

}  // namespace mocapkf::cli
