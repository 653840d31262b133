#pragma once
// Writing a whole synthetic library in parallel (see synth/synth.hpp for one clip), and loading
// the real clips it is made from.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "motion/clip.hpp"
#include "synth/synth.hpp"

namespace mocapkf::batch {

// The real clips of one BVH skeleton.
struct SkeletonSource {
  std::string name;  // e.g. "cmu_mb", "cmu_daz", "bandai"
  synth::SourceSet sources;
  double share = 0.0;  // of the BVH clips; ignored for the first (main) skeleton, which takes the rest
};

struct SynthSources {
  std::vector<SkeletonSource> bvh;     // at least one; [0] is the main skeleton
  synth::SourceSet amc;                // AMC motion read with its ASF; needed when asfamc_share > 0
  std::vector<std::string> asf_texts;  // ASF files of that skeleton, copied verbatim as NN.asf
};

struct SynthOptions {
  int clips = 100;
  std::int64_t frames_total = 0;  // 0: lengths as drawn (≈ 1,680 frames per clip on average)
  std::uint64_t seed = 1;
  int threads = 0;            // 0: all cores
  int decimals = 4;           // digits after the point, as in the CMU BVH files
  bool insert_tpose = true;   // frame 0 a T-pose when the sources had one (the cgspeed CMU BVHs)
  double asfamc_share = 0.0;  // share of the clips written as ASF/AMC pairs
};

struct SynthSummary {
  int clips = 0;
  int amc_clips = 0;
  int asf_files = 0;
  std::int64_t frames = 0;  // written, T-pose frames included
  std::int64_t bytes = 0;   // of every file written (ASF included)
  double seconds = 0.0;
  std::map<std::string, int> clips_by_source;  // skeleton name or "asf/amc" → clips
};

// Which source each clip is made from: -1 for ASF/AMC, else an index into SynthSources::bvh.
// Exact counts — round(asfamc_share · clips) AMC clips, round(share · BVH clips) for each extra
// skeleton, the main skeleton the rest — in an order shuffled by the seed.
std::vector<int> assign_sources(int clips, double asfamc_share, const std::vector<double>& extra_shares,
                                std::uint64_t seed);

// Writes clip i as `out/<subject>/<names[i]>.bvh` (or `.amc`, with one `<subject>.asf` per
// subject folder that has AMC clips) where names[i] is a CMU-style trial name "NN_MM" (subject =
// the part before '_'). Byte-identical output for a seed, whatever the thread count. `progress`
// (optional) gets the number of clips written so far, from worker threads, serialised.
// Throws std::invalid_argument for too few names or missing sources, std::runtime_error when a
// file cannot be written.
SynthSummary write_synthetic_library(const std::filesystem::path& out, const SynthSources& sources,
                                     const std::vector<std::string>& names, const SynthOptions& options,
                                     const std::function<void(int done, int total)>& progress = {});

// CMU-like trial names for n clips: `known` (e.g. the CMU index's trials) first, in order, so
// descriptions and motion types apply; then made-up subjects from 200 up, 30 trials each.
std::vector<std::string> synthetic_trial_names(int n, const std::vector<std::string>& known);

// CMU trial names ("NN_MM") sorted by subject, then trial, as numbers: 01_01, 01_02, …, 02_01,
// …, 144_xx (string order would put 102_01 before 10_01). Other names keep their order, last.
std::vector<std::string> in_subject_order(std::vector<std::string> trials);

// The motion files of `format` (Bvh or AsfAmc) under `dir`, recursively, whose file name
// starts with `prefix`, sorted by path (so sources come in the same order on every machine).
std::vector<std::filesystem::path> source_files(const std::filesystem::path& dir, motion::Format format,
                                                std::string_view prefix = "");

// The files as one source set (AMC paired with its ASF): inserted T-poses removed, the first one
// kept as the set's T-pose; files of fewer than min_frames motion frames skipped. Throws
// io::ParseError for an unreadable file and std::runtime_error naming the file when the skeletons
// differ, or when no file is usable.
synth::SourceSet load_source_set(const std::vector<std::filesystem::path>& files, int min_frames = 30);

// Of the BVH files under `dir`, the largest group sharing one skeleton, as a source set (a folder
// may also hold rest poses or other rigs).
synth::SourceSet load_largest_source_set(const std::filesystem::path& dir, int min_frames = 30);

// The ASF files' text, verbatim, after checking that each parses to the skeleton of `amc`.
// Throws io::ParseError or std::runtime_error naming the file.
std::vector<std::string> load_asf_texts(const std::vector<std::filesystem::path>& asf_files,
                                        const synth::SourceSet& amc);

}  // namespace mocapkf::batch
