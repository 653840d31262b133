// The measurements behind docs/evaluation.md's "nearopt" and "budget against the exact minimum"
// tables: not a benchmark, a report. Per clip, one TSV row; then a summary line.
//   quality_eval select [--exact-pos MAXFRAMES] FILE...   nearopt vs optimal (and the exact
//        least-position-error set on clips of at most MAXFRAMES analysed frames)
//   quality_eval budget FILE...                           budget vs the exact minimum K at 1 and
//        0.5 cm (or % of height where the unit is unknown)
//   quality_eval channels FILE...                         the per-channel simplifier (Blender's
//        Decimate) tuned to budget's 1 cm, its channel keys against whole-pose keys
//   quality_eval cubic FILE...                            cubic nearopt/optimal (Hermite cost) at
//        amplitude's K against linear nearopt
//   quality_eval figure FILE CHANNEL FIRST LAST           one channel, original vs linear and
//        cubic rebuilds at the same keys, SVG on stdout
//   quality_eval synth N FRAMES                           the same three on N hand-made CMU-like clips
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "../tests/support/eval_clips.hpp"
#include "analysis/analyse.hpp"
#include "eval/angles.hpp"
#include "eval/channel_decimate.hpp"
#include "eval/interpolator.hpp"
#include "eval/metrics.hpp"
#include "eval/position_error.hpp"
#include "eval/reconstruct.hpp"
#include "io/load.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/hermite_cost.hpp"
#include "keyframes/methods.hpp"
#include "keyframes/nearopt.hpp"
#include "support/report.hpp"

using namespace mocapkf;

namespace {

using bench::cpu_seconds;
using bench::quantile;
using Prepared = bench::NamedClip;

std::vector<int> run(const char* method, const Prepared& p, keyframes::Params params, double* seconds) {
  const double start = cpu_seconds();
  std::vector<int> keys = keyframes::select(method, p.input(), params);
  if (seconds) *seconds = cpu_seconds() - start;
  return keys;
}

struct SelectSummary {
  std::vector<double> paper_ratio, pos_ratio, pos_variant_ratio, exact_pos_ratio, exact_pos_variant_ratio;
  double nearopt_s = 0, optimal_s = 0;
  long long frames = 0;
};

void select_row(const Prepared& p, int exact_pos_frames, SelectSummary& s) {
  keyframes::Params params;
  const int k = static_cast<int>(run("amplitude", p, params, nullptr).size());
  params.k = k;
  double t_opt = 0, t_near = 0, t_pos = 0;
  const eval::Metrics opt = p.measure(run("optimal", p, params, &t_opt));
  const eval::Metrics near = p.measure(run("nearopt", p, params, &t_near));
  keyframes::Params pos_params = params;
  pos_params.of<keyframes::Nearopt>().position_cost = true;
  const eval::Metrics pos = p.measure(run("nearopt", p, pos_params, &t_pos));
  const eval::Metrics uni = p.measure(run("uniform", p, params, nullptr));
  const eval::Metrics amp = p.measure(run("amplitude", p, keyframes::Params{}, nullptr));
  auto ratio = [](double a, double b) { return b > 0 ? a / b : (a > 0 ? INFINITY : 1.0); };
  s.paper_ratio.push_back(ratio(near.paper_error, opt.paper_error));
  s.pos_ratio.push_back(ratio(near.pos_mean, opt.pos_mean));
  s.pos_variant_ratio.push_back(ratio(pos.pos_mean, opt.pos_mean));
  s.nearopt_s += t_near;
  s.optimal_s += t_opt;
  s.frames += p.clip.frames();
  std::string exact = "-";
  if (p.clip.frames() <= exact_pos_frames) {
    const int lmax = std::min(p.clip.frames() - 1, std::max(4 * p.clip.frames() / k, 64));
    const eval::Metrics best =
        p.measure(keyframes::exact::least_position_error_keys(p.input(), eval::Interpolation::Linear, k, lmax));
    s.exact_pos_ratio.push_back(ratio(near.pos_mean, best.pos_mean));
    s.exact_pos_variant_ratio.push_back(ratio(pos.pos_mean, best.pos_mean));
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.4f\t%.3f\t%.3f", best.pos_mean_pct, s.exact_pos_ratio.back(),
                  s.exact_pos_variant_ratio.back());
    exact = buf;
  }
  std::printf("%s\t%d\t%d\t%.4g\t%.4g\t%.3f\t%.3f\t%.3f\t%.4f\t%.4f\t%.4f\t%.4f\t%.4f\t%.2f\t%.2f\t%s\n",
              p.name.c_str(), p.clip.frames(), k, opt.paper_error, near.paper_error, s.paper_ratio.back(),
              s.pos_ratio.back(), s.pos_variant_ratio.back(), amp.pos_mean_pct, uni.pos_mean_pct, opt.pos_mean_pct,
              near.pos_mean_pct, pos.pos_mean_pct, 1e6 * t_near / p.clip.frames(), 1e6 * t_opt / p.clip.frames(),
              exact.c_str());
}

