// Synthetic libraries: CMU-like lengths, clips that stay continuous and make key-frame extraction
// work, the AMC writer, and libraries that are byte-identical for a seed whatever the threads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "analysis/analyse.hpp"
#include "batch/synth_library.hpp"
#include "io/amc_writer.hpp"
#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"
#include "labels/labels.hpp"
#include "motion/fk.hpp"
#include "support/db_fixtures.hpp"
#include "synth/synth.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mocapkf;

const std::string kData = MOCAPKF_TEST_DATA;

const synth::SourceSet& cmu_mb_sources() {
  static const synth::SourceSet set = batch::load_largest_source_set(kData + "/cmu_mb");
  return set;
}

const synth::SourceSet& amc_sources() {
  static const synth::SourceSet set =
      batch::load_source_set(batch::source_files(kData + "/cmu_asfamc", motion::Format::AsfAmc));
  return set;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- plan ----

TEST(SynthPlan, LengthsAreLongTailedLikeCmuAndSumToTheTotal) {
  // CMU's BVH release: 2,534 clips, ≈ 4.25 M frames; lengths from a few hundred to several thousand.
  const auto plan = synth::plan_library(2534, 4'250'000, 1);
  ASSERT_EQ(plan.size(), 2534u);
  std::vector<int> lengths;
  for (const auto& r : plan) lengths.push_back(r.frames);
  std::sort(lengths.begin(), lengths.end());
  const double sum = std::accumulate(lengths.begin(), lengths.end(), 0.0);
  EXPECT_NEAR(sum, 4'250'000.0, 0.001 * 4'250'000.0);
  const int median = lengths[lengths.size() / 2];
  const int p95 = lengths[lengths.size() * 95 / 100];
  EXPECT_GE(median, 1000);
  EXPECT_LE(median, 1500);
  EXPECT_GT(p95, 3000);
  EXPECT_GE(lengths.front(), 150);  // min 200 before rescaling by ≈ 1
  EXPECT_GT(lengths.back(), 6000);  // a real tail
}

TEST(SynthPlan, DeterministicForASeed) {
  const auto a = synth::plan_library(50, 0, 7);
  const auto b = synth::plan_library(50, 0, 7);
  const auto c = synth::plan_library(50, 0, 8);
  int same_as_other_seed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].frames, b[i].frames);
    EXPECT_EQ(a[i].seed, b[i].seed);
    same_as_other_seed += a[i].frames == c[i].frames;
  }
  EXPECT_LT(same_as_other_seed, 5);
}

// ---- names and assignment ----

TEST(SynthNames, KnownFirstThenMadeUpSubjects) {
  const auto names = batch::synthetic_trial_names(34, {"01_01", "01_02", "05_06"});
  ASSERT_EQ(names.size(), 34u);
  EXPECT_EQ(names[0], "01_01");
  EXPECT_EQ(names[2], "05_06");
  EXPECT_EQ(names[3], "200_01");
  EXPECT_EQ(names[32], "200_30");
  EXPECT_EQ(names[33], "201_01");
  EXPECT_EQ(batch::synthetic_trial_names(2, {"01_01", "01_02", "05_06"}).size(), 2u);
}

TEST(SynthNames, SubjectOrderIsNumeric) {
  const auto sorted = batch::in_subject_order({"10_01", "102_01", "x", "01_10", "01_02", "09_01"});
  EXPECT_EQ(sorted, (std::vector<std::string>{"01_02", "01_10", "09_01", "10_01", "102_01", "x"}));
}

TEST(SynthNames, EveryCmuNamedClipHasACmuDescription) {
  const labels::Labeler labeler = labels::Labeler::builtin();
  std::vector<std::string> cmu;
  for (const auto& [trial, _] : labeler.cmu_index().trials()) cmu.push_back(trial);
  ASSERT_EQ(cmu.size(), 2435u);  // the bundled CMU index
  const auto names = batch::synthetic_trial_names(2534, batch::in_subject_order(cmu));
  EXPECT_EQ(names.front(), "01_01");
  EXPECT_EQ(names[2434], "144_34");  // CMU's last trial
  EXPECT_EQ(names[2435], "200_01");
  for (int i : {0, 100, 1000, 2434}) {
    const std::string& n = names[static_cast<std::size_t>(i)];
    const labels::Label label = labeler.label(n.substr(0, n.find('_')) + "/" + n + ".bvh");
    EXPECT_EQ(label.trial, n);
    EXPECT_FALSE(label.description.empty()) << n;
  }
  EXPECT_EQ(labeler.label("01/01_01.bvh").description, "playground - forward jumps, turn around");
}

