// The measurements behind docs/animation.md's budget tables: not a benchmark, a report. Per clip
// and tolerance (1 and 0.5 cm, or % of height where the unit is unknown) one TSV row: the keys of
// linear budget, cubic budget and the cubic exact minimum (budget-exact), and their ratios; then
// the medians, 90th percentiles and maxima.
//   cubic_eval FILE...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "analysis/analyse.hpp"
#include "eval/metrics.hpp"
#include "io/load.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/methods.hpp"
#include "support/report.hpp"

using namespace mocapkf;

namespace {

using bench::cpu_seconds;
using bench::quantile;
using Prepared = bench::NamedClip;

struct Summary {
  std::vector<double> over_linear[2], over_exact[2];  // per tolerance (1, 0.5)
  int over_tolerance = 0;
};

void rows(const Prepared& p, Summary& s) {
  const bool cm = p.clip.skeleton.unit_to_cm > 0;
  int i = 0;
  for (double tolerance : {1.0, 0.5}) {
    keyframes::Params params;
    params.of<keyframes::Budget>().budget = tolerance;
    params.interpolation = eval::Interpolation::Linear;
    double start = cpu_seconds();
    const std::vector<int> linear = keyframes::select("budget", p.input(), params);
    const double t_linear = cpu_seconds() - start;
    params.interpolation = eval::Interpolation::Cubic;
    start = cpu_seconds();
    const std::vector<int> cubic = keyframes::select("budget", p.input(), params);
    const double t_cubic = cpu_seconds() - start;
    start = cpu_seconds();
    const std::vector<int> exact = keyframes::exact::fewest_keys(p.input(), eval::Interpolation::Cubic, tolerance);
    const double t_exact = cpu_seconds() - start;
    const eval::Metrics m = eval::measure(p.clip, p.positions, cubic, eval::Interpolation::Cubic, p.height);
    const double worst = cm ? m.pos_max_cm : m.pos_max_pct;
    if (!(worst <= tolerance)) ++s.over_tolerance;
    const double over_linear = static_cast<double>(cubic.size()) / static_cast<double>(linear.size());
    const double over_exact = static_cast<double>(cubic.size()) / static_cast<double>(exact.size());
    s.over_linear[i].push_back(over_linear);
    s.over_exact[i].push_back(over_exact);
    std::printf("%s\t%d\t%g %s\t%zu\t%zu\t%zu\t%.3f\t%.3f\t%.4f\t%.2f\t%.2f\t%.1f\n", p.name.c_str(), p.clip.frames(),
                tolerance, cm ? "cm" : "%h", linear.size(), cubic.size(), exact.size(), over_linear, over_exact, worst,
                1e6 * t_linear / p.clip.frames(), 1e6 * t_cubic / p.clip.frames(), 1e3 * t_exact);
    ++i;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cubic_eval FILE...\n");
    return 2;
  }
  try {
    Summary s;
    std::printf(
        "clip\tT\ttolerance\tlinear_K\tcubic_K\tcubic_exact_K\tcubic/linear\tcubic/exact\tcubic_pos_max\t"
        "linear_us/frame\tcubic_us/frame\texact_ms\n");
    for (int arg = 1; arg < argc; ++arg) {
      const std::string path = argv[arg];
      int first = 0;
      rows(Prepared(path.substr(path.find_last_of('/') + 1),
                    analysis::analysed_frames(io::load_clip(path), false, first), false),
           s);
    }
    const char* names[2] = {"1", "0.5"};
    for (int i = 0; i < 2; ++i)
      std::printf(
          "# tolerance %s: %zu clips; cubic K / linear K median %.3f, 90th percentile %.3f, max %.3f; cubic K / "
          "cubic exact K median %.3f, max %.3f\n",
          names[i], s.over_linear[i].size(), quantile(s.over_linear[i], 0.5), quantile(s.over_linear[i], 0.9),
          quantile(s.over_linear[i], 1.0), quantile(s.over_exact[i], 0.5), quantile(s.over_exact[i], 1.0));
    std::printf("# cases over the tolerance: %d\n", s.over_tolerance);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cubic_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