void select_header() {
  std::printf(
      "clip\tT\tK\toptimal_eq2\tnearopt_eq2\tratio_eq2\tratio_pos\tratio_pos(position)\tamplitude_pos%%\tuniform_pos%%"
      "\t"
      "optimal_pos%%\tnearopt_pos%%\tnearopt(position)_pos%%\tnearopt_us/frame\toptimal_us/frame\t"
      "exact_pos%%\tnearopt/exact_pos\tnearopt(position)/exact_pos\n");
}

void select_summary(const SelectSummary& s) {
  std::printf("# %zu clips; eq. 2 nearopt/optimal: median %.3f, 90th percentile %.3f, max %.3f\n", s.paper_ratio.size(),
              quantile(s.paper_ratio, 0.5), quantile(s.paper_ratio, 0.9), quantile(s.paper_ratio, 1.0));
  std::printf(
      "# mean position error / optimal's: nearopt median %.3f (90th %.3f); nearopt(position) median %.3f (90th %.3f)\n",
      quantile(s.pos_ratio, 0.5), quantile(s.pos_ratio, 0.9), quantile(s.pos_variant_ratio, 0.5),
      quantile(s.pos_variant_ratio, 0.9));
  if (!s.exact_pos_ratio.empty())
    std::printf(
        "# %zu short clips, mean position error / the exact least: nearopt median %.3f (90th %.3f); "
        "nearopt(position) median %.3f (90th %.3f)\n",
        s.exact_pos_ratio.size(), quantile(s.exact_pos_ratio, 0.5), quantile(s.exact_pos_ratio, 0.9),
        quantile(s.exact_pos_variant_ratio, 0.5), quantile(s.exact_pos_variant_ratio, 0.9));
  std::printf("# CPU time over all clips: nearopt %.2f us/frame, optimal %.2f us/frame\n", 1e6 * s.nearopt_s / s.frames,
              1e6 * s.optimal_s / s.frames);
}

struct BudgetSummary {
  std::vector<double> ratio;
  int missed_cm = 0;
};

void budget_rows(const Prepared& p, BudgetSummary& s) {
  const bool cm = p.clip.skeleton.unit_to_cm > 0;
  for (double tolerance : {1.0, 0.5}) {
    keyframes::Params params;
    params.of<keyframes::Budget>().budget = tolerance;
    params.of<keyframes::BudgetExact>().budget = tolerance;
    params.interpolation = eval::Interpolation::Linear;  // the exact minimum below is linear's
    double t_budget = 0;
    const std::vector<int> keys = run("budget", p, params, &t_budget);
    const double start = cpu_seconds();
    const std::vector<int> exact = keyframes::exact::fewest_keys(p.input(), eval::Interpolation::Linear, tolerance);
    const double t_exact = cpu_seconds() - start;
    const eval::Metrics m = p.measure(keys);
    const double worst = cm ? m.pos_max_cm : m.pos_max_pct;
    if (cm && tolerance == 1.0 && !(worst <= 1.0)) ++s.missed_cm;
    s.ratio.push_back(static_cast<double>(keys.size()) / static_cast<double>(exact.size()));
    std::printf("%s\t%d\t%g %s\t%zu\t%zu\t%.3f\t%.4f\t%.2f\t%.2f\n", p.name.c_str(), p.clip.frames(), tolerance,
                cm ? "cm" : "%h", keys.size(), exact.size(), s.ratio.back(), worst, 1e6 * t_budget / p.clip.frames(),
                1e3 * t_exact);
  }
}

