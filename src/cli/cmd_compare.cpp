// mocapkf compare FILE...: the paper's Table 3 — every method at the same K, per clip.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/analyse.hpp"
#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/index_tables.hpp"
#include "cli/text_output.hpp"
#include "eval/metrics_json.hpp"
#include "io/load.hpp"
#include "report/table3.hpp"

namespace mocapkf::cli {

namespace {

// Every method that can take K, in table order: a method that chooses its own K (budget) has no
// place in an equal-K comparison.
std::vector<std::string> compared_methods() {
  std::vector<std::string> out;
  for (const keyframes::MethodInfo& m : keyframes::method_infos())
    if (m.k != keyframes::KUse::None) out.emplace_back(m.id);
  return out;
}

std::string bound_names() {
  std::string out;
  for (const keyframes::MethodInfo& m : keyframes::method_infos())
    if (m.role == keyframes::Role::Bound) out += (out.empty() ? "`" : ", `") + std::string(m.id) + "`";
  return out;
}

// "`amplitude` (paper, linear), `uniform` (baseline, linear), ...": every table says which row
// is which, and how it was rebuilt.
std::string roles_legend(const std::vector<analysis::MethodResult>& methods) {
  std::string out;
  for (const analysis::MethodResult& m : methods)
    out += (out.empty() ? "`" : ", `") + m.method + "` (" + std::string(keyframes::role_label(m.method)) + ", " +
           analysis::interpolation_name(m.params) + ")";
  return out;
}

struct CompareArgs {
  std::vector<std::string> files;
  bool json = false;
  bool markdown = false;
  AnalysisCli analysis;
};

// One analysed clip, or why it could not be.
struct ClipRow {
  std::string file;
  std::optional<analysis::ClipAnalysis> result;
  std::string error;
};

// "`amplitude` (paper)": a method and its role, for a table row.
std::string method_md(const std::string& method) {
  return "`" + method + "` (" + std::string(keyframes::role_label(method)) + ")";
}

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// Text that cannot break a markdown table row.
std::string cell_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else
      out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

// "parent/name": enough to tell 01_01.bvh of one conversion from another and from 01_01.amc.
std::string short_name(const std::string& file) {
  const std::filesystem::path p(file);
  const std::string parent = p.parent_path().filename().string();
  return parent.empty() ? p.filename().string() : parent + "/" + p.filename().string();
}

// Millimetres for the field's tables (the metrics are in cm); "unit unknown" where no unit is known.
std::string mm_cell(double cm, int digits) { return std::isfinite(cm) ? fixed(10.0 * cm, digits) : "unit unknown"; }

// The per-clip joint-position errors in mm, one row per clip and method, as key-pose papers
// report them; % of height alongside, the only figure for clips whose unit is unknown.
void print_mm_table(const std::vector<ClipRow>& rows, std::size_t methods) {
  std::cout << "\nJoint-position error per clip in mm (max and mean over frames and joints; \"unit unknown\" where "
               "the file's length unit is not known) and in % of skeleton height:\n\n"
            << "| clip | method | K | ratio % | max mm | mean mm | max % h | mean % h |\n"
            << "|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const ClipRow& r : rows) {
    if (!r.result || r.result->methods.size() != methods) continue;
    for (const analysis::MethodResult& m : r.result->methods) {
      const eval::Metrics& e = m.metrics;
      std::cout << "| " << cell_text(short_name(r.file)) << " | " << method_md(m.method) << " | " << e.k << " | "
                << fixed(e.ratio_pct, 1) << " | " << mm_cell(e.pos_max_cm, 1) << " | " << mm_cell(e.pos_mean_cm, 2)
                << " | " << fixed(e.pos_max_pct, 2) << " | " << fixed(e.pos_mean_pct, 3) << " |\n";
    }
  }
}

// The library-wide figures of ACL's regression reports, per method, over the clips whose unit is
// known (report::library_figures).
void print_library_summary(const std::vector<const analysis::ClipAnalysis*>& clips,
                           const std::vector<std::string>& methods) {
  const report::LibraryFigures figures = report::library_figures(clips, methods);
  if (figures.methods.empty() || figures.methods.front().clips == 0) {
    std::cout << "\nNo clip has a known length unit: no library figures in mm.\n";
    return;
  }
  const auto clip_count = [](long long n) { return std::to_string(n) + (n == 1 ? " clip" : " clips"); };
  std::cout
      << "\nLibrary-wide, over the " << clip_count(figures.methods.front().clips) << " whose length unit is known"
      << (figures.unknown_unit > 0 ? " (" + clip_count(figures.unknown_unit) + " without one left out)" : std::string())
      << ". Ratio: "
      << "Σ K / Σ frames. p99: each clip's 99th percentile over frames of the worst joint's error (nearest rank); "
         "worst clip: the largest, an upper bound on the p99 over all frames; weighted: their mean weighted by "
         "frames. Within 1 cm: frames whose worst joint is within 1 cm, of all frames.\n\n"
      << "| method | clips | frames | ratio % | max mm | p99 mm (worst clip) | p99 mm (weighted) | within 1 cm % |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const report::LibraryTotals& t : figures.methods) {
    std::cout << "| " << method_md(t.method) << " | " << t.clips << " | " << t.frames << " | "
              << fixed(t.ratio_pct(), 2) << " | " << mm_cell(t.max_cm, 1) << " | " << mm_cell(t.worst_p99_cm, 1)
              << " | " << mm_cell(t.weighted_p99_cm(), 1) << " | " << fixed(t.within_1cm_pct(), 1) << " |\n";
  }
}

