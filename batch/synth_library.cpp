#include "batch/synth_library.hpp"
#include "batch/threads.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "analysis/analyse.hpp"
#include "io/amc_writer.hpp"
#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"

namespace mocapkf::batch {

namespace fs = std::filesystem;

std::vector<std::string> synthetic_trial_names(int n, const std::vector<std::string>& known) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(std::max(0, n)));
  for (const auto& k : known) {
    if (static_cast<int>(names.size()) >= n) break;
    names.push_back(k);
  }
  // Past the known trials: subjects from 200 up (beyond CMU's 144), 30 trials each.
  for (int i = 0; static_cast<int>(names.size()) < n; ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%03d_%02d", 200 + i / 30, 1 + i % 30);
    names.emplace_back(buffer);
  }
  return names;
}

std::vector<std::string> in_subject_order(std::vector<std::string> trials) {
  // (subject, trial) as numbers; names that are not digits '_' digits sort after all others.
  const auto key = [](const std::string& t) {
    constexpr std::pair<int, int> kOther{std::numeric_limits<int>::max(), 0};
    const auto sep = t.find('_');
    if (sep == std::string::npos) return kOther;
    const char* begin = t.data();
    const char* end = begin + t.size();
    int subject = 0, trial = 0;
    const auto a = std::from_chars(begin, begin + sep, subject);
    const auto b = std::from_chars(begin + sep + 1, end, trial);
    if (a.ec != std::errc() || a.ptr != begin + sep || b.ec != std::errc() || b.ptr != end) return kOther;
    return std::pair(subject, trial);
  };
  std::stable_sort(trials.begin(), trials.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  return trials;
}

std::vector<int> assign_sources(int clips, double asfamc_share, const std::vector<double>& extra_shares,
                                std::uint64_t seed) {
  clips = std::max(0, clips);
  const auto count = [](double share, int of) {
    return std::clamp(static_cast<int>(std::lround(std::clamp(share, 0.0, 1.0) * of)), 0, of);
  };
  const int amc = count(asfamc_share, clips);
  std::vector<int> kinds(static_cast<std::size_t>(amc), -1);
  const int bvh = clips - amc;
  for (std::size_t e = 0; e < extra_shares.size(); ++e) {
    const int n = std::min(count(extra_shares[e], bvh), clips - static_cast<int>(kinds.size()));
    kinds.insert(kinds.end(), static_cast<std::size_t>(n), static_cast<int>(e) + 1);
  }
  kinds.resize(static_cast<std::size_t>(clips), 0);
  // A Fisher–Yates shuffle written out (std::shuffle's algorithm is up to the library).
  std::mt19937_64 rng(seed ^ 0x5851f42d4c957f2dULL);
  for (std::size_t i = kinds.size(); i > 1; --i) std::swap(kinds[i - 1], kinds[rng() % i]);
  return kinds;
}

namespace {

std::string subject_of(const std::string& name) { return name.substr(0, name.find('_')); }

// Which of the ASF texts a subject folder gets: by subject number, so it does not depend on
// which clips happen to be AMC.
std::size_t asf_for_subject(const std::string& subject, std::size_t count) {
  unsigned long long number = 0;
  std::from_chars(subject.data(), subject.data() + subject.size(), number);
  return static_cast<std::size_t>(number % count);
}

std::int64_t write_text_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return static_cast<std::int64_t>(text.size());
}

}  // namespace

SynthSummary write_synthetic_library(const fs::path& out, const SynthSources& sources,
                                     const std::vector<std::string>& names, const SynthOptions& options,
                                     const std::function<void(int, int)>& progress) {
  if (static_cast<int>(names.size()) < options.clips)
    throw std::invalid_argument("write_synthetic_library: too few names");
  if (sources.bvh.empty()) throw std::invalid_argument("write_synthetic_library: no BVH sources");
  for (const SkeletonSource& s : sources.bvh) synth::check_sources(s.sources);
  std::vector<double> extra_shares;
  for (std::size_t i = 1; i < sources.bvh.size(); ++i) extra_shares.push_back(sources.bvh[i].share);
  const std::vector<int> kinds = assign_sources(options.clips, options.asfamc_share, extra_shares, options.seed);
  const bool any_amc = std::find(kinds.begin(), kinds.end(), -1) != kinds.end();
  if (any_amc) {
    synth::check_sources(sources.amc);
    if (sources.asf_texts.empty()) throw std::invalid_argument("write_synthetic_library: AMC clips need an ASF text");
  }

  const auto start = std::chrono::steady_clock::now();
  const std::vector<synth::ClipRecipe> plan = synth::plan_library(options.clips, options.frames_total, options.seed);
  SynthSummary summary;

  // Folders and ASF files first, serially: the parallel part then only writes its own files.
  std::set<std::string> subjects, amc_subjects;
  for (int i = 0; i < options.clips; ++i) {
    const std::string subject = subject_of(names[static_cast<std::size_t>(i)]);
    subjects.insert(subject);
    if (kinds[static_cast<std::size_t>(i)] < 0) amc_subjects.insert(subject);
  }
  fs::create_directories(out);
  for (const std::string& subject : subjects) fs::create_directories(out / subject);
  for (const std::string& subject : amc_subjects) {
    const std::string& text = sources.asf_texts[asf_for_subject(subject, sources.asf_texts.size())];
    summary.bytes += write_text_file(out / subject / (subject + ".asf"), text);
    ++summary.asf_files;
  }

  std::mutex mutex;  // guards the summary and serialises progress calls
  const int threads = resolve_threads(options.threads);
  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    oneapi::tbb::parallel_for(0, options.clips, [&](int i) {
      const auto index = static_cast<std::size_t>(i);
      const std::string& name = names[index];
      const int kind = kinds[index];
      const fs::path dir = out / subject_of(name);
      const synth::SourceSet& set = kind < 0 ? sources.amc : sources.bvh[static_cast<std::size_t>(kind)].sources;
      const motion::Clip clip = synth::synthesize_clip(set, plan[index], options.insert_tpose && kind >= 0);
      fs::path file;
      if (kind < 0) {
        file = dir / (name + ".amc");
        io::AmcWriteOptions write;
        write.decimals = options.decimals;
        io::write_amc_file(clip, file, write);
      } else {
        file = dir / (name + ".bvh");
        io::BvhWriteOptions write;
        write.decimals = options.decimals;
        io::write_bvh_file(clip, file, write);
      }
      const auto bytes = static_cast<std::int64_t>(fs::file_size(file));
      std::lock_guard lock(mutex);
      ++summary.clips;
      if (kind < 0) ++summary.amc_clips;
      ++summary.clips_by_source[kind < 0 ? std::string("asf/amc") : sources.bvh[static_cast<std::size_t>(kind)].name];
      summary.frames += clip.frames();
      summary.bytes += bytes;
      if (progress) progress(summary.clips, options.clips);
    });
  });
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::vector<fs::path> source_files(const fs::path& dir, motion::Format format, std::string_view prefix) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || io::format_of(entry.path()) != format) continue;
    if (!entry.path().filename().string().starts_with(prefix)) continue;
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

