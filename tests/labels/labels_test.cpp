// Labelling: CMU trial names from file names, the bundled CMU index, the motion-type rules and a
// user's labels file. Expected descriptions are those of the CMU index (src/labels/data/README.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>

#include <unistd.h>

#include <gtest/gtest.h>

#include "labels/labels.hpp"

namespace labels = mocapkf::labels;
namespace analysis = mocapkf::analysis;

namespace {

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const labels::LabelsError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CmuTrial, FromFileNames) {
  EXPECT_EQ(labels::cmu_trial_from_path("01_01.bvh"), "01_01");
  EXPECT_EQ(labels::cmu_trial_from_path("cmu_asfamc/09_06-run.amc"), "09_06");
  EXPECT_EQ(labels::cmu_trial_from_path("cmu/143_42.bvh"), "143_42");
  EXPECT_EQ(labels::cmu_trial_from_path("1_2.bvh"), "01_02");
  // CMU's iClone release pads the subject to three digits: 003_02 is trial 03_02.
  EXPECT_EQ(labels::cmu_trial_from_path("iclone/003_02.bvh"), "03_02");
  EXPECT_EQ(labels::cmu_trial_from_path("0143_042.bvh"), "143_42");
  EXPECT_EQ(labels::cmu_trial_from_path("sub\\16_01.bvh"), "16_01");
  EXPECT_EQ(labels::cmu_trial_from_path("01.asf"), "");
  EXPECT_EQ(labels::cmu_trial_from_path("09-run.asf"), "");
  EXPECT_EQ(labels::cmu_trial_from_path("01_.bvh"), "");
  EXPECT_EQ(labels::cmu_trial_from_path("other/bandai1_kick_normal_001.bvh"), "");
  EXPECT_EQ(labels::cmu_trial_from_path("01_01/walk.bvh"), "");  // the file name decides, not a folder
}

TEST(CmuIndex, BundledIndexHoldsEveryTrial) {
  const auto index = labels::CmuTrialIndex::builtin();
  EXPECT_EQ(index.size(), 2435u);  // MANIFEST: "2435 trials"
  const labels::CmuTrial* t = index.find("01_01");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->description, "playground - forward jumps, turn around");
  EXPECT_EQ(t->subject_description, "Subject #1 (climb, swing, hang on playground equipment)");
  ASSERT_NE(index.find("143_42"), nullptr);
  EXPECT_EQ(index.find("01_99"), nullptr);
}

TEST(CmuIndex, MalformedLinesNameTheLine) {
  EXPECT_EQ(error_of([] { labels::CmuTrialIndex::parse("header\n01_01\t1\t1\twalk\n", "idx.tsv"); }),
            "idx.tsv:2: expected 5 tab-separated columns (motion_id, subject, trial, description, "
            "subject_description), found 4");
  EXPECT_EQ(error_of([] { labels::CmuTrialIndex::parse("header\nx\t1\t1\twalk\tS\n", "idx.tsv"); }),
            "idx.tsv:2: motion id 'x' is not of the form NN_NN");
}

TEST(Labeler, CmuTrialsGetTheirDescriptionAndType) {
  const auto labeler = labels::Labeler::builtin();
  const labels::Label a = labeler.label("cmu_mb/01_01.bvh");
  EXPECT_EQ(a.subject, "01");
  EXPECT_EQ(a.trial, "01_01");
  EXPECT_EQ(a.description, "playground - forward jumps, turn around");
  EXPECT_EQ(a.motion_type, "jump");

  const labels::Label b = labeler.label("cmu_asfamc/09_06-run.amc");
  EXPECT_EQ(b.subject, "09");
  EXPECT_EQ(b.trial, "09_06");
  EXPECT_EQ(b.description, "run");
  EXPECT_EQ(b.motion_type, "run");

  EXPECT_EQ(labeler.label("cmu_daz/02_03.bvh").motion_type, "run");   // "run/jog"
  EXPECT_EQ(labeler.label("cmu_mb/05_06.bvh").motion_type, "dance");  // "dance - cartwheel-like start, ..."
  EXPECT_EQ(labeler.label("cmu_asfnames/16_01.bvh").motion_type, "jump");
  // 106_01 is described only as "clean"; its subject ("Female General Subject") names no type either.
  const labels::Label c = labeler.label("106_01.bvh");
  EXPECT_EQ(c.description, "clean");
  EXPECT_EQ(c.motion_type, "unknown");
  // 122_01 "clean", but subject #122 is "Varying Height and Length Steps": the subject decides.
  EXPECT_EQ(labeler.label("122_01.amc").motion_type, "walk");
  // The iClone release's zero-padded name finds its trial: "walk on uneven terrain", a walk.
  const labels::Label d = labeler.label("iclone/003_02.bvh");
  EXPECT_EQ(d.subject, "03");
  EXPECT_EQ(d.trial, "03_02");
  EXPECT_EQ(d.description, "walk on uneven terrain");
  EXPECT_EQ(d.motion_type, "walk");
}