TEST(SynthAssign, ExactSharesShuffledBySeed) {
  const auto kinds = batch::assign_sources(100, 0.25, {0.10, 0.05}, 3);
  // 25 AMC; of the 75 BVH clips round(7.5) = 8 second-skeleton and round(3.75) = 4 third, 63 main.
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), -1), 25);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), 1), 8);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), 2), 4);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), 0), 63);
  EXPECT_EQ(kinds, batch::assign_sources(100, 0.25, {0.10, 0.05}, 3));
  EXPECT_NE(kinds, batch::assign_sources(100, 0.25, {0.10, 0.05}, 4));
  EXPECT_FALSE(std::is_sorted(kinds.begin(), kinds.end()));
  const auto none = batch::assign_sources(10, 0.0, {}, 1);
  EXPECT_EQ(std::count(none.begin(), none.end(), 0), 10);
}

// ---- sources ----

TEST(SynthSources, CmuMbFolderGivesItsMotionCutAtGlitches) {
  const auto& set = cmu_mb_sources();
  // 01_01 whole (2752 lines minus its T-pose). 05_06 (885 frames, no T-pose) has eleven frames
  // where a joint jumps more than 15 heights/s (2.99 units per frame at its height of 23.88):
  // 121, 128, 146, 156, 165, 175, 192, 267, 432, 459, 466; of the pieces between them those of
  // 30+ frames are [0,121), [192,267), [267,432) and [466,885). The 1-frame rest pose gives none.
  ASSERT_EQ(set.clips.size(), 5u);
  const std::vector<int> frames{2751, 121, 75, 165, 419};
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(set.clips[i].frames(), frames[i]) << i;
  EXPECT_EQ(set.clips[4].source.substr(set.clips[4].source.size() - 15), " frames 466-884");
  EXPECT_EQ(set.rotations.size(), 5u);
  ASSERT_EQ(set.tpose.size(), 96u);
  EXPECT_DOUBLE_EQ(set.tpose[0], 9.3722);  // 01_01's frame 0
  EXPECT_DOUBLE_EQ(set.tpose[9], -17.0);
}

TEST(SynthSources, SplitAtAHandMadeGlitch) {
  int first = 0;
  motion::Clip clip = analysis::analysed_frames(io::load_clip(kData + "/cmu_mb/01_01.bvh"), false, first);
  ASSERT_EQ(clip.frames(), 2751);
  EXPECT_EQ(synth::split_at_glitches(clip).size(), 1u);  // 01_01 peaks at 4.4 heights/s
  // Teleport the root by 10 units (≈ 47 heights/s at 120 fps) from frame 1000 on, and for
  // frames 2000–2009 only: pieces [0,1000), [1000,2000), [2010,2751) — [2000,2010) is too short.
  clip.values.block(1000, 0, 1751, 1).array() += 10.0;
  clip.values.block(2000, 2, 10, 1).array() += 10.0;
  const auto pieces = synth::split_at_glitches(clip, 15.0, 30);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].frames(), 1000);
  EXPECT_EQ(pieces[1].frames(), 1000);
  EXPECT_EQ(pieces[2].frames(), 741);
  EXPECT_EQ(pieces[1].values(0, 0), clip.values(1000, 0));
  EXPECT_EQ(pieces[2].values(0, 2), clip.values(2010, 2));
}

