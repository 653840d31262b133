#include "site/pages.hpp"

#include "site/key_poses.hpp"

#include "analysis/analyse.hpp"
#include "eval/metrics_json.hpp"
#include "keyframes/methods.hpp"
#include "report/left_out.hpp"
#include "text/count_noun.hpp"
#include "text/json_text.hpp"
#include "text/shell_quote.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace mocapkf::site {

namespace {

std::string fixed(double v, int precision) {
  if (!std::isfinite(v)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, v);
  return buffer;
}

std::string opt(const std::optional<double>& v, int precision) { return v ? fixed(*v, precision) : "–"; }

const db::MethodStats* find_method(const ClipPage& page, const std::string& method) {
  for (const db::MethodStats& m : page.detail.clip.methods)
    if (m.method == method) return &m;
  return nullptr;
}

// The method whose key poses stand for the clip (thumbnail, curve asterisks): the paper's when
// the index has it, else the first one.
const db::MethodStats* primary_method(const ClipPage& page, const SiteModel& model) {
  for (const std::string& name : model.methods)
    if (const db::MethodStats* m = find_method(page, name)) return m;
  return nullptr;
}

// Joint-position errors in cm when the unit is known, else % of the skeleton height.
struct ErrorUnit {
  bool cm = false;
  std::optional<double> mean(const db::MethodStats& m) const {
    return eval::known(cm ? m.metrics.pos_mean_cm : m.metrics.pos_mean_pct);
  }
  std::optional<double> max(const db::MethodStats& m) const {
    return eval::known(cm ? m.metrics.pos_max_cm : m.metrics.pos_max_pct);
  }
  const char* label() const { return cm ? "cm" : "% of height"; }
};

ErrorUnit error_unit(const ClipPage& page) {
  ErrorUnit unit;
  unit.cm = !page.detail.clip.methods.empty() &&
            std::all_of(page.detail.clip.methods.begin(), page.detail.clip.methods.end(),
                        [](const db::MethodStats& m) { return eval::known(m.metrics.pos_mean_cm).has_value(); });
  return unit;
}

std::string head(const std::string& title, const std::string& prefix) {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<link rel=\"icon\" href=\"data:,\">\n<title>" +
         html_escape(title) + "</title>\n<link rel=\"stylesheet\" href=\"" + prefix + "assets/site.css\">\n</head>\n";
}

std::string role_badge(const std::string& method) {
  const std::string role(keyframes::role_label(method));
  return "<span class=\"role role-" + role + "\">" + role + "</span>";
}

// "budget/cubic": the method and the interpolation its row was measured under.
std::string label(const db::MethodStats& m) {
  return analysis::method_with_interpolation(m.method, analysis::interpolation_name(m.params));
}

std::string swatch(const std::string& method) {
  return "<span class=\"swatch\" style=\"background:" + report::method_colour(method) + "\"></span>";
}

}  // namespace

std::string html_escape(const std::string& text) { return report::xml_escape(text); }

std::vector<report::Pose> method_poses(const ClipPage& page, const std::vector<int>& keyframes) {
  std::vector<report::Pose> out;
  if (!page.assets) return out;
  const analysis::ClipAssets& a = *page.assets;
  const double fps = page.detail.clip.fps > 0 ? page.detail.clip.fps : 1.0;
  for (int f : keyframes) {
    const auto it = std::lower_bound(a.pose_frames.begin(), a.pose_frames.end(), f);
    if (it == a.pose_frames.end() || *it != f) continue;
    const int file_frame = f + page.detail.clip.first_frame;
    out.push_back(report::Pose{file_frame, file_frame / fps,
                               analysis::pose_in_heights(a, static_cast<std::size_t>(it - a.pose_frames.begin()))});
  }
  return out;
}

report::Camera clip_camera(const ClipPage& page) {
  if (!page.assets) return {};
  return report::side_camera(method_poses(page, page.assets->pose_frames));
}