void budget_header() {
  std::printf("clip\tT\ttolerance\tbudget_K\texact_K\tratio\tpos_max\tbudget_us/frame\texact_ms\n");
}

void budget_summary(const BudgetSummary& s) {
  std::printf(
      "# %zu cases; budget K / exact K: median %.3f, 90th percentile %.3f, max %.3f; clips with a known unit "
      "over 1 cm: %d\n",
      s.ratio.size(), quantile(s.ratio, 0.5), quantile(s.ratio, 0.9), quantile(s.ratio, 1.0), s.missed_cm);
}

// The per-channel simplifier baseline: every channel reduced on its own (eval/channel_decimate),
// one tolerance for the rotation channels (degrees) and one for the translation channels (file
// units), as a user sets one error margin per kind of curve. For each of a few translation
// tolerances (shares of the target) the rotation tolerance is bisected to the largest whose
// rebuild keeps every joint of every frame within the target (1 cm, or 1 % of height where the
// unit is unknown); the fewest channel keys over those is the baseline's count.
struct ChannelSummary {
  std::vector<double> ratio_linear, ratio_moving_linear;
};

struct ChannelBaseline {
  motion::ChannelMatrix unwrapped;
  std::vector<eval::channel_decimate::Reduction> reductions;
  std::vector<char> rotation, moving;
  motion::ForwardKinematics fk;
  motion::ClipPositions positions;
  motion::ChannelMatrix rebuilt;
  explicit ChannelBaseline(const Prepared& p)
      : unwrapped(eval::unwrap_rotation_channels(p.clip)), fk(p.clip.skeleton), rebuilt(unwrapped) {
    for (const motion::Joint& j : p.clip.skeleton.joints)
      for (const motion::ChannelKind c : j.channels) rotation.push_back(motion::is_rotation(c) ? 1 : 0);
    const int channels = static_cast<int>(unwrapped.cols());
    for (int c = 0; c < channels; ++c) {
      reductions.push_back(eval::channel_decimate::reduce(unwrapped.data() + c, p.clip.frames(), channels));
      moving.push_back(unwrapped.col(c).maxCoeff() > unwrapped.col(c).minCoeff() ? 1 : 0);
    }
  }
  // Channel keys at (rotation, translation) tolerances, and the worst joint error of the rebuild
  // in the target's unit.
  long long keys(double rotation_tol, double translation_tol, bool moving_only) const {
    long long n = 0;
    for (std::size_t c = 0; c < reductions.size(); ++c)
      if (!moving_only || moving[c])
        n += reductions[c].frames -
             eval::channel_decimate::removals(reductions[c], rotation[c] ? rotation_tol : translation_tol);
    return n;
  }
  double worst(const Prepared& p, double rotation_tol, double translation_tol) {
    const int channels = static_cast<int>(unwrapped.cols());
    for (int c = 0; c < channels; ++c) {
      const auto& r = reductions[static_cast<std::size_t>(c)];
      eval::channel_decimate::rebuild(
          unwrapped.data() + c, p.clip.frames(), channels,
          eval::channel_decimate::keys(r, rotation[static_cast<std::size_t>(c)] ? rotation_tol : translation_tol),
          rebuilt.data() + c);
    }
    fk.clip(rebuilt, positions);
    double worst = 0;
    const Eigen::Index joints = positions.cols() / 3;
    for (int t = 0; t < p.clip.frames(); ++t)
      worst =
          std::max(worst, eval::frame_position_error(positions.row(t).data(), p.positions.row(t).data(), joints).max);
    return worst;
  }
};