TEST(SynthSources, AnglesMadeContinuousKeepEveryRotation) {
  // Frame 1 of a ZYX joint written as the equivalent triple (a + 180, 180 − b, c + 180) and
  // frame 2 shifted by whole turns: both come back next to frame 0's angles.
  motion::Clip clip = io::load_clip(kData + "/cmu_mb/01_01.bvh");
  motion::Clip three = motion::select_frames(clip, {10, 11, 12});
  const int c = 24;  // RightUpLeg Zrotation Yrotation Xrotation
  const double z = three.values(1, c), y = three.values(1, c + 1), x = three.values(1, c + 2);
  three.values(1, c) = z + 180.0;
  three.values(1, c + 1) = 180.0 - y;
  three.values(1, c + 2) = x + 180.0;
  three.values(2, c) += 360.0;
  three.values(2, c + 2) -= 720.0;
  const motion::ClipPositions before = motion::forward_kinematics(three);
  synth::make_angles_continuous(three);
  EXPECT_NEAR(three.values(1, c), z, 1e-9);
  EXPECT_NEAR(three.values(1, c + 1), y, 1e-9);
  EXPECT_NEAR(three.values(1, c + 2), x, 1e-9);
  EXPECT_NEAR(three.values(2, c), clip.values(12, c), 1e-9);
  EXPECT_NEAR(three.values(2, c + 2), clip.values(12, c + 2), 1e-9);
  EXPECT_LE((motion::forward_kinematics(three) - before).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(SynthSources, DifferentSkeletonsAreRefused) {
  EXPECT_THROW(batch::load_source_set({kData + "/cmu_mb/01_01.bvh", kData + "/cmu_daz/02_03.bvh"}), std::runtime_error);
  synth::SourceSet empty;
  EXPECT_THROW(synth::check_sources(empty), std::invalid_argument);
}

// ---- one clip ----

TEST(SynthClip, FramesTposeAndDeterminism) {
  const synth::ClipRecipe recipe{1500, 42};
  const motion::Clip a = synth::synthesize_clip(cmu_mb_sources(), recipe, true);
  const motion::Clip b = synth::synthesize_clip(cmu_mb_sources(), recipe, true);
  ASSERT_EQ(a.frames(), 1501);
  ASSERT_EQ(a.channels(), 96);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, synth::synthesize_clip(cmu_mb_sources(), {1500, 43}, true).values);
  EXPECT_DOUBLE_EQ(a.frame_time, cmu_mb_sources().clips[0].frame_time);
  EXPECT_TRUE(motion::has_inserted_tpose(a));
  // Frame 0: the sources' T-pose rotations at frame 1's root position.
  for (int c = 3; c < 96; ++c) EXPECT_EQ(a.values(0, c), cmu_mb_sources().tpose[static_cast<std::size_t>(c)]) << c;
  for (int c = 0; c < 3; ++c) EXPECT_EQ(a.values(0, c), a.values(1, c));
  EXPECT_EQ(synth::synthesize_clip(cmu_mb_sources(), recipe, false).frames(), 1500);
}

TEST(SynthClip, ConstantChannelsStayExactAndMotionStaysContinuous) {
  const auto& set = cmu_mb_sources();
  const motion::Clip clip = synth::synthesize_clip(set, {6000, 5}, false);  // several segments and cross-fades
  // Largest per-frame step of the root's horizontal position in the sources.
  double source_path_step = 0;
  std::vector<bool> constant(96, true);
  for (const auto& s : set.clips)
    for (int t = 1; t < s.frames(); ++t) {
      for (int c : {0, 2}) source_path_step = std::max(source_path_step, std::abs(s.values(t, c) - s.values(t - 1, c)));
      for (int c = 3; c < 96; ++c) {
        if (s.values(t, c) != set.clips[0].values(0, c)) constant[static_cast<std::size_t>(c)] = false;
      }
    }
  int constant_columns = 0;
  for (int c = 3; c < 96; ++c) {
    if (!constant[static_cast<std::size_t>(c)]) continue;
    ++constant_columns;
    EXPECT_TRUE((clip.values.col(c).array() == set.clips[0].values(0, c)).all()) << "column " << c;
  }
  EXPECT_GE(constant_columns, 6);  // e.g. LHipJoint, RHipJoint: 3 zeros each in CMU MB files
  double path_step = 0;
  for (int t = 1; t < clip.frames(); ++t)
    for (int c : {0, 2}) path_step = std::max(path_step, std::abs(clip.values(t, c) - clip.values(t - 1, c)));
  // Replay at ≤ 1.25 × 1.15 speed; a cut without the path shift would jump by metres.
  EXPECT_LE(path_step, 1.5 * source_path_step + 0.05);

  // Joint positions move no faster than in the sources (time warp ≤ 1.44×, plus the cross-fades
  // and blends); an angle blended the long way round would swing a limb across the body.
  const auto largest_joint_step = [](const motion::Clip& c) {
    const motion::ClipPositions p = motion::forward_kinematics(c);
    double step = 0;
    for (int t = 1; t < c.frames(); ++t)
      for (Eigen::Index j = 0; j < p.cols(); j += 3)
        step = std::max(step, (p.row(t).segment<3>(j) - p.row(t - 1).segment<3>(j)).norm());
    return step;
  };
  double source_joint_step = 0;
  for (const auto& s : set.clips) source_joint_step = std::max(source_joint_step, largest_joint_step(s));
  const double joint_step = largest_joint_step(clip);
  EXPECT_LE(joint_step, 1.5 * source_joint_step);
}

TEST(SynthClip, KeyFrameExtractionDoesRealWork) {
  const motion::Clip clip = synth::synthesize_clip(cmu_mb_sources(), {1800, 11}, true);
  analysis::AnalysisOptions options;
  options.keep_curve = true;
  const analysis::ClipAnalysis a = analysis::analyse_clip(clip, options);
  EXPECT_EQ(a.first_frame, 1);
  EXPECT_EQ(a.frames, 1800);
  const auto amplitude =
      std::find_if(a.methods.begin(), a.methods.end(), [](const auto& m) { return m.method == "amplitude"; });
  ASSERT_NE(amplitude, a.methods.end());
  EXPECT_GT(amplitude->metrics.ratio_pct, 1.0);
  EXPECT_LT(amplitude->metrics.ratio_pct, 15.0);
  // Not flat: the smoothed curve swings by a good part of its own range, with many extrema.
  const Eigen::VectorXd& c = a.curve.smoothed;
  ASSERT_EQ(c.size(), 1800);
  const double mean = c.mean();
  const double sd = std::sqrt((c.array() - mean).square().mean());
  EXPECT_GT(sd, 0.1 * (c.maxCoeff() - c.minCoeff()));
  EXPECT_GT(c.maxCoeff() - c.minCoeff(), 1e-3);
  EXPECT_GT(a.curve.candidates.size(), 20u);
}

TEST(SynthClip, CmuBvhBytesPerFrameLikeCmu) {
  // CMU's cgspeed BVH files hold ≈ 717 bytes per frame (96 values, 4 decimals).
  const motion::Clip clip = synth::synthesize_clip(cmu_mb_sources(), {3000, 3}, true);
  std::ostringstream out;
  io::BvhWriteOptions options;
  options.decimals = 4;
  io::write_bvh(clip, out, options);
  const std::string text = out.str();
  const auto motion = text.find("MOTION");
  const double per_frame = double(text.size() - motion) / clip.frames();
  EXPECT_GT(per_frame, 650);
  EXPECT_LT(per_frame, 800);
}

// ---- AMC writer ----

TEST(AmcWriter, RoundTripsValuesToTheWrittenPrecisionAndFk) {
  const fs::path asf = kData + "/cmu_asfamc/09-run.asf";
  const motion::Skeleton skeleton = io::read_asf(asf);
  const motion::Clip original = io::read_amc(kData + "/cmu_asfamc/09_06-run.amc", skeleton);
  ASSERT_EQ(original.frames(), 141);
  for (int decimals : {6, 4}) {
    std::ostringstream out;
    io::AmcWriteOptions options;
    options.decimals = decimals;
    io::write_amc(original, out, options);
    const std::string text = out.str();
    const motion::Clip back = io::parse_amc(text, "written.amc", skeleton);
    ASSERT_EQ(back.frames(), original.frames());
    EXPECT_TRUE(back.warnings.empty());
    const double half_unit = 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9);
    EXPECT_LE((back.values - original.values).cwiseAbs().maxCoeff(), half_unit + 1e-12) << decimals;
    const motion::ClipPositions p = motion::forward_kinematics(original);
    const motion::ClipPositions q = motion::forward_kinematics(back);
    // ~60 units of limb chain × a rounding of ≤ 0.5·10^-d degrees per angle.
    EXPECT_LE((p - q).cwiseAbs().maxCoeff(), decimals == 6 ? 1e-4 : 1e-2) << decimals;
  }
}

