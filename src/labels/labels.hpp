#pragma once
// Descriptions and motion types for clips: from a user's labels file, the bundled CMU trial
// index, or ordered rules over descriptions and file names (labels/data/motion_types.tsv).
// Part of the core: it reads text and fills analysis::ClipMeta, no SQL (the batch calls it as
// its annotator; db/ stores what it wrote).
#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/record.hpp"

namespace mocapkf::labels {

// A malformed rules, index or labels text; the message starts with "source:line: ".
class LabelsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::string_view kUnknownType = "unknown";

// Ordered pattern → type rules; the first pattern found in a text decides its type.
class MotionTypeRules {
 public:
  // Lines "pattern<TAB>type"; '#' comments and blank lines skipped. Patterns are ECMAScript
  // regular expressions matched case-insensitively anywhere in the text.
  static MotionTypeRules parse(std::string_view text, std::string_view source);
  static MotionTypeRules builtin();  // labels/data/motion_types.tsv, embedded

  // The type of the first matching rule, or "unknown".
  const std::string& classify(std::string_view text) const;
  // classify() of a file name or relative path: '_', '.', '/' become spaces and camel case is
  // split, so "dataset-1_walk_normal_001.bvh" reads as "dataset-1 walk normal 001 bvh".
  const std::string& classify_file_name(std::string_view path) const;
  std::size_t size() const;

  MotionTypeRules();
  ~MotionTypeRules();
  MotionTypeRules(MotionTypeRules&&) noexcept;
  MotionTypeRules& operator=(MotionTypeRules&&) noexcept;

 private:
  struct Rule;  // a compiled std::regex and its type; <regex> stays out of this header
  std::vector<Rule> rules_;
  std::string unknown_{kUnknownType};
};

struct CmuTrial {
  std::string description;          // e.g. "playground - forward jumps, turn around"
  std::string subject_description;  // e.g. "Subject #1 (climb, swing, hang on playground equipment)"
};

// The CMU trial index: motion id ("01_01") → descriptions.
class CmuTrialIndex {
 public:
  // TSV with a header: motion_id, subject, trial, description, subject_description.
  static CmuTrialIndex parse(std::string_view text, std::string_view source);
  static CmuTrialIndex builtin();  // labels/data/cmu-mocap-index.tsv, embedded

  const CmuTrial* find(std::string_view trial) const;
  std::size_t size() const { return trials_.size(); }
  const std::map<std::string, CmuTrial, std::less<>>& trials() const { return trials_; }

 private:
  std::map<std::string, CmuTrial, std::less<>> trials_;
};

// What a clip is: the fields of analysis::ClipMeta that labelling fills.
struct Label {
  std::string subject;      // "01" for CMU trial 01_02, else empty
  std::string trial;        // "01_02" for CMU trials, else the file stem
  std::string description;  // may be empty
  std::string motion_type;  // never empty: "unknown" at worst
};

// The CMU trial named by a file name: "01_01.bvh" → "01_01", "09_06-run.amc" → "09_06",
// "1_2.bvh" → "01_02", "003_02.bvh" → "03_02" (the iClone release pads to three digits);
// empty when the name does not start with digits '_' digits.
std::string cmu_trial_from_path(std::string_view path);

// Built once per run; label() is const and may be called from many threads at once.
class Labeler {
 public:
  Labeler(CmuTrialIndex index, MotionTypeRules rules);
  static Labeler builtin();  // the embedded index and rules, no user labels

  // A user's labels: TSV lines "path-or-trial<TAB>description<TAB>type", either of the last
  // two may be empty (not both); '#' comments, blank lines and a header line starting with
  // "path" are skipped. Throws LabelsError naming the file and line.
  void load_labels_file(const std::filesystem::path& file);
  void add_labels(std::string_view text, std::string_view source);

  // Labels a clip by its path relative to the indexed directory. The description comes from
  // the user's labels (by path, then by trial), else the CMU index; the type from the user's
  // labels, else the rules over the description, the CMU subject's description, and finally
  // the file name.
  Label label(std::string_view relative_path) const;
  // label(meta.path) stored into meta's subject, trial, description and motion_type: the
  // batch's annotator.
  void annotate(analysis::ClipMeta& meta) const;

  const MotionTypeRules& rules() const { return rules_; }
  const CmuTrialIndex& cmu_index() const { return index_; }
  std::size_t user_labels() const { return user_.size(); }

 private:
  struct UserLabel {
    std::string description;
    std::string motion_type;
    int line = 0;
  };
  CmuTrialIndex index_;
  MotionTypeRules rules_;
  std::map<std::string, UserLabel, std::less<>> user_;
};

}  // namespace mocapkf::labels