std::string thumbnail_svg(const ClipPage& page, const SiteModel& model) {
  const db::MethodStats* m = primary_method(page, model);
  std::vector<int> frames;
  if (m) {  // up to five, evenly spread over the key frames
    const std::size_t n = m->frames.size(), shown = std::min<std::size_t>(5, n);
    for (std::size_t i = 0; i < shown; ++i)
      frames.push_back(
          m->frames[shown == 1 ? 0 : static_cast<std::size_t>(std::lround(i * (n - 1.0) / (shown - 1.0)))]);
  }
  report::PoseStripOptions o;
  o.cell = 30;
  o.columns = 5;
  o.labels = false;
  o.colour = m ? report::method_colour(m->method) : "#333";
  o.standalone = true;
  const std::vector<report::Pose> poses = method_poses(page, frames);
  return report::key_poses_svg(page.assets ? page.assets->parents : std::vector<int>{}, poses, clip_camera(page), o);
}

namespace {

// The clip page, one section per step, in page order. Each writes its HTML to `h`.

void clip_title_html(std::ostream& h, const ClipPage& page, const std::string& name) {
  const db::ClipRow& c = page.detail.clip;
  h << head(name + " · mocapkf", "../") << "<body class=\"clip-page\" data-slug=\"" << page.slug << "\" data-source=\""
    << to_string(page.source_state) << "\">\n"
    << "<header class=\"top\"><a class=\"brand\" href=\"../index.html\">mocapkf</a><a href=\"../index.html\">← "
       "library</a></header>\n<main>\n"
    << "<h1>" << html_escape(name) << " <span class=\"type\">" << html_escape(c.motion_type) << "</span></h1>\n";
  if (!c.description.empty()) h << "<p class=\"desc\">" << html_escape(c.description) << "</p>\n";
  if (page.source_state == SourceState::Changed)
    h << "<div class=\"flag flag-changed\" id=\"source-changed\"><b>The source file changed since it was indexed.</b> "
         "Key poses, curve and metrics below are those of the indexed version; playback is off so that the new "
         "file is not drawn with the old key frames. Run <code>mocapkf index</code> again to update.</div>\n";
  if (!page.assets)
    h << "<div class=\"flag\">This clip was indexed before the index kept key poses; run <code>mocapkf index</code> "
         "again to add them.</div>\n";
}

void metadata_html(std::ostream& h, const ClipPage& page) {
  const db::ClipDetail& d = page.detail;
  const db::ClipRow& c = d.clip;
  const double fps = c.fps > 0 ? c.fps : 1.0;
  auto row = [&](const char* key, const std::string& value) {
    h << "<dt>" << key << "</dt><dd>" << html_escape(value) << "</dd>";
  };
  h << "<section class=\"meta\"><dl>";
  row("path", c.path);
  row("subject", d.subject.empty() ? "–" : d.subject);
  row("trial", c.trial.empty() ? "–" : c.trial);
  row("format", c.format);
  const std::string left_out = report::left_out_frames(c.first_frame, c.blend_frames);
  row("frames", std::to_string(c.frames) + (left_out.empty() ? "" : " (" + left_out + " left out)"));
  row("fps", fixed(c.fps, 1));
  row("duration", fixed(c.frames / fps, 2) + " s");
  row("skeleton", std::to_string(d.joints) + " joints, " + std::to_string(d.channels) + " channels, height " +
                      fixed(d.height, 2) + " units");
  row("unit", d.length_unit.empty() ? "unknown" : d.length_unit);
  row("indexed", d.indexed_at + (d.run_id ? " (run " + std::to_string(*d.run_id) + ")" : ""));
  h << "</dl>\n<details><summary>parameters</summary><pre>"
    << html_escape(text::json_text(nlohmann::json::parse(d.params_key, nullptr, false), 1)) << "</pre><p>run:</p><pre>"
    << html_escape(text::json_text(page.run_params, 1)) << "</pre></details></section>\n";
}

// Metrics per method, best value per column marked.
void methods_table_html(std::ostream& h, const ClipPage& page, const SiteModel& model) {
  const db::ClipRow& c = page.detail.clip;
  const ErrorUnit unit = error_unit(page);
  h << "<section><h2>Methods</h2>\n<table class=\"methods\"><thead><tr><th>method</th><th>K</th><th>ratio %</th>"
       "<th>eq. 2 error</th><th>mean error ("
    << unit.label() << ")</th><th>max error (" << unit.label() << ")</th></tr></thead><tbody>\n";
  auto best_of = [&](auto get) {
    double best = std::numeric_limits<double>::infinity();
    for (const db::MethodStats& m : c.methods)
      if (const std::optional<double> v = get(m)) best = std::min(best, *v);
    return best;
  };
  auto get_ratio = [](const db::MethodStats& m) { return std::optional<double>(m.metrics.ratio_pct); };
  auto get_paper = [](const db::MethodStats& m) { return eval::known(m.metrics.paper_error); };
  auto get_mean = [&](const db::MethodStats& m) { return unit.mean(m); };
  auto get_max = [&](const db::MethodStats& m) { return unit.max(m); };
  const double best_ratio = best_of(get_ratio), best_paper = best_of(get_paper), best_mean = best_of(get_mean),
               best_max = best_of(get_max);
  auto cell = [&](const std::optional<double>& v, double best, int precision) {
    const bool is_best = v && c.methods.size() > 1 && std::abs(*v - best) <= 1e-12 * std::max(1.0, std::abs(best));
    h << "<td" << (is_best ? " class=\"best\" title=\"best\"" : "") << ">" << opt(v, precision) << "</td>";
  };
  for (const std::string& name_m : model.methods) {
    const db::MethodStats* m = find_method(page, name_m);
    if (!m) continue;
    h << "<tr><td>" << swatch(m->method) << html_escape(label(*m)) << ' ' << role_badge(m->method) << "</td><td>"
      << m->metrics.k << "</td>";
    cell(get_ratio(*m), best_ratio, 2);
    cell(get_paper(*m), best_paper, 4);
    cell(get_mean(*m), best_mean, 2);
    cell(get_max(*m), best_max, 2);
    h << "</tr>\n";
  }
  h << "</tbody></table><p class=\"note\">Best value per column in bold. Errors are joint positions of the clip "
       "rebuilt "
       "from the key frames against the original, after forward kinematics.</p></section>\n";
}

// Key-pose strips, one camera and one floor for the whole clip: clip.js draws them from the
// page's MKF_POSES (each pose once, packed), only the figures in view of a long strip.
void key_poses_html(std::ostream& h, const ClipPage& page, const SiteModel& model, const report::Camera& camera) {
  h << "<section><h2>Key poses</h2>\n";
  const std::string data = key_poses_js(page, camera);
  if (!data.empty()) {
    for (const std::string& name_m : model.methods) {
      const db::MethodStats* m = find_method(page, name_m);
      if (!m) continue;
      h << "<div class=\"strip\" data-method=\"" << html_escape(m->method) << "\" data-k=\"" << m->metrics.k
        << "\" data-colour=\"" << report::method_colour(m->method) << "\" data-frames=\"";
      for (std::size_t i = 0; i < m->frames.size(); ++i) h << (i ? " " : "") << m->frames[i];
      h << "\"><h3>" << swatch(m->method) << html_escape(label(*m)) << ' ' << role_badge(m->method)
        << " <span class=\"muted\">K = " << m->metrics.k
        << "</span></h3><div class=\"scroll strip-view\"><div class=\"track\"><canvas></canvas></div></div></div>\n";
    }
    h << "<script>" << data << "</script>\n";
  } else {
    h << "<p class=\"muted\">No stored key poses.</p>\n";
  }
  h << "</section>\n";
}

// The feature curve (Fig. 2): the primary method's key frames as asterisks, every method's as
// ticks, drawn by clip.js on a canvas from MKF_CURVE (the stored curve, a few KB) instead of the
// page carrying the plot as SVG (about four times that).
void feature_curve_html(std::ostream& h, const ClipPage& page, const SiteModel& model) {
  const db::ClipDetail& d = page.detail;
  h << "<section><h2>Feature curve</h2>\n";
  if (page.assets && page.assets->curve.size() >= 2 && page.assets->curve.size() == page.assets->curve_frames.size()) {
    const analysis::ClipAssets& a = *page.assets;
    // Frames as gaps and values as steps of the stored quantum (analysis::kCurveStep), each as
    // its difference from the one before: short integers, and the values the index holds.
    std::vector<int> gaps, steps;
    int previous_frame = 0;
    long previous_step = 0;
    for (std::size_t i = 0; i < a.curve.size(); ++i) {
      gaps.push_back(a.curve_frames[i] - previous_frame);
      previous_frame = a.curve_frames[i];
      const long step = std::lround(a.curve[i] / analysis::kCurveStep);
      steps.push_back(static_cast<int>(step - previous_step));
      previous_step = step;
    }
    nlohmann::json marks = nlohmann::json::array();
    for (const std::string& name_m : model.methods)
      if (const db::MethodStats* m = find_method(page, name_m))
        marks.push_back({{"method", m->method}, {"colour", report::method_colour(m->method)}, {"frames", m->frames}});
    const nlohmann::json data{{"frame_gaps", gaps},
                              {"values", steps},
                              {"step", analysis::kCurveStep},
                              {"candidates", a.candidates},
                              {"analysed_frames", d.analysed_frames},
                              {"explained_variance", d.explained_variance},
                              {"first_frame", d.clip.first_frame},
                              {"fps", d.clip.fps > 0 ? d.clip.fps : 1.0},
                              {"marks", marks}};
    h << "<div class=\"scroll\"><canvas class=\"curve\" id=\"curve\"></canvas></div>\n<script>window.MKF_CURVE = "
      << text::json_text(data) << ";</script>\n";
  } else {
    h << "<p class=\"muted\">No stored curve.</p>\n";
  }
  h << "</section>\n";
}

// "a, b and c"
std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// What a player lighter than the full one leaves out (`browse`'s default, `--player-methods`,
// `--player-curves own`), said under it: the rest of the page still shows every method.
void player_scope_html(std::ostream& h, const ClipPage& page, const PlayerOptions& player) {
  if (player.full_for(page)) return;
  const std::vector<std::string> carried = player.carried(page);
  std::vector<std::string> left_out;
  for (const db::MethodStats& m : page.detail.clip.methods)
    if (!player.carries(m.method)) left_out.push_back(m.method);
  h << "<p class=\"muted\" id=\"player-scope\">";
  if (player.methods && player.methods->empty())
    h << "This site's player shows the original motion only (<code>--player-methods none</code>).";
  else if (carried.empty())
    h << "This site's player carries the rebuilds of " << html_escape(listed(*player.methods))
      << ", which this clip does not have: it shows the original motion only (<code>--player-methods all</code> "
         "carries every method).";
  else if (!left_out.empty())
    h << "This site's player carries the rebuilds of " << html_escape(listed(carried))
      << " only (<code>--player-methods all</code> carries every method); " << html_escape(listed(left_out))
      << (left_out.size() == 1 ? " is" : " are") << " in the tables, strips and curve above.";
  if (!carried.empty() && !player.other_curves)
    h << (left_out.empty() ? "" : " ")
      << "Each rebuild is shown with its own curve only (<code>--player-curves own</code>): no curves switch.";
  h << "</p>\n";
}

void player_html(std::ostream& h, const ClipPage& page, const SiteModel& model, const report::Camera& camera,
                 bool playable, const std::string& play_note, const PlayerOptions& player) {
  h << "<section><h2>Player</h2>\n<div id=\"player\" class=\"player\"";
  if (playable) h << " data-play=\"../play/" << page.slug << ".js\"";
  h << " data-cam-ax=\"" << fixed(camera.ax, 4) << "\" data-cam-az=\"" << fixed(camera.az, 4) << "\">\n";
  if (playable) {
    h << "<div class=\"controls\"><button id=\"play\" type=\"button\">▶ play</button>"
         "<input id=\"scrub\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"frame\">"
         "<span id=\"frame\" class=\"counter\">frame –</span></div>\n"
         "<div class=\"controls\">";
    const bool any = !player.carried(page).empty();
    if (any) {
      h << "<label>method <select id=\"method\">";
      for (const std::string& name_m : model.methods)
        if (const db::MethodStats* m = find_method(page, name_m); m && player.carries(name_m))
          h << "<option value=\"" << html_escape(name_m) << "\">" << html_escape(label(*m)) << "</option>";
      h << "</select></label>";
      if (player.other_curves) h << "<label>curves <select id=\"interp\"></select></label>";
    }
    h << "<label>speed <select "
         "id=\"speed\"><option value=\"0.25\">¼×</option><option "
         "value=\"0.5\">½×</option>"
         "<option value=\"1\" selected>1×</option><option value=\"2\">2×</option></select></label>"
         "<label><input id=\"overlay\" type=\"checkbox\"> overlay</label><span id=\"error\" "
         "class=\"counter\"></span></div>\n"
         "<canvas id=\"stage\" width=\"960\" height=\"360\"></canvas>\n<div id=\"timeline\" class=\"timeline\"></div>\n"
         "<p class=\"legend\"><span class=\"swatch\" style=\"background:#333\"></span>original ";
    if (any)
      h << "<span class=\"swatch\" id=\"rebuilt-swatch\"></span><span id=\"rebuilt-name\">rebuilt</span> "
           "· key frames marked on the timeline";
    h << "</p>\n";
    player_scope_html(h, page, player);
  } else {
    h << "<p class=\"flag\" id=\"no-playback\">Playback is not available: " << html_escape(play_note) << "</p>\n";
  }
  h << "</div></section>\n";
}

// The commands to paste, each argument shell-quoted.
void export_commands_html(std::ostream& h, const ClipPage& page, const SiteModel& model) {
  const db::ClipRow& c = page.detail.clip;
  const std::string stem = c.trial.empty() ? std::filesystem::path(c.path).stem().string() : c.trial;
  const std::string db = model.db_path.string();
  h << "<section><h2>Export</h2>\n<pre class=\"cmd\">";
  for (const std::string& name_m : model.methods)
    if (find_method(page, name_m))
      h << html_escape(
               text::shell_command({"mocapkf", "export", c.path, "--db", db, "--method", name_m, "--keyframes",
                                    stem + "-" + name_m + "-keys.bvh", "--reconstructed",
                                    stem + "-" + name_m + "-rebuilt.bvh", "--gltf", stem + "-" + name_m + ".glb"}))
        << '\n';
  h << "</pre></section>\n";
}

}  // namespace