TEST(AmcWriter, LayoutLikeACmuFile) {
  const fs::path dir = kData + "/cmu_asfamc";
  const motion::Skeleton skeleton = io::read_asf(dir / "09-run.asf");
  const motion::Clip original = io::read_amc(dir / "09_06-run.amc", skeleton);
  std::ostringstream out;
  io::write_amc(original, out);
  std::istringstream written(out.str());
  std::vector<std::string> lines;
  for (std::string line; std::getline(written, line);) lines.push_back(line);
  // The CMU file: a '#!OML' comment, then the same keyword, frame and bone lines.
  std::istringstream cmu(file_bytes(dir / "09_06-run.amc"));
  int cmu_lines = 0;
  for (std::string line; std::getline(cmu, line);) cmu_lines += !line.empty() && line[0] != '#';
  EXPECT_EQ(static_cast<int>(lines.size()), cmu_lines);
  EXPECT_EQ(static_cast<int>(lines.size()), 2 + 141 * (1 + 29));  // root + 28 bones with dofs
  EXPECT_EQ(lines[0], ":FULLY-SPECIFIED");
  EXPECT_EQ(lines[1], ":DEGREES");
  EXPECT_EQ(lines[2], "1");
  EXPECT_EQ(lines[3], "root 0.091779 17.111300 -36.228100 4.688540 2.371720 2.119600");
  EXPECT_EQ(lines[2 + 30 * 140], "141");
  // Lines of constant -9.54166e-15 are written as plain zeros.
  EXPECT_NE(std::find(lines.begin(), lines.end(), "rclavicle 0.000000 0.000000"), lines.end());
}

