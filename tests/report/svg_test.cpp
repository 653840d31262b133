// report/: the feature-curve plot (the paper's Fig. 2) and the key-pose strip, read back as text.
#include <gtest/gtest.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analyse.hpp"
#include "report/svg.hpp"
#include "support/rigs.hpp"

namespace {

using namespace mocapkf;
using mocapkf::testing::knee_bend_clip;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST(Svg, EscapesTheFiveCharactersThatBreakMarkup) {
  EXPECT_EQ(report::xml_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  EXPECT_EQ(report::xml_escape("01_01.bvh"), "01_01.bvh");
}

TEST(Svg, TheCurvePlotDrawsOneCirclePerCandidateAndOneAsteriskPerKeyFrame) {
  const motion::Clip clip = knee_bend_clip(121, 40);
  analysis::AnalysisOptions options;
  options.keep_curve = true;
  options.params.k = 9;
  const analysis::ClipAnalysis a = analysis::analyse_clip(clip, options);
  report::CurvePlotOptions plot;
  plot.title = "knee <bend> & co";
  const std::string svg = report::feature_curve_svg(a, 0, clip.frame_time, plot);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(svg, "<svg "), 1u);
  EXPECT_EQ(count(svg, "</svg>"), 1u);
  EXPECT_NE(svg.find(">knee &lt;bend&gt; &amp; co</text>"), std::string::npos);
  EXPECT_NE(svg.find("amplitude: 9 key frames of 121 (7.44 %), 7 candidates"), std::string::npos);
  // Candidates 0, 20, ..., 120 (seven circles; the legend's circle has no stroke width 1.4), and
  // the nine key frames plus the legend's asterisk.
  EXPECT_EQ(count(svg, "r=\"5\" fill=\"none\" stroke=\"#1f3fb4\" stroke-width=\"1.4\""), 7u);
  EXPECT_EQ(count(svg, "stroke=\"#d62728\" stroke-width=\"1.8\""), 10u);
  EXPECT_EQ(count(svg, "<polyline"), 2u);  // the PCA curve and its Lowess
  plot.with_distances = true;
  EXPECT_EQ(count(report::feature_curve_svg(a, 0, clip.frame_time, plot), "<polyline"), 2u + 9u);
  EXPECT_THROW(report::feature_curve_svg(a, a.methods.size(), clip.frame_time, plot), std::invalid_argument);
}

std::string strip_of(const motion::Clip& clip, const std::vector<int>& frames, const std::string& title) {
  const std::vector<report::Pose> poses = report::clip_poses(clip, frames);
  report::PoseStripOptions options;
  options.title = title;
  return report::key_poses_svg(report::parents_of(clip.skeleton), poses, report::side_camera(poses), options);
}

TEST(Svg, TheKeyPoseStripDrawsEachKeyWithItsFrameAndTime) {
  const motion::Clip clip = knee_bend_clip(121, 40);  // 120 fps
  const std::string svg = strip_of(clip, {0, 60, 120}, "three poses");
  EXPECT_EQ(count(svg, "<g class=\"pose\""), 3u);
  EXPECT_NE(svg.find(">0 · 0.00 s</text>"), std::string::npos);
  EXPECT_NE(svg.find(">60 · 0.50 s</text>"), std::string::npos);
  EXPECT_NE(svg.find(">120 · 1.00 s</text>"), std::string::npos);
  EXPECT_NE(svg.find(">three poses</text>"), std::string::npos);
  // One relative line ("l") per bone: every joint but the root has a parent; a chain of bones is
  // one run of "l"s, so only the root and the branch points start a subpath ("M").
  const std::size_t bones = clip.skeleton.joints.size() - 1;
  const std::size_t first = svg.find("<g class=\"pose\"");
  const std::string figure = svg.substr(first, svg.find("</g>", first) - first);
  const std::size_t d = figure.find(" d=\"");
  ASSERT_NE(d, std::string::npos);
  const std::string path = figure.substr(d, figure.find('"', d + 4) - d);
  EXPECT_EQ(count(path, "l"), bones);
  std::size_t branches = 1;  // the root's subpath, plus one per child after a joint's first
  std::vector<int> children(clip.skeleton.joints.size(), 0);
  for (const auto& j : clip.skeleton.joints)
    if (j.parent >= 0) ++children[static_cast<std::size_t>(j.parent)];
  for (int c : children) branches += c > 1 ? static_cast<std::size_t>(c - 1) : 0;
  EXPECT_EQ(count(path, "M"), branches);
}

TEST(Svg, EveryKeyOfALongListGetsItsOwnFigure) {
  const motion::Clip clip = knee_bend_clip(121, 40);
  std::vector<int> keys;
  for (int f = 0; f <= 120; f += 4) keys.push_back(f);  // 31 keys
  const std::string svg = strip_of(clip, keys, "all keys");
  EXPECT_EQ(count(svg, "<g class=\"pose\""), 31u);
  for (int f : keys) EXPECT_NE(svg.find("data-frame=\"" + std::to_string(f) + "\""), std::string::npos) << f;
  EXPECT_EQ(svg.find("data-frame=\"2\""), std::string::npos);
}

}  // namespace