std::string clip_page_html(const ClipPage& page, const SiteModel& model, bool playable, const std::string& play_note,
                           const PlayerOptions& player) {
  const db::ClipRow& c = page.detail.clip;
  const report::Camera camera = clip_camera(page);
  std::ostringstream h;
  clip_title_html(h, page, c.trial.empty() ? c.path : c.trial);
  metadata_html(h, page);
  methods_table_html(h, page, model);
  key_poses_html(h, page, model, camera);
  feature_curve_html(h, page, model);
  player_html(h, page, model, camera, playable, play_note, player);
  export_commands_html(h, page, model);
  h << "</main>\n<script src=\"../assets/clip.js\"></script>\n</body>\n</html>\n";
  return h.str();
}

std::string library_data_js(const SiteModel& model) {
  using nlohmann::json;
  json lib;
  lib["db"] = model.db_path.string();
  json methods = json::array();
  std::map<std::string, std::string> interps;  // per method, those of its rows (query --summary's)
  for (const db::SummaryRow& r : model.summary.all_types) interps[r.method] = r.interp;
  for (const std::string& m : model.methods)
    methods.push_back({{"name", m},
                       {"label", analysis::method_with_interpolation(m, interps[m])},
                       {"role", std::string(keyframes::role_label(m))},
                       {"colour", report::method_colour(m)}});
  lib["methods"] = methods;
  auto summary_row = [](const db::SummaryRow& r) {
    return json{{"type", r.motion_type},
                {"method", r.method},
                {"label", analysis::method_with_interpolation(r.method, r.interp)},
                {"clips", r.clips},
                {"frames", r.frames},
                {"hours", r.hours},
                {"median_ratio", r.median_ratio_pct},
                {"mean_paper", r.mean_paper_error ? json(*r.mean_paper_error) : json()},
                {"mean_pct", r.mean_pos_mean_pct ? json(*r.mean_pos_mean_pct) : json()},
                {"max_pct", r.max_pos_max_pct ? json(*r.max_pos_max_pct) : json()},
                {"mean_cm", r.mean_pos_mean_cm ? json(*r.mean_pos_mean_cm) : json()},
                {"max_cm", r.max_pos_max_cm ? json(*r.max_pos_max_cm) : json()}};
  };
  json by_type = json::array(), all = json::array();
  for (const db::SummaryRow& r : model.summary.by_type) by_type.push_back(summary_row(r));
  for (const db::SummaryRow& r : model.summary.all_types) all.push_back(summary_row(r));
  lib["summary"] = by_type;
  lib["overall"] = all;
  // Clip rows as arrays (25,000 of them stay a few MB): slug, trial, description, type, frames,
  // fps, path, source state, then per method (model.methods order) [k, ratio, mean %, max %] or null.
  json clips = json::array();
  auto rounded = [](const std::optional<double>& v, double scale) {
    return v ? json(std::round(*v * scale) / scale) : json();
  };
  for (const ClipPage& p : model.clips) {
    const db::ClipRow& c = p.detail.clip;
    json row = {p.slug,   c.trial, c.description, c.motion_type,
                c.frames, c.fps,   c.path,        std::string(to_string(p.source_state))};
    for (const std::string& name : model.methods) {
      const db::MethodStats* m = find_method(p, name);
      row.push_back(m ? json{m->metrics.k, std::round(m->metrics.ratio_pct * 100) / 100,
                             rounded(eval::known(m->metrics.pos_mean_pct), 1000),
                             rounded(eval::known(m->metrics.pos_max_pct), 1000)}
                      : json());
    }
    clips.push_back(std::move(row));
  }
  lib["clips"] = clips;
  json failures = json::array();
  for (const db::FailureRow& f : model.failures) failures.push_back({{"path", f.path}, {"error", f.error}});
  lib["failures"] = failures;
  return "window.MKF_LIBRARY = " + text::json_text(lib) + ";\n";
}