TEST(AmcWriter, RefusesNamesAnAmcCannotHold) {
  motion::Clip clip = io::read_amc(kData + "/cmu_asfamc/09_06-run.amc", io::read_asf(kData + "/cmu_asfamc/09-run.asf"));
  std::ostringstream out;
  for (const char* bad : {"12", "", "has space", ":keyword", "a#b"}) {
    motion::Clip c = clip;
    c.skeleton.joints[static_cast<std::size_t>(c.skeleton.find("lfemur"))].name = bad;
    EXPECT_THROW(io::write_amc(c, out), std::invalid_argument) << bad;
  }
  io::AmcWriteOptions options;
  options.decimals = 13;
  EXPECT_THROW(io::write_amc(clip, out, options), std::invalid_argument);
}

TEST(SynthClip, AmcClipsFromBothCmuSubjects) {
  const auto& set = amc_sources();
  ASSERT_EQ(set.clips.size(), 2u);  // 01_01 (2751 frames), 09_06-run (141)
  EXPECT_TRUE(set.tpose.empty());
  const motion::Clip clip = synth::synthesize_clip(set, {900, 9}, true);
  EXPECT_EQ(clip.frames(), 900);  // AMC sources have no T-pose to insert
  EXPECT_EQ(clip.format, motion::Format::AsfAmc);
  std::ostringstream out;
  io::write_amc(clip, out);
  const motion::Clip back = io::parse_amc(out.str(), "synth.amc", io::read_asf(kData + "/cmu_asfamc/01.asf"));
  EXPECT_EQ(back.frames(), 900);
  EXPECT_LE((back.values - clip.values).cwiseAbs().maxCoeff(), 0.5e-6 * (1 + 1e-9));
}

// ---- whole libraries ----

std::map<std::string, std::string> library_files(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).generic_string()] = file_bytes(e.path());
  return files;
}

batch::SynthSources mixed_sources() {
  batch::SynthSources s;
  s.bvh.push_back({"cmu_mb", cmu_mb_sources(), 0.0});
  s.bvh.push_back(
      {"cmu_daz", batch::load_source_set(batch::source_files(kData + "/cmu_daz", motion::Format::Bvh)), 0.2});
  s.bvh.push_back(
      {"bandai", batch::load_source_set(batch::source_files(kData + "/other", motion::Format::Bvh, "bandai")), 0.2});
  s.amc = amc_sources();
  s.asf_texts = batch::load_asf_texts({kData + "/cmu_asfamc/01.asf", kData + "/cmu_asfamc/09-run.asf"}, s.amc);
  return s;
}

