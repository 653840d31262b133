// g++ 12 reports false -Wmaybe-uninitialized warnings inside <regex>'s own code when optimising
// with sanitizers; set before any include, since the reports point into the library headers.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "labels/labels.hpp"

#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>

namespace mocapkf::embedded {
std::string_view cmu_index();     // labels/data/cmu-mocap-index.tsv, see src/CMakeLists.txt
std::string_view motion_types();  // labels/data/motion_types.tsv
}  // namespace mocapkf::embedded

namespace mocapkf::labels {

namespace {

// Calls fn(line_number, line) for each line, without its "\n" or "\r\n".
template <typename Fn>
void for_each_line(std::string_view text, Fn&& fn) {
  int number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    fn(++number, line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> cells;
  while (true) {
    const std::size_t tab = line.find('\t');
    cells.push_back(line.substr(0, tab));
    if (tab == std::string_view::npos) break;
    line.remove_prefix(tab + 1);
  }
  return cells;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool skippable(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

[[noreturn]] void fail(std::string_view source, int line, const std::string& what) {
  throw LabelsError(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

// A motion type is one word, so it can be typed after --type: letters, digits, '_' and '-'.
bool valid_type(std::string_view type) {
  if (type.empty()) return false;
  for (char c : type)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

std::string_view file_name(std::string_view path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

std::string_view without_extension(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string_view::npos || dot == 0 ? name : name.substr(0, dot);
}

// CMU's numbering: at least two digits, no more leading zeros than that ("003" and "3" are "03";
// "143" stays), so a release that zero-pads to three digits names the same trial.
std::string padded(std::string_view digits) {
  while (digits.size() > 2 && digits.front() == '0') digits.remove_prefix(1);
  std::string out(digits);
  if (out.size() < 2) out.insert(0, 2 - out.size(), '0');
  return out;
}

std::string normalised_key(std::string_view key) {
  key = trim(key);
  if (key.starts_with("./")) key.remove_prefix(2);
  std::string out(key);
  for (char& c : out)
    if (c == '\\') c = '/';
  return out;
}

}  // namespace

// ---- MotionTypeRules ------------------------------------------------------------------------

struct MotionTypeRules::Rule {
  std::regex pattern;
  std::string type;
};

MotionTypeRules::MotionTypeRules() = default;
MotionTypeRules::~MotionTypeRules() = default;
MotionTypeRules::MotionTypeRules(MotionTypeRules&&) noexcept = default;
MotionTypeRules& MotionTypeRules::operator=(MotionTypeRules&&) noexcept = default;

std::size_t MotionTypeRules::size() const { return rules_.size(); }

MotionTypeRules MotionTypeRules::parse(std::string_view text, std::string_view source) {
  MotionTypeRules rules;
  for_each_line(text, [&](int number, std::string_view line) {
    if (skippable(line)) return;
    const auto cells = split_tabs(line);
    if (cells.size() != 2)
      fail(source, number, "expected 2 tab-separated columns (pattern, type), found " + std::to_string(cells.size()));
    const std::string_view type = trim(cells[1]);
    if (!valid_type(type))
      fail(source, number, "motion type '" + std::string(type) + "' must be one word (letters, digits, '_', '-')");
    try {
      rules.rules_.push_back(
          Rule{std::regex(std::string(cells[0]), std::regex::ECMAScript | std::regex::icase | std::regex::optimize),
               std::string(type)});
    } catch (const std::regex_error& e) {
      fail(source, number, "invalid pattern '" + std::string(cells[0]) + "': " + e.what());
    }
  });
  return rules;
}

MotionTypeRules MotionTypeRules::builtin() { return parse(embedded::motion_types(), "motion_types.tsv"); }

const std::string& MotionTypeRules::classify(std::string_view text) const {
  if (text.empty()) return unknown_;
  for (const Rule& rule : rules_)
    if (std::regex_search(text.begin(), text.end(), rule.pattern)) return rule.type;
  return unknown_;
}

const std::string& MotionTypeRules::classify_file_name(std::string_view path) const {
  const std::string_view stem = without_extension(path);
  std::string words;
  words.reserve(stem.size() + 8);
  char previous = ' ';
  for (char c : stem) {
    const bool separator = c == '_' || c == '.' || c == '/' || c == '\\';
    if (std::isupper(static_cast<unsigned char>(c)) && std::islower(static_cast<unsigned char>(previous)))
      words += ' ';  // camel case: "BoxingToes" → "Boxing Toes"
    words += separator ? ' ' : c;
    previous = c;
  }
  return classify(words);
}

// ---- CmuTrialIndex --------------------------------------------------------------------------

CmuTrialIndex CmuTrialIndex::parse(std::string_view text, std::string_view source) {
  CmuTrialIndex index;
  for_each_line(text, [&](int number, std::string_view line) {
    if (number == 1 || trim(line).empty()) return;  // header
    const auto cells = split_tabs(line);
    if (cells.size() != 5)
      fail(source, number,
           "expected 5 tab-separated columns (motion_id, subject, trial, description, "
           "subject_description), found " +
               std::to_string(cells.size()));
    const std::string id(trim(cells[0]));
    if (cmu_trial_from_path(id) != id) fail(source, number, "motion id '" + id + "' is not of the form NN_NN");
    index.trials_.insert_or_assign(id, CmuTrial{std::string(trim(cells[3])), std::string(trim(cells[4]))});
  });
  return index;
}

CmuTrialIndex CmuTrialIndex::builtin() { return parse(embedded::cmu_index(), "cmu-mocap-index.tsv"); }

const CmuTrial* CmuTrialIndex::find(std::string_view trial) const {
  const auto it = trials_.find(trial);
  return it == trials_.end() ? nullptr : &it->second;
}

// ---- Labeler --------------------------------------------------------------------------------

std::string cmu_trial_from_path(std::string_view path) {
  const std::string_view name = file_name(path);
  std::size_t i = 0;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  const std::size_t subject_end = i;
  if (subject_end == 0 || i >= name.size() || name[i] != '_') return {};
  ++i;
  const std::size_t trial_start = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i == trial_start) return {};
  return padded(name.substr(0, subject_end)) + "_" + padded(name.substr(trial_start, i - trial_start));
}

Labeler::Labeler(CmuTrialIndex index, MotionTypeRules rules) : index_(std::move(index)), rules_(std::move(rules)) {}

Labeler Labeler::builtin() { return Labeler(CmuTrialIndex::builtin(), MotionTypeRules::builtin()); }

void Labeler::load_labels_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LabelsError(file.string() + ": cannot open the labels file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw LabelsError(file.string() + ": cannot read the labels file");
  add_labels(text.str(), file.string());
}

void Labeler::add_labels(std::string_view text, std::string_view source) {
  bool first = true;
  for_each_line(text, [&](int number, std::string_view line) {
    if (skippable(line)) return;
    const auto cells = split_tabs(line);
    const bool header = first && (trim(cells[0]).starts_with("path") || trim(cells[0]) == "trial");
    first = false;
    if (header) return;
    if (cells.size() != 3)
      fail(
          source, number,
          "expected 3 tab-separated columns (path-or-trial, description, type), found " + std::to_string(cells.size()));
    std::string key = normalised_key(cells[0]);
    const std::string_view description = trim(cells[1]);
    const std::string_view type = trim(cells[2]);
    if (key.empty()) fail(source, number, "empty path-or-trial");
    if (description.empty() && type.empty()) fail(source, number, "'" + key + "' has neither a description nor a type");
    if (!type.empty() && !valid_type(type))
      fail(source, number, "motion type '" + std::string(type) + "' must be one word (letters, digits, '_', '-')");
    if (const auto it = user_.find(key); it != user_.end())
      fail(source, number, "'" + key + "' is already labelled on line " + std::to_string(it->second.line));
    user_.emplace(std::move(key), UserLabel{std::string(description), std::string(type), number});
  });
}

Label Labeler::label(std::string_view relative_path) const {
  Label out;
  const std::string cmu = cmu_trial_from_path(relative_path);
  if (!cmu.empty()) {
    out.trial = cmu;
    out.subject = cmu.substr(0, cmu.find('_'));
  } else {
    out.trial = std::string(without_extension(file_name(relative_path)));
  }

  const UserLabel* user = nullptr;
  if (const auto it = user_.find(normalised_key(relative_path)); it != user_.end())
    user = &it->second;
  else if (const auto by_trial = user_.find(out.trial); by_trial != user_.end())
    user = &by_trial->second;
  const CmuTrial* trial = cmu.empty() ? nullptr : index_.find(cmu);

  if (user && !user->description.empty())
    out.description = user->description;
  else if (trial)
    out.description = trial->description;

  if (user && !user->motion_type.empty()) {
    out.motion_type = user->motion_type;
    return out;
  }
  // From the most to the least specific text; "unknown" only when none names a type.
  const std::string* type = &rules_.classify(out.description);
  if (*type == kUnknownType && trial) {
    std::string_view subject = trial->subject_description;  // "Subject #86 (sports and ...)"
    if (const std::size_t paren = subject.find('('); paren != std::string_view::npos) subject.remove_prefix(paren);
    type = &rules_.classify(subject);
  }
  if (*type == kUnknownType) type = &rules_.classify_file_name(relative_path);
  out.motion_type = *type;
  return out;
}

void Labeler::annotate(analysis::ClipMeta& meta) const {
  Label l = label(meta.path);
  meta.subject = std::move(l.subject);
  meta.trial = std::move(l.trial);
  meta.description = std::move(l.description);
  meta.motion_type = std::move(l.motion_type);
}

}  // namespace mocapkf::labels