// A file's motion without its inserted T-pose, angles made continuous and cut at glitches;
// `tpose` receives that T-pose frame, if any.
std::vector<motion::Clip> load_motion(const fs::path& file, int min_frames, std::vector<double>& tpose) {
  const motion::Clip clip = io::load_clip(file);
  int first = 0;
  motion::Clip motion = analysis::analysed_frames(clip, false, first);
  tpose.clear();
  if (first == 1) tpose.assign(clip.values.row(0).data(), clip.values.row(0).data() + clip.channels());
  if (motion.frames() < 2) return {};
  synth::make_angles_continuous(motion);
  return synth::split_at_glitches(motion, 15.0, min_frames);
}

}  // namespace

synth::SourceSet load_source_set(const std::vector<fs::path>& files, int min_frames) {
  synth::SourceSet set;
  std::vector<double> tpose;
  for (const fs::path& file : files) {
    for (motion::Clip& clip : load_motion(file, min_frames, tpose)) {  // rest poses and stubs give none
      if (!set.clips.empty() && !synth::same_layout(clip.skeleton, set.clips.front().skeleton))
        throw std::runtime_error(file.string() + ": its skeleton differs from that of " + set.clips.front().source +
                                 " (synthesis sources must share one skeleton)");
      set.clips.push_back(std::move(clip));
    }
    if (set.tpose.empty() && !set.clips.empty()) set.tpose = tpose;
  }
  if (set.clips.empty())
    throw std::runtime_error("no source clip of " + std::to_string(min_frames) + "+ frames among " +
                             std::to_string(files.size()) + " files");
  synth::prepare_rotations(set);
  return set;
}

synth::SourceSet load_largest_source_set(const fs::path& dir, int min_frames) {
  std::vector<synth::SourceSet> groups;
  std::vector<double> tpose;
  std::vector<int> files_in_group;
  for (const fs::path& file : source_files(dir, motion::Format::Bvh)) {
    std::vector<motion::Clip> pieces = load_motion(file, min_frames, tpose);
    if (pieces.empty()) continue;
    auto group = std::find_if(groups.begin(), groups.end(), [&](const synth::SourceSet& g) {
      return synth::same_layout(g.clips.front().skeleton, pieces.front().skeleton);
    });
    if (group == groups.end()) {
      group = groups.insert(groups.end(), synth::SourceSet{});
      files_in_group.push_back(0);
    }
    ++files_in_group[static_cast<std::size_t>(group - groups.begin())];
    if (group->tpose.empty()) group->tpose = tpose;
    for (motion::Clip& piece : pieces) group->clips.push_back(std::move(piece));
  }
  // The group of most files; the first found among equals (paths are sorted, so this is stable).
  const auto most = std::max_element(files_in_group.begin(), files_in_group.end());
  const auto best = most == files_in_group.end() ? groups.end() : groups.begin() + (most - files_in_group.begin());
  if (best == groups.end())
    throw std::runtime_error(dir.string() + ": no BVH clip of " + std::to_string(min_frames) +
                             "+ frames to synthesise from");
  synth::prepare_rotations(*best);
  return std::move(*best);
}

std::vector<std::string> load_asf_texts(const std::vector<fs::path>& asf_files, const synth::SourceSet& amc) {
  synth::check_sources(amc);
  std::vector<std::string> texts;
  for (const fs::path& file : asf_files) {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw std::runtime_error("cannot read " + file.string());
    const motion::Skeleton skeleton = io::parse_asf(text, file.string());
    if (!synth::same_layout(skeleton, amc.clips.front().skeleton))
      throw std::runtime_error(file.string() + ": its bones differ from those of " + amc.clips.front().source);
    texts.push_back(std::move(text));
  }
  return texts;
}

}  // namespace mocapkf::batch
