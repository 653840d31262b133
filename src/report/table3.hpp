#pragma once
// The statistics of the paper's Table 3 over many clips (`mocapkf compare --markdown` prints
// them): per clip, the best value of the contenders (a bound such as `optimal` is shown but
// competes with nobody); over the clips, each method's mean errors, how often it was the best and
// how often no worse than `uniform`; and the library-wide figures in cm over the clips whose
// length unit is known.
#include <string>
#include <string_view>
#include <vector>

#include "analysis/analyse.hpp"

namespace mocapkf::report {

// True for a method whose role is a bound (keyframes/methods.hpp): shown, but no contender.
bool is_bound(std::string_view method);

// The best value per metric among one clip's methods, bounds left out (+inf when none is left).
struct ClipBest {
  double paper_error;
  double pos_max_pct;
  double pos_mean_pct;
};
ClipBest best_of_contenders(const std::vector<analysis::MethodResult>& methods);

// One method over the clips.
struct MethodTotals {
  std::string method;
  bool bound = false;
  double mean_paper_error = 0.0;  // means of the per-clip values
  double mean_pos_mean_pct = 0.0;
  double mean_pos_max_pct = 0.0;
  int best_paper_error = 0;  // clips where it is the best contender (ties count for each)
  int best_pos_mean = 0;
  int le_uniform_paper = 0;  // clips where its value is ≤ uniform's (uniform's own: every clip)
  int le_uniform_mean = 0;
  int le_uniform_max = 0;
};

struct CompareSummary {
  int clips = 0;             // clips analysed with exactly the methods asked for
  bool has_uniform = false;  // the le_uniform_* counts mean something
  std::vector<MethodTotals> methods;
};

// Over the clips whose methods are exactly `methods`, in that order; other clips are left out.
CompareSummary summarise_methods(const std::vector<const analysis::ClipAnalysis*>& clips,
                                 const std::vector<std::string>& methods);

// One method over the clips whose length unit is known. Clips' p99s do not combine exactly, so
// the worst clip's (an upper bound on the p99 over all frames) and their frame-weighted mean are
// given, as in the index's summary views (db/schema.cpp, migration 3); the share within 1 cm is exact.
struct LibraryTotals {
  std::string method;
  long long clips = 0;
  long long frames = 0;
  long long keys = 0;
  long long within_1cm = 0;  // frames whose worst joint is within 1 cm
  double max_cm = 0.0;
  double worst_p99_cm = 0.0;
  double p99_frames_cm = 0.0;  // Σ p99 · frames

  double ratio_pct() const { return 100.0 * static_cast<double>(keys) / static_cast<double>(frames); }
  double weighted_p99_cm() const { return p99_frames_cm / static_cast<double>(frames); }
  double within_1cm_pct() const { return 100.0 * static_cast<double>(within_1cm) / static_cast<double>(frames); }
};

struct LibraryFigures {
  std::vector<LibraryTotals> methods;  // one per method asked for
  int unknown_unit = 0;                // clips left out: their length unit is unknown
};

// Over the clips whose methods are exactly `methods`, in that order.
LibraryFigures library_figures(const std::vector<const analysis::ClipAnalysis*>& clips,
                               const std::vector<std::string>& methods);

}  // namespace mocapkf::report