// The per-clip table, then a summary table over the clips that were analysed. A cell is
// "paper error · max joint-position error % of height (cm)"; bold is the row's best of the
// methods other than the bound, per metric.
void print_markdown(const std::vector<ClipRow>& rows) {
  std::vector<std::string> methods;
  std::string legend;
  for (const ClipRow& r : rows)
    if (r.result) {
      for (const auto& m : r.result->methods) methods.push_back(m.method);
      legend = roles_legend(r.result->methods);
      break;
    }
  std::cout << "Cells: paper error (eq. 2) · max joint-position error, % of skeleton height (cm where the "
               "file's unit is known). **Bold**: best of the row, per metric, without "
            << bound_names() << " (bounds, not contenders). Methods (role, interpolation): " << legend << ".\n\n";
  std::cout << "| clip | frames | K | ratio % |";
  for (const auto& m : methods) std::cout << ' ' << m << " |";
  std::cout << "\n|---|---:|---:|---:|";
  for (std::size_t i = 0; i < methods.size(); ++i) std::cout << "---|";
  std::cout << '\n';

  const std::size_t n = methods.size();
  std::vector<const analysis::ClipAnalysis*> analysed;
  for (const ClipRow& r : rows) {
    if (!r.result || r.result->methods.size() != n) {
      std::cout << "| " << cell_text(short_name(r.file)) << " | error: " << cell_text(r.error) << " |\n";
      continue;
    }
    analysed.push_back(&*r.result);
    const auto& ms = r.result->methods;
    const report::ClipBest best = report::best_of_contenders(ms);
    const eval::Metrics& first = ms.front().metrics;
    std::cout << "| " << cell_text(short_name(r.file)) << " | " << r.result->frames << " | " << first.k << " | "
              << fixed(first.ratio_pct, 1) << " |";
    for (std::size_t i = 0; i < n; ++i) {
      const eval::Metrics& e = ms[i].metrics;
      const bool contender = !report::is_bound(ms[i].method);
      const bool bold_paper = contender && e.paper_error == best.paper_error;
      const bool bold_max = contender && e.pos_max_pct == best.pos_max_pct;
      std::cout << ' ' << (bold_paper ? "**" : "") << fixed(e.paper_error, 2) << (bold_paper ? "**" : "") << " · "
                << (bold_max ? "**" : "") << fixed(e.pos_max_pct, 1) << (bold_max ? "**" : "");
      if (std::isfinite(e.pos_max_cm)) std::cout << " (" << fixed(e.pos_max_cm, 1) << " cm)";
      std::cout << " |";
    }
    std::cout << '\n';
  }
  const report::CompareSummary summary = report::summarise_methods(analysed, methods);
  if (summary.clips == 0) return;

  std::cout << "\nOver " << summary.clips
            << " clips (means of the per-clip values; position errors in % of height):\n\n"
            << "| method | paper error | mean pos. error | max pos. error | best paper error | best mean pos. "
               "error | ≤ uniform: paper / mean pos. / max pos. |\n|---|---:|---:|---:|---:|---:|---|\n";
  for (const report::MethodTotals& t : summary.methods) {
    std::cout << "| " << t.method << " | " << fixed(t.mean_paper_error, 2) << " | " << fixed(t.mean_pos_mean_pct, 2)
              << " | " << fixed(t.mean_pos_max_pct, 2) << " | " << (t.bound ? "–" : std::to_string(t.best_paper_error))
              << " | " << (t.bound ? "–" : std::to_string(t.best_pos_mean)) << " | ";
    if (summary.has_uniform)
      std::cout << t.le_uniform_paper << " / " << t.le_uniform_mean << " / " << t.le_uniform_max << " of "
                << summary.clips;
    std::cout << " |\n";
  }
  print_mm_table(rows, n);
  print_library_summary(analysed, methods);
}