void channel_row(const Prepared& p, ChannelSummary& s) {
  const bool cm = p.clip.skeleton.unit_to_cm > 0;
  const double target = cm ? 1.0 / p.clip.skeleton.unit_to_cm : 0.01 * p.height;  // file units
  ChannelBaseline base(p);
  long long best = -1, best_moving = -1;
  double best_rot = 0, best_trans = 0, best_worst = 0;
  for (double share : {0.1, 0.25, 0.5, 0.75}) {
    const double trans = share * target;
    // Per axis each translation channel may be off by `trans`: along a chain of them, or √3 of
    // it in 3-D, that can exceed the target alone; such a share is skipped.
    if (!(base.worst(p, 0, trans) <= target)) continue;
    double lo = 0, hi = 1;  // degrees; lo is always a checked feasible tolerance
    while (hi < 1e4 && base.worst(p, hi, trans) <= target) {
      lo = hi;
      hi *= 2;
    }
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (base.worst(p, mid, trans) <= target ? lo : hi) = mid;
    }
    const long long n = base.keys(lo, trans, false);
    if (best < 0 || n < best) {
      best = n;
      best_moving = base.keys(lo, trans, true);
      best_rot = lo;
      best_trans = trans;
      best_worst = base.worst(p, lo, trans);
    }
  }
  keyframes::Params params;
  params.of<keyframes::Budget>().budget = 1.0;
  const auto k_linear = static_cast<long long>(run("budget", p, params, nullptr).size());
  const long long channels = p.clip.channels();
  long long moving = 0;
  for (char m : base.moving) moving += m;
  s.ratio_linear.push_back(static_cast<double>(best) / static_cast<double>(k_linear * channels));
  s.ratio_moving_linear.push_back(static_cast<double>(best_moving) / static_cast<double>(k_linear * moving));
  std::printf("%s\t%d\t%lld\t%lld\t%.4g\t%.4g\t%.4f\t%lld\t%lld\t%lld\t%lld\t%.3f\t%.3f\n", p.name.c_str(),
              p.clip.frames(), channels, moving, best_rot,
              cm ? best_trans * p.clip.skeleton.unit_to_cm : 100 * best_trans / p.height,
              cm ? best_worst * p.clip.skeleton.unit_to_cm : 100 * best_worst / p.height, best, best_moving, k_linear,
              k_linear * channels, s.ratio_linear.back(), s.ratio_moving_linear.back());
}

void channel_header() {
  std::printf(
      "clip\tT\tC\tC_moving\trot_tol_deg\ttrans_tol(cm|%%h)\tpos_max(cm|%%h)\tchannel_keys\tchannel_keys_moving\t"
      "budget_K\tK*C\tchannel/K*C\tchannel_moving/K*C_moving\n");
}

void channel_summary(const ChannelSummary& s) {
  std::printf(
      "# %zu clips; per-channel keys / whole-pose keys (linear budget K x channels): median %.3f, 90th %.3f; "
      "moving channels only: median %.3f, 90th %.3f\n",
      s.ratio_linear.size(), quantile(s.ratio_linear, 0.5), quantile(s.ratio_linear, 0.9),
      quantile(s.ratio_moving_linear, 0.5), quantile(s.ratio_moving_linear, 0.9));
}

// Cubic selection at amplitude's K: nearopt chosen for lines and measured under linear, against
// nearopt chosen for the curve (the Hermite cost) and measured under cubic; optimal under cubic
// (the DP over the same cost) beside them.
struct CubicSummary {
  std::vector<double> pos_ratio, pos_ratio_linear_keys, cost_ratio, eq2_ratio;
  double nearopt_s = 0, optimal_s = 0;
  long long frames = 0;
  int optimal_beaten_eq2 = 0;
};

