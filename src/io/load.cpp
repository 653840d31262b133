// The loader: picks the reader by extension and pairs an AMC with its subject's ASF.
#include "io/load.hpp"

#include "motion/fk.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/parse_error.hpp"
#include "io/text_file.hpp"

namespace mocapkf::io {

namespace {

namespace fs = std::filesystem;
using Kind = ParseError::Kind;

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The subject number a CMU-style name starts with, as written: "09" of "09_06-run" (with
// `terminator` '_'), or of "09" / "09-run" (terminator '-'). Empty if there is none.
std::string subject_number(const std::string& stem, char terminator, bool allow_whole) {
  std::size_t n = 0;
  while (n < stem.size() && is_digit(stem[n])) ++n;
  if (n == 0) return {};
  if (n == stem.size() ? !allow_whole : stem[n] != terminator) return {};
  return stem.substr(0, n);
}

// Subject numbers compare as numbers, so 9.asf serves 09_01.amc.
bool same_number(const std::string& a, const std::string& b) {
  const auto strip = [](const std::string& s) { return s.substr(std::min(s.find_first_not_of('0'), s.size() - 1)); };
  return strip(a) == strip(b);
}

std::string join_names(const std::vector<fs::path>& paths) {
  std::string out;
  for (const fs::path& p : paths) out += (out.empty() ? "" : ", ") + p.filename().string();
  return out;
}

}  // namespace

motion::Format format_of(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".bvh") return motion::Format::Bvh;
  if (ext == ".amc") return motion::Format::AsfAmc;
  return motion::Format::Unknown;
}

namespace {

fs::path pick_asf_for(const fs::path& amc) {
  const fs::path folder = amc.has_parent_path() ? amc.parent_path() : fs::path(".");
  std::vector<fs::path> asfs;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (lower_extension(it->path()) == ".asf" && !it->is_directory(type_ec)) asfs.push_back(it->path());
  }
  if (ec)
    throw ParseError(Kind::MissingSkeleton, amc.string(), 0, 0,
                     "cannot list " + folder.string() + " to find its skeleton (.asf): " + ec.message());
  std::sort(asfs.begin(), asfs.end());

  // 1. The ASF of the same name (walk.amc → walk.asf).
  const std::string stem = amc.stem().string();
  for (const fs::path& asf : asfs)
    if (asf.stem().string() == stem) return asf;

  // 2. The subject's ASF: NN_MM[-suffix].amc → NN.asf or NN-anything.asf (NN.asf preferred).
  const std::string subject = subject_number(stem, '_', false);
  std::vector<fs::path> matches;
  if (!subject.empty()) {
    for (const fs::path& asf : asfs) {
      const std::string asf_stem = asf.stem().string();
      const std::string asf_subject = subject_number(asf_stem, '-', true);
      if (asf_subject.empty() || !same_number(asf_subject, subject)) continue;
      if (std::all_of(asf_stem.begin(), asf_stem.end(), is_digit)) return asf;  // exactly NN.asf
      matches.push_back(asf);
    }
    if (matches.size() == 1) return matches.front();
    if (matches.size() > 1)
      throw ParseError(Kind::MissingSkeleton, amc.string(), 0, 0,
                       "ambiguous skeleton: several .asf files in " + folder.string() + " match subject " + subject +
                           " (" + join_names(matches) + "); name one with --asf");
  }

  // 3. The only ASF in the folder.
  if (asfs.size() == 1) return asfs.front();

  const std::string looked_for = subject.empty()
                                     ? stem + ".asf or a single .asf"
                                     : stem + ".asf, " + subject + ".asf, " + subject + "-*.asf or a single .asf";
  throw ParseError(Kind::MissingSkeleton, amc.string(), 0, 0,
                   "no skeleton (.asf) for this motion: looked for " + looked_for + " in " + folder.string() +
                       " and found " +
                       (asfs.empty() ? std::string("no .asf files")
                                     : std::to_string(asfs.size()) + " others (" + join_names(asfs) + ")") +
                       "; name one with --asf");
}

}  // namespace

fs::path find_asf_for(const fs::path& amc) {
  fs::path asf = pick_asf_for(amc);
  if (const auto reason = not_regular_reason(asf))
    throw ParseError(Kind::MissingSkeleton, amc.string(), 0, 0,
                     "its skeleton " + asf.filename().string() + " cannot be used: " + *reason);
  return asf;
}

void infer_bvh_length_unit(motion::Skeleton& skeleton) {
  if (skeleton.unit != motion::LengthUnit::Unknown) return;
  // The CMU conversions that keep the ASF's bone set — cgspeed's MotionBuilder-friendly release
  // (LHipJoint, LowerBack, ...) and BVHs with the ASF bone names (lhipjoint, lowerback, ...) —
  // keep its units too: the ASF/AMC cross-check of trial 01_01 matches at scale 1 (docs/asf_amc.md),
  // so one unit is 1/0.45 inch. Other BVHs declare nothing and stay unknown.
  const bool cgspeed_mb =
      skeleton.find("LHipJoint") >= 0 && skeleton.find("RHipJoint") >= 0 && skeleton.find("LowerBack") >= 0;
  const bool asf_names =
      skeleton.find("lhipjoint") >= 0 && skeleton.find("rhipjoint") >= 0 && skeleton.find("lowerback") >= 0;
  const double height = motion::skeleton_height(skeleton);
  if ((cgspeed_mb || asf_names) && height > 15.0 && height < 40.0) {  // 85–225 cm tall in those units
    skeleton.unit = motion::LengthUnit::AsfInchOver045;
    skeleton.unit_to_cm = 2.54 / 0.45;
  }
}

motion::Clip load_clip(const fs::path& path, const LoadOptions& options) {
  const std::string ext = lower_extension(path);
  const bool motion_file = ext == ".bvh" || ext == ".amc";
  if (motion_file)
    if (const auto reason = not_regular_reason(path)) throw ParseError(Kind::Unreadable, path.string(), 0, 0, *reason);
  if (ext == ".bvh") {
    motion::Clip clip = read_bvh(path, options.limits);
    infer_bvh_length_unit(clip.skeleton);
    return clip;
  }
  if (ext == ".amc") {
    const fs::path asf = options.asf ? *options.asf : find_asf_for(path);
    const motion::Skeleton skeleton = read_asf(asf, options.limits);
    return read_amc(path, skeleton, options.limits);
  }
  if (ext == ".asf")
    throw ParseError(
        Kind::UnknownFormat, path.string(), 0, 0,
        "an .asf file is a skeleton without motion: load one of its .amc files (the .asf is found automatically)");
  throw ParseError(Kind::UnknownFormat, path.string(), 0, 0,
                   "not a motion file: expected a .bvh or .amc extension, found '" + path.extension().string() + "'");
}

}  // namespace mocapkf::io
