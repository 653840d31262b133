// The Table-3 statistics of `compare --markdown` (report/table3.hpp) on hand-made clips whose
// sums, bests and ties are worked out by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "report/table3.hpp"

using namespace mocapkf;

namespace {

struct M {
  const char* method;
  double paper, mean_pct, max_pct, max_cm, p99_cm;
  std::optional<int> within;
};

analysis::ClipAnalysis clip(int frames, int k, std::initializer_list<M> methods) {
  analysis::ClipAnalysis c;
  c.frames = c.file_frames = frames;
  for (const M& m : methods) {
    analysis::MethodResult r;
    r.method = m.method;
    r.metrics.frames = frames;
    r.metrics.k = k;
    r.metrics.paper_error = m.paper;
    r.metrics.pos_mean_pct = m.mean_pct;
    r.metrics.pos_max_pct = m.max_pct;
    r.metrics.pos_max_cm = m.max_cm;
    r.metrics.pos_p99_cm = m.p99_cm;
    r.metrics.frames_within_1cm = m.within;
    c.methods.push_back(r);
  }
  return c;
}

const double nan = std::nan("");
const std::vector<std::string> kMethods{"amplitude", "uniform", "optimal"};

// A and B have a known unit, C does not; D was analysed with other methods and is left out.
const analysis::ClipAnalysis A = clip(
    100, 10, {{"amplitude", 4, 2, 6, 3, 2, 80}, {"uniform", 5, 1, 6, 3.5, 2.5, 70}, {"optimal", 3, 3, 7, 4, 1, 90}});
const analysis::ClipAnalysis B = clip(
    300, 20, {{"amplitude", 2, 3, 5, 10, 4, 150}, {"uniform", 1, 3, 4, 8, 5, 200}, {"optimal", 0.5, 2, 4, 8, 3, 250}});
const analysis::ClipAnalysis C = clip(50, 5,
                                      {{"amplitude", 6, 1, 2, nan, nan, std::nullopt},
                                       {"uniform", 6, 2, 3, nan, nan, std::nullopt},
                                       {"optimal", 5, 1, 1, nan, nan, std::nullopt}});
const analysis::ClipAnalysis D = clip(10, 2, {{"amplitude", 1, 1, 1, 1, 1, 10}});
const std::vector<const analysis::ClipAnalysis*> kClips{&A, &B, &C, &D};

}  // namespace

TEST(Table3, BoundsAreNoContenders) {
  EXPECT_TRUE(report::is_bound("optimal"));
  EXPECT_TRUE(report::is_bound("budget-exact"));
  EXPECT_FALSE(report::is_bound("amplitude"));
  EXPECT_FALSE(report::is_bound("nearopt"));
  const report::ClipBest best = report::best_of_contenders(A.methods);
  EXPECT_EQ(best.paper_error, 4);  // optimal's 3 does not count
  EXPECT_EQ(best.pos_max_pct, 6);
  EXPECT_EQ(best.pos_mean_pct, 1);
}

TEST(Table3, SummaryCountsMeansBestsAndNoWorseThanUniform) {
  const report::CompareSummary s = report::summarise_methods(kClips, kMethods);
  EXPECT_EQ(s.clips, 3);
  EXPECT_TRUE(s.has_uniform);
  ASSERT_EQ(s.methods.size(), 3u);
  const report::MethodTotals& amp = s.methods[0];
  EXPECT_EQ(amp.method, "amplitude");
  EXPECT_FALSE(amp.bound);
  EXPECT_DOUBLE_EQ(amp.mean_paper_error, 4.0);       // (4 + 2 + 6) / 3
  EXPECT_DOUBLE_EQ(amp.mean_pos_mean_pct, 2.0);      // (2 + 3 + 1) / 3
  EXPECT_DOUBLE_EQ(amp.mean_pos_max_pct, 13.0 / 3);  // (6 + 5 + 2) / 3
  EXPECT_EQ(amp.best_paper_error, 2);                // A, and C in a tie
  EXPECT_EQ(amp.best_pos_mean, 2);                   // B in a tie, C
  EXPECT_EQ(amp.le_uniform_paper, 2);                // A, C
  EXPECT_EQ(amp.le_uniform_mean, 2);                 // B, C
  EXPECT_EQ(amp.le_uniform_max, 2);                  // A, C
  const report::MethodTotals& uni = s.methods[1];
  EXPECT_EQ(uni.best_paper_error, 2);  // B, C
  EXPECT_EQ(uni.best_pos_mean, 2);     // A, B
  EXPECT_EQ(uni.le_uniform_paper, 3);
  EXPECT_EQ(uni.le_uniform_max, 3);
  const report::MethodTotals& opt = s.methods[2];
  EXPECT_TRUE(opt.bound);
  EXPECT_EQ(opt.best_paper_error, 0);
  EXPECT_EQ(opt.best_pos_mean, 0);
  EXPECT_DOUBLE_EQ(opt.mean_paper_error, 8.5 / 3);
  EXPECT_EQ(opt.le_uniform_paper, 3);
  EXPECT_EQ(opt.le_uniform_mean, 2);
  EXPECT_EQ(opt.le_uniform_max, 2);
}

TEST(Table3, WithoutUniformThereIsNoComparisonWithIt) {
  const analysis::ClipAnalysis e = clip(10, 2, {{"amplitude", 1, 1, 1, 1, 1, 5}, {"optimal", 1, 1, 1, 1, 1, 5}});
  const report::CompareSummary s = report::summarise_methods({&e}, {"amplitude", "optimal"});
  EXPECT_EQ(s.clips, 1);
  EXPECT_FALSE(s.has_uniform);
  EXPECT_EQ(s.methods[0].le_uniform_paper, 0);
  EXPECT_TRUE(report::summarise_methods({}, kMethods).clips == 0);
}

TEST(Table3, LibraryFiguresAreOverClipsWithAKnownUnit) {
  const report::LibraryFigures f = report::library_figures(kClips, kMethods);
  EXPECT_EQ(f.unknown_unit, 1);  // C; D is not one of these clips at all
  ASSERT_EQ(f.methods.size(), 3u);
  const report::LibraryTotals& amp = f.methods[0];
  EXPECT_EQ(amp.clips, 2);
  EXPECT_EQ(amp.frames, 400);
  EXPECT_EQ(amp.keys, 30);
  EXPECT_DOUBLE_EQ(amp.ratio_pct(), 7.5);
  EXPECT_DOUBLE_EQ(amp.max_cm, 10);
  EXPECT_DOUBLE_EQ(amp.worst_p99_cm, 4);
  EXPECT_DOUBLE_EQ(amp.weighted_p99_cm(), 3.5);  // (2 · 100 + 4 · 300) / 400
  EXPECT_DOUBLE_EQ(amp.within_1cm_pct(), 57.5);  // 230 / 400
  const report::LibraryTotals& uni = f.methods[1];
  EXPECT_DOUBLE_EQ(uni.max_cm, 8);
  EXPECT_DOUBLE_EQ(uni.worst_p99_cm, 5);
  EXPECT_DOUBLE_EQ(uni.weighted_p99_cm(), 4.375);  // (2.5 · 100 + 5 · 300) / 400
  EXPECT_DOUBLE_EQ(uni.within_1cm_pct(), 67.5);
  EXPECT_DOUBLE_EQ(f.methods[2].within_1cm_pct(), 85.0);
  EXPECT_DOUBLE_EQ(f.methods[2].weighted_p99_cm(), 2.5);
}