void cubic_row(const Prepared& p, CubicSummary& s) {
  keyframes::Params params;
  const int k = static_cast<int>(run("amplitude", p, params, nullptr).size());
  params.k = k;
  keyframes::Params cubic = params;
  cubic.interpolation = eval::Interpolation::Cubic;
  const std::vector<int> near_linear = run("nearopt", p, params, nullptr);
  double t_near = 0, t_opt = 0;
  const std::vector<int> near_cubic = run("nearopt", p, cubic, &t_near);
  const std::vector<int> opt_cubic = run("optimal", p, cubic, &t_opt);
  const eval::Metrics lin = p.measure(near_linear);
  const eval::Metrics lin_keys_cubic = p.measure(near_linear, eval::Interpolation::Cubic);
  const eval::Metrics cub = p.measure(near_cubic, eval::Interpolation::Cubic);
  const eval::Metrics opt = p.measure(opt_cubic, eval::Interpolation::Cubic);
  const keyframes::HermiteSegmentCosts cost(
      keyframes::cubic_cost_columns(p.clip, eval::KeyValues(p.clip, eval::Interpolation::Cubic), {}), {});
  const double c_near = keyframes::nearopt::total_cost(cost, near_cubic),
               c_opt = keyframes::nearopt::total_cost(cost, opt_cubic);
  auto ratio = [](double a, double b) { return b > 0 ? a / b : (a > 0 ? INFINITY : 1.0); };
  s.pos_ratio.push_back(ratio(cub.pos_mean, lin.pos_mean));
  s.pos_ratio_linear_keys.push_back(ratio(lin_keys_cubic.pos_mean, lin.pos_mean));
  s.cost_ratio.push_back(ratio(c_near, c_opt));
  s.eq2_ratio.push_back(ratio(cub.paper_error, opt.paper_error));
  if (cub.paper_error < opt.paper_error) ++s.optimal_beaten_eq2;
  s.nearopt_s += t_near;
  s.optimal_s += t_opt;
  s.frames += p.clip.frames();
  std::printf("%s\t%d\t%d\t%.4f\t%.4f\t%.4f\t%.4f\t%.3f\t%.3f\t%.4g\t%.4g\t%.4f\t%.4f\t%.2f\t%.2f\n", p.name.c_str(),
              p.clip.frames(), k, lin.pos_mean_pct, lin_keys_cubic.pos_mean_pct, cub.pos_mean_pct, opt.pos_mean_pct,
              s.pos_ratio.back(), s.pos_ratio_linear_keys.back(), cub.paper_error, opt.paper_error, s.cost_ratio.back(),
              s.eq2_ratio.back(), 1e6 * t_near / p.clip.frames(), 1e6 * t_opt / p.clip.frames());
}

void cubic_header() {
  std::printf(
      "clip\tT\tK\tlinear_nearopt_pos%%\tsame_keys_cubic_pos%%\tcubic_nearopt_pos%%\tcubic_optimal_pos%%\t"
      "cubic/linear_pos\tsame_keys_cubic/linear_pos\tcubic_nearopt_eq2\tcubic_optimal_eq2\tnearopt/optimal_cost\t"
      "nearopt/optimal_eq2\tnearopt_us/frame\toptimal_us/frame\n");
}

void cubic_summary(const CubicSummary& s) {
  std::printf(
      "# %zu clips; mean joint-position error, cubic nearopt / linear nearopt: median %.3f, 90th %.3f, max %.3f "
      "(linear nearopt's keys rebuilt cubic: median %.3f)\n",
      s.pos_ratio.size(), quantile(s.pos_ratio, 0.5), quantile(s.pos_ratio, 0.9), quantile(s.pos_ratio, 1.0),
      quantile(s.pos_ratio_linear_keys, 0.5));
  std::printf(
      "# cubic nearopt / cubic optimal: Hermite cost median %.4f, max %.4f; measured eq. 2 median %.4f, min %.4f "
      "(%d clips where nearopt's eq. 2 is below optimal's)\n",
      quantile(s.cost_ratio, 0.5), quantile(s.cost_ratio, 1.0), quantile(s.eq2_ratio, 0.5), quantile(s.eq2_ratio, 0.0),
      s.optimal_beaten_eq2);
  std::printf("# CPU time over all clips: cubic nearopt %.2f us/frame, cubic optimal %.2f us/frame\n",
              1e6 * s.nearopt_s / s.frames, 1e6 * s.optimal_s / s.frames);
}