std::string site_bytes_js(const std::map<std::string, std::uintmax_t>& parts) {
  return "window.MKF_BYTES = " + text::json_text(nlohmann::json(parts)) + ";\n";
}

std::string library_page_html(const SiteModel& model) {
  std::ostringstream h;
  h << head("mocapkf · " + model.db_path.filename().string(), "") << "<body class=\"library-page\">\n"
    << "<header class=\"top\"><a class=\"brand\" href=\"index.html\">mocapkf</a><span class=\"muted\">"
    << html_escape(model.db_path.filename().string()) << " · "
    << text::count_noun(static_cast<long long>(model.clips.size()), "clip") << "</span></header>\n<main>\n"
    << "<h1>Library</h1>\n<p class=\"lead\" id=\"lead\"></p>\n"
    << "<section><h2>Methods by motion type</h2>\n<p class=\"note\">Mean joint-position error per motion type "
       "(% of skeleton height); shorter is better. Each panel is one motion type, one bar per method.</p>\n"
       "<div id=\"chart\" class=\"chart\"></div>\n<details open><summary>table</summary><div class=\"scroll\"><table "
       "id=\"summary\" class=\"summary\"></table></div></details></section>\n"
    << "<section><h2>Clips</h2>\n<div class=\"filters\"><input id=\"search\" type=\"search\" placeholder=\"search "
       "descriptions "
       "(e.g. jump* playground)\" aria-label=\"search\"><select id=\"type\" aria-label=\"motion type\"><option "
       "value=\"\">all types</option></select>"
       "<span id=\"count\" class=\"muted\"></span></div>\n"
       "<div id=\"list\" class=\"list\"><div class=\"row head\" id=\"list-head\"></div><div id=\"viewport\" "
       "class=\"viewport\"><div id=\"rows\" class=\"rows\"></div></div></div>\n"
       "<p class=\"note\">Click a column to sort; click a clip for its page. Search finds what <code>mocapkf query "
       "--search</code> finds.</p></section>\n"
    << "<section><h2>Failures</h2><div id=\"failures\"></div></section>\n</main>\n"
    << "<footer class=\"note site-bytes\" id=\"site-bytes\"></footer>\n"
    << "<script src=\"data/library.js\"></script>\n<script src=\"data/bytes.js\"></script>\n"
    << "<script src=\"assets/library.js\"></script>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace mocapkf::site