TEST(SynthLibrary, SameSeedSameBytesWhateverTheThreads) {
  const batch::SynthSources sources = mixed_sources();
  const auto names = batch::synthetic_trial_names(16, {"01_01", "01_02", "01_03", "02_01", "02_02", "09_01"});
  batch::SynthOptions options;
  options.clips = 16;
  options.frames_total = 8000;
  options.seed = 9;
  options.asfamc_share = 0.25;
  mocapkf::testing::TempDir one("mocapkf_synth_t1"), two("mocapkf_synth_t2");
  options.threads = 1;
  int calls = 0, last = 0;
  const auto s1 = batch::write_synthetic_library(one.path(), sources, names, options, [&](int done, int total) {
    ++calls;
    last = done;
    EXPECT_EQ(total, 16);
  });
  options.threads = 2;
  const auto s2 = batch::write_synthetic_library(two.path(), sources, names, options);
  EXPECT_EQ(calls, 16);
  EXPECT_EQ(last, 16);

  const auto a = library_files(one.path());
  const auto b = library_files(two.path());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "files differ between 1 and 2 threads";
  EXPECT_EQ(s1.bytes, s2.bytes);
  EXPECT_EQ(s1.frames, s2.frames);

  // 4 AMC clips; of the 12 BVH 2.4 → 2 DAZ and 2 Bandai, 8 CMU MB.
  EXPECT_EQ(s1.clips, 16);
  EXPECT_EQ(s1.amc_clips, 4);
  EXPECT_EQ(s1.clips_by_source.at("cmu_daz"), 2);
  EXPECT_EQ(s1.clips_by_source.at("bandai"), 2);
  EXPECT_EQ(s1.clips_by_source.at("cmu_mb"), 8);
  std::int64_t bytes = 0;
  int amc = 0, asf = 0, bvh = 0;
  for (const auto& [path, text] : a) {
    bytes += static_cast<std::int64_t>(text.size());
    const std::string subject = path.substr(0, path.find('/'));
    if (path.ends_with(".asf")) {
      ++asf;
      EXPECT_EQ(path, subject + "/" + subject + ".asf");
      EXPECT_TRUE(text == sources.asf_texts[0] || text == sources.asf_texts[1]) << path;
      continue;
    }
    const std::string trial = fs::path(path).stem().string();
    EXPECT_EQ(path, subject + "/" + trial + (path.ends_with(".amc") ? ".amc" : ".bvh"));
    EXPECT_NE(std::find(names.begin(), names.end(), trial), names.end()) << path;
    (path.ends_with(".amc") ? amc : bvh)++;
    // Every file reads back (AMC paired with its subject's ASF).
    const motion::Clip clip = io::load_clip(one.path() / path);
    EXPECT_GE(clip.frames(), 2) << path;
  }
  EXPECT_EQ(amc, 4);
  EXPECT_EQ(bvh, 12);
  EXPECT_EQ(asf, s1.asf_files);
  EXPECT_GE(asf, 1);
  EXPECT_EQ(bytes, s1.bytes);
}

TEST(SynthLibrary, CliWritesTheDefaultCmuLibrary) {
  mocapkf::testing::TempDir dir("mocapkf_synth_cli");
  const std::string json = (dir / "out.json").string();
  const std::string command = std::string(MOCAPKF_BINARY) + " synth --data " + kData + " --out " +
                              (dir / "lib").string() + " --clips 6 --frames-total 3000 --seed 4 --threads 2 --json > " +
                              json;
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string summary = file_bytes(json);
  EXPECT_NE(summary.find("\"clips\":6"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"cmu_mb\":6"), std::string::npos) << summary;
  // The first six CMU trials: subject 01 has 14, so all in folder 01.
  for (const char* trial : {"01_01", "01_02", "01_03", "01_04", "01_05", "01_06"}) {
    const fs::path file = dir / ("lib/01/" + std::string(trial) + ".bvh");
    ASSERT_TRUE(fs::exists(file)) << file;
    const motion::Clip clip = io::load_clip(file);
    EXPECT_EQ(clip.channels(), 96);
    EXPECT_TRUE(motion::has_inserted_tpose(clip));
  }
}

}  // namespace