Prepared load(const std::string& path) {
  int first = 0;
  return Prepared(path.substr(path.find_last_of('/') + 1), analysis::analysed_frames(io::load_clip(path), false, first),
                  true);
}

// One channel of a clip over frames [first, last]: the original, and the linear and cubic
// rebuilds at the same keys (nearopt's for linear at amplitude's K), as an SVG line chart.
std::string channel_figure(const Prepared& p, int channel, int first, int last) {
  keyframes::Params params;
  params.k = static_cast<int>(run("amplitude", p, keyframes::Params{}, nullptr).size());
  const std::vector<int> keys = run("nearopt", p, params, nullptr);
  const motion::ChannelMatrix unwrapped = eval::unwrap_rotation_channels(p.clip);
  const motion::ChannelMatrix linear = eval::reconstruct(p.clip, keys, eval::Interpolation::Linear);
  const motion::ChannelMatrix cubic = eval::reconstruct(p.clip, keys, eval::Interpolation::Cubic);
  // Rebuilt rotations may differ from the stored ones by whole turns: draw them on the
  // unwrapped curve's turn.
  auto same_turn = [&](double v, int t) {
    return unwrapped(t, channel) + eval::wrap_degrees(v - unwrapped(t, channel));
  };
  double lo = INFINITY, hi = -INFINITY;
  for (int t = first; t <= last; ++t)
    for (double v : {unwrapped(t, channel), same_turn(linear(t, channel), t), same_turn(cubic(t, channel), t)}) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const double w = 900, h = 360, left = 60, right = 150, top = 30, bottom = 40;
  auto x = [&](double t) { return left + (t - first) / std::max(1, last - first) * (w - left - right); };
  auto y = [&](double v) { return top + (hi - v) / std::max(1e-9, hi - lo) * (h - top - bottom); };
  std::string svg;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" "
                "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                w, h);
  svg += buf;
  const motion::Joint* joint = nullptr;
  for (const motion::Joint& j : p.clip.skeleton.joints)
    if (channel >= j.first_channel && channel < j.first_channel + static_cast<int>(j.channels.size())) joint = &j;
  std::snprintf(
      buf, sizeof buf,
      "<text x=\"%.0f\" y=\"18\">%s, %s channel %d, frames %d-%d, %zu keys (nearopt at amplitude's K)</text>\n", left,
      p.name.c_str(), joint ? joint->name.c_str() : "?", channel, first, last, keys.size());
  svg += buf;
  for (int i = 0; i <= 4; ++i) {
    const double v = lo + (hi - lo) * i / 4.0;
    std::snprintf(
        buf, sizeof buf,
        "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"4\" y=\"%.1f\">%.1f</text>\n",
        left, w - right, y(v), y(v), y(v) + 4, v);
    svg += buf;
  }
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%.0f\">frame</text>\n", (w - right) / 2, h - 8);
  svg += buf;
  for (int key : keys) {
    if (key < first || key > last) continue;
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.0f\" y2=\"%.0f\" stroke=\"#bbb\" stroke-dasharray=\"3,3\"/>\n",
                  x(key), x(key), top, h - bottom);
    svg += buf;
  }
  struct Series {
    const char* name;
    const char* colour;
    double width;
    std::function<double(int)> value;
  };
  const Series series[] = {
      {"original", "#000", 2.5, [&](int t) { return unwrapped(t, channel); }},
      {"linear", "#d62728", 1.5, [&](int t) { return same_turn(linear(t, channel), t); }},
      {"cubic", "#1f77b4", 1.5, [&](int t) { return same_turn(cubic(t, channel), t); }},
  };
  int row = 0;
  for (const Series& s : series) {
    svg += "<polyline fill=\"none\" stroke=\"" + std::string(s.colour) + "\" stroke-width=\"" +
           std::to_string(s.width) + "\" points=\"";
    for (int t = first; t <= last; ++t) {
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x(t), y(s.value(t)));
      svg += buf;
    }
    svg += "\"/>\n";
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%.0f\" x2=\"%.0f\" y1=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"%.1f\"/><text "
                  "x=\"%.0f\" y=\"%d\">%s</text>\n",
                  w - right + 15, w - right + 40, 50 + 20 * row, 50 + 20 * row, s.colour, s.width, w - right + 45,
                  54 + 20 * row, s.name);
    svg += buf;
    ++row;
  }
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%d\" fill=\"#888\">dashed: keys</text>\n", w - right + 15,
                54 + 20 * row);
  svg += buf;
  return svg + "</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: quality_eval select [--exact-pos N] FILE... | budget FILE... | channels FILE... | cubic "
                 "FILE... | figure FILE CHANNEL FIRST LAST | synth N FRAMES\n");
    return 2;
  }
  const std::string mode = argv[1];
  try {
    if (mode == "synth") {
      const int n = std::atoi(argv[2]);
      const int frames = argc > 3 ? std::atoi(argv[3]) : 2000;
      SelectSummary s;
      BudgetSummary b;
      select_header();
      for (int i = 0; i < n; ++i)
        select_row(Prepared("synthetic-" + std::to_string(i), mocapkf::testing::cmu_like_clip(frames, 100 + i), true),
                   0, s);
      select_summary(s);
      budget_header();
      for (int i = 0; i < n; ++i)
        budget_rows(Prepared("synthetic-" + std::to_string(i), mocapkf::testing::cmu_like_clip(frames, 100 + i), true),
                    b);
      budget_summary(b);
      ChannelSummary c;
      channel_header();
      for (int i = 0; i < n; ++i)
        channel_row(Prepared("synthetic-" + std::to_string(i), mocapkf::testing::cmu_like_clip(frames, 100 + i), true),
                    c);
      channel_summary(c);
      CubicSummary q;
      cubic_header();
      for (int i = 0; i < n; ++i)
        cubic_row(Prepared("synthetic-" + std::to_string(i), mocapkf::testing::cmu_like_clip(frames, 100 + i), true),
                  q);
      cubic_summary(q);
      return 0;
    }
    int arg = 2;
    int exact_pos = 0;
    if (mode == "select" && std::string(argv[arg]) == "--exact-pos" && argc > arg + 2) {
      exact_pos = std::atoi(argv[arg + 1]);
      arg += 2;
    }
    if (mode == "select") {
      SelectSummary s;
      select_header();
      for (; arg < argc; ++arg) select_row(load(argv[arg]), exact_pos, s);
      select_summary(s);
    } else if (mode == "budget") {
      BudgetSummary b;
      budget_header();
      for (; arg < argc; ++arg) budget_rows(load(argv[arg]), b);
      budget_summary(b);
    } else if (mode == "cubic") {
      CubicSummary c;
      cubic_header();
      for (; arg < argc; ++arg) cubic_row(load(argv[arg]), c);
      cubic_summary(c);
    } else if (mode == "figure" && argc == 6) {
      // quality_eval figure FILE CHANNEL FIRST LAST: the SVG on stdout.
      const std::string svg = channel_figure(load(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
      std::fputs(svg.c_str(), stdout);
    } else if (mode == "channels") {
      ChannelSummary c;
      channel_header();
      for (; arg < argc; ++arg) channel_row(load(argv[arg]), c);
      channel_summary(c);
    } else {
      std::fprintf(stderr, "quality_eval: unknown mode %s\n", mode.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quality_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