TEST(Labeler, AnnotatesClipMeta) {
  analysis::ClipMeta meta;
  meta.path = "cmu_asfamc/09_06-run.amc";
  meta.frames = 141;
  labels::Labeler::builtin().annotate(meta);
  EXPECT_EQ(meta.subject, "09");
  EXPECT_EQ(meta.trial, "09_06");
  EXPECT_EQ(meta.description, "run");
  EXPECT_EQ(meta.motion_type, "run");
  EXPECT_EQ(meta.frames, 141);  // the rest is left alone
}

TEST(Labeler, OtherFilesAreTypedByTheirName) {
  const auto labeler = labels::Labeler::builtin();
  const labels::Label a = labeler.label("other/bandai2_run_normal_001.bvh");
  EXPECT_EQ(a.subject, "");
  EXPECT_EQ(a.trial, "bandai2_run_normal_001");
  EXPECT_EQ(a.description, "");
  EXPECT_EQ(a.motion_type, "run");
  EXPECT_EQ(labeler.label("bandai/dataset-1_walk_normal_001.bvh").motion_type, "walk");
  EXPECT_EQ(labeler.label("other/bandai1_kick_normal_001.bvh").motion_type, "kick");
  EXPECT_EQ(labeler.label("Boxing_Toes.bvh").motion_type, "box");
  EXPECT_EQ(labeler.label("mixamo/BoxingToes.bvh").motion_type, "box");
  EXPECT_EQ(labeler.label("other/test_simple.bvh").motion_type, "unknown");
  EXPECT_EQ(labeler.label("other/sinusoidal.bvh").motion_type, "unknown");
  // A CMU-style name that is not in the index falls through to its name: nothing to go on.
  const labels::Label d = labeler.label("999_01.bvh");
  EXPECT_EQ(d.trial, "999_01");
  EXPECT_EQ(d.description, "");
  EXPECT_EQ(d.motion_type, "unknown");
}

TEST(Rules, MapDescriptionsInOrder) {
  const auto rules = labels::MotionTypeRules::builtin();
  const std::map<std::string, std::string> expected{
      {"walk on uneven terrain", "walk"},
      {"Walk Backwards", "walk"},
      {"run/jog, sudden stop", "run"},
      {"forward jump", "jump"},
      {"hop on left foot", "jump"},
      {"chopping onions", "everyday"},  // not "hop"
      {"jump kick", "kick"},
      {"soccer - kick ball", "sports"},  // the sport before the kick
      {"basketball - forward dribble", "sports"},
      {"golf swing", "sports"},
      {"boxing", "box"},
      {"pick box up, bend from waist", "everyday"},  // a box is not boxing
      {"salsa dance", "dance"},
      {"chicken dance (2 subjects - subject A)", "dance"},  // before the animal
      {"monkey (human subject)", "animal"},
      {"climb ladder", "climb"},
      {"pushing a swing", "everyday"},
      {"sit on stepstool, stand up", "sit_stand"},  // "stepstool" is no step
      {"direct traffic, wave, point", "gesture"},
      {"breast stroke", "swim"},
      {"tai chi", "martial_arts"},
      {"cartwheel", "acrobatics"},
      {"stretching", "exercise"},
      {"motorcycle pose", "calibration"},
      {"T-pose", "calibration"},
      {"Unknown", "unknown"},
      {"", "unknown"},
  };
  for (const auto& [description, type] : expected) EXPECT_EQ(rules.classify(description), type) << description;
}

TEST(Rules, MalformedRulesNameTheLine) {
  EXPECT_EQ(error_of([] { labels::MotionTypeRules::parse("# c\nwalk\n", "r.tsv"); }),
            "r.tsv:2: expected 2 tab-separated columns (pattern, type), found 1");
  EXPECT_EQ(error_of([] { labels::MotionTypeRules::parse("walk\tslow walk\n", "r.tsv"); }),
            "r.tsv:1: motion type 'slow walk' must be one word (letters, digits, '_', '-')");
  EXPECT_EQ(error_of([] {
              labels::MotionTypeRules::parse("\nwalk(\twalk\n", "r.tsv");
            }).rfind("r.tsv:2: invalid pattern 'walk(': ", 0),
            0u);
  const auto rules = labels::MotionTypeRules::parse("run\trun\nwalk|run\twalk\n", "r.tsv");
  EXPECT_EQ(rules.size(), 2u);
  EXPECT_EQ(rules.classify("walk and run"), "run");  // the first rule wins, wherever it matches
  EXPECT_EQ(rules.classify("WALK"), "walk");         // case-insensitive
}