void print_table(const std::string& file, const analysis::ClipAnalysis& r) {
  // Every metric column marks its best (smallest) value, ties included.
  constexpr std::array<double eval::Metrics::*, 4> kColumns{&eval::Metrics::paper_error, &eval::Metrics::paper_rmse,
                                                            &eval::Metrics::pos_mean_pct, &eval::Metrics::pos_max_pct};
  std::array<double, kColumns.size()> best;
  best.fill(std::numeric_limits<double>::infinity());
  for (const auto& m : r.methods)
    for (std::size_t c = 0; c < kColumns.size(); ++c) best[c] = std::min(best[c], m.metrics.*kColumns[c]);
  const int k = r.methods.empty() ? 0 : r.methods.front().metrics.k;
  std::cout << file << ": " << r.frames << " frames, K = " << k << " (" << std::fixed << std::setprecision(2)
            << (r.methods.empty() ? 0.0 : r.methods.front().metrics.ratio_pct) << " %)\n";
  using Align = TextTable::Align;
  TextTable table({{"method"},
                   {"paper error", Align::Right},
                   {"rmse", Align::Right},
                   {"pos mean %h", Align::Right},
                   {"pos max %h", Align::Right}});
  for (const auto& m : r.methods) {
    std::vector<std::string> row{analysis::method_with_interpolation(m.method, analysis::interpolation_name(m.params))};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const double v = m.metrics.*kColumns[c];
      row.push_back(format_number(v, 4) + (v == best[c] ? " *" : "  "));
    }
    table.add_row(std::move(row));
  }
  std::ostringstream text;
  table.print(text);
  std::istringstream lines(text.str());
  for (std::string line; std::getline(lines, line);) std::cout << "  " << line << '\n';
  std::cout << "  * the best (smallest) value of each column; method/interp where not linear\n";
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare", "Every method at the same K on each clip (the paper's Table 3); * marks the best per column");
  cmd->add_option("files", args->files, "One or more .bvh / .amc files")->required();
  auto* json = cmd->add_flag("--json", args->json,
                             "One JSON object per file: file, frames, k, methods: [{method, k, ratio_pct, paper_error, "
                             "pos_mean, pos_max}] (pos_* in % of height)");
  cmd->add_flag("--markdown", args->markdown,
                "All files in one markdown table (paper error · max position error per method, best in bold), "
                "a summary table over the clips, errors per clip and method in mm, and library-wide figures (ratio, "
                "max, p99, share of frames within 1 cm)")
      ->excludes(json);
  add_analysis_options(cmd, args->analysis);
  cmd->footer("Exit codes: 0 ok, 1 a file could not be read or analysed (named on stderr), 2 usage.");
  // A file that fails is a row of the answer (named on stderr, exit code 1), not the end of it.
  set_command(cmd, exit_code, OnError::InputFailed, [args] {
    finish_analysis_options(args->analysis, compared_methods());
    int code = kExitOk;
    std::vector<ClipRow> rows;
    for (const std::string& file : args->files) {
      try {
        const motion::Clip clip = io::load_clip(file, {.asf = {}, .limits = args->analysis.limits});
        analysis::ClipAnalysis r = analysis::analyse_clip(clip, args->analysis.options);
        if (args->markdown) {
          rows.push_back({file, std::move(r), {}});
        } else if (args->json) {
          nlohmann::json methods = nlohmann::json::array();
          for (const auto& m : r.methods) {
            nlohmann::json j = eval::metrics_json(m.metrics);
            j["method"] = m.method;
            j["interp"] = analysis::interpolation_name(m.params);
            methods.push_back(std::move(j));
          }
          std::cout << json_text(nlohmann::json{{"file", file},
                                                {"frames", r.frames},
                                                {"k", r.methods.empty() ? 0 : r.methods.front().metrics.k},
                                                {"methods", methods}})
                    << '\n';
        } else {
          print_table(file, r);
        }
      } catch (const std::exception& e) {
        if (args->json) std::cout << json_text(nlohmann::json{{"file", file}, {"error", e.what()}}) << '\n';
        if (args->markdown) rows.push_back({file, std::nullopt, e.what()});
        std::cerr << "mocapkf compare: " << e.what() << '\n';
        code = kExitInputFailed;
      }
    }
    if (args->markdown) print_markdown(rows);
    return code;
  });
}

}  // namespace mocapkf::cli