// The measured distribution of the rules over all CMU descriptions (docs/index.md quotes it).
TEST(Rules, CoverTheCmuIndex) {
  const auto labeler = labels::Labeler::builtin();
  const std::set<std::string> known{"walk",       "run",   "jump",      "kick",     "dance",       "box",
                                    "sports",     "climb", "sit_stand", "gesture",  "everyday",    "martial_arts",
                                    "acrobatics", "swim",  "animal",    "exercise", "calibration", "unknown"};
  std::map<std::string, int> counts;
  for (const auto& [trial, info] : labeler.cmu_index().trials()) {
    const labels::Label label = labeler.label(trial + ".bvh");
    EXPECT_EQ(label.description, info.description);
    EXPECT_TRUE(known.contains(label.motion_type)) << label.motion_type;
    ++counts[label.motion_type];
  }
  const int total = static_cast<int>(labeler.cmu_index().size());
  std::cout << "motion types over " << total << " CMU trials:\n";
  for (const auto& [type, n] : counts)
    std::cout << "  " << std::left << std::setw(13) << type << std::right << std::setw(5) << n << "  " << std::fixed
              << std::setprecision(1) << 100.0 * n / total << "%\n";
  EXPECT_LT(counts["unknown"], total * 15 / 100);
  EXPECT_GE(counts.size(), 15u);  // the rules spread the trials over the types, not into one
}

TEST(UserLabels, OverrideByPathThenTrial) {
  auto labeler = labels::Labeler::builtin();
  labeler.add_labels(
      "path\tdescription\ttype\n"
      "# a comment\n"
      "\n"
      "cmu_mb/01_01.bvh\tmy own words\tdance\n"
      "09_06\t\twalk\r\n"
      "bandai1_kick_normal_001\tslow spinning\t\n"
      "./other/x.bvh\ta tango\t\n",
      "labels.tsv");
  EXPECT_EQ(labeler.user_labels(), 4u);
  const labels::Label a = labeler.label("cmu_mb/01_01.bvh");
  EXPECT_EQ(a.description, "my own words");
  EXPECT_EQ(a.motion_type, "dance");
  EXPECT_EQ(a.trial, "01_01");
  // Another file of trial 01_01 is not this path: the CMU label stays.
  EXPECT_EQ(labeler.label("cmu_asfamc/01_01.amc").motion_type, "jump");
  // By trial: every file of trial 09_06; the description still comes from the CMU index.
  const labels::Label b = labeler.label("cmu_asfamc/09_06-run.amc");
  EXPECT_EQ(b.description, "run");
  EXPECT_EQ(b.motion_type, "walk");
  EXPECT_EQ(labeler.label("cmu_daz/09_06.bvh").motion_type, "walk");
  // A description without a type: the rules read the user's description ("spinning" names
  // nothing, so the file name's "kick" decides).
  const labels::Label c = labeler.label("other/bandai1_kick_normal_001.bvh");
  EXPECT_EQ(c.description, "slow spinning");
  EXPECT_EQ(c.motion_type, "kick");
  const labels::Label d = labeler.label("other/x.bvh");
  EXPECT_EQ(d.description, "a tango");
  EXPECT_EQ(d.motion_type, "dance");
}

TEST(UserLabels, ErrorsNameFileAndLine) {
  auto add = [](std::string text) { return error_of([&] { labels::Labeler::builtin().add_labels(text, "my.tsv"); }); };
  EXPECT_EQ(add("a.bvh\twalk\n"),
            "my.tsv:1: expected 3 tab-separated columns (path-or-trial, description, type), found 2");
  EXPECT_EQ(add("# x\na.bvh\t\t\n"), "my.tsv:2: 'a.bvh' has neither a description nor a type");
  EXPECT_EQ(add("a.bvh\td\tslow walk\n"),
            "my.tsv:1: motion type 'slow walk' must be one word (letters, digits, '_', '-')");
  EXPECT_EQ(add("\td\twalk\n"), "my.tsv:1: empty path-or-trial");
  EXPECT_EQ(add("a.bvh\td\twalk\nb.bvh\t\trun\na.bvh\t\tjump\n"), "my.tsv:3: 'a.bvh' is already labelled on line 1");
}

TEST(UserLabels, LoadsAFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("labels_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "labels.tsv";
  {
    std::ofstream out(file);
    out << "16_01\thigh jump\t\nfoo.bvh\twaltz\tx y\n";
  }
  auto labeler = labels::Labeler::builtin();
  EXPECT_EQ(error_of([&] { labeler.load_labels_file(file); }),
            file.string() + ":2: motion type 'x y' must be one word (letters, digits, '_', '-')");
  EXPECT_EQ(error_of([&] { labeler.load_labels_file(dir / "missing.tsv"); }),
            (dir / "missing.tsv").string() + ": cannot open the labels file");
  {
    std::ofstream out(file);
    out << "16_01\thigh jump\t\n";
  }
  auto fresh = labels::Labeler::builtin();
  fresh.load_labels_file(file);
  EXPECT_EQ(fresh.label("cmu_asfnames/16_01.bvh").description, "high jump");
  std::filesystem::remove_all(dir);
}
