#pragma once
// Walking a library: every motion file under a folder, in a deterministic order.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mocapkf::batch {

// One motion file to index. A file whose skeleton cannot be paired still becomes a Job, with
// `error` set, so the failure is recorded rather than silently dropped.
struct Job {
  std::filesystem::path file;          // absolute path of the .bvh or .amc
  std::string relative;                // path relative to the library root, '/'-separated
  std::optional<std::filesystem::path> asf;  // the paired skeleton of an .amc
  std::string asf_relative;
  std::int64_t size = 0;               // bytes (AMC: the AMC's size)
  std::int64_t mtime_ns = 0;           // AMC: the later of AMC and ASF, so a new ASF re-indexes
  std::optional<std::string> error;    // pairing or stat failure
};

struct ScanReport {
  std::vector<Job> jobs;               // sorted by `relative`
  std::vector<std::string> warnings;   // unreadable folders, broken links, ...
  int ignored = 0;                     // files that are not motion files (.asf, .txt, ...)
};

// Finds .bvh and .amc files (extensions case-insensitive) under `root`. Does not follow
// symbolic links to folders, so link loops cannot trap it; unreadable folders are skipped with
// a warning. Throws std::runtime_error if `root` is not a readable folder.
ScanReport scan_library(const std::filesystem::path& root);

// Size and modification time of a file, ns since the epoch; false if it cannot be stat'ed.
bool file_fingerprint(const std::filesystem::path& file, std::int64_t& size, std::int64_t& mtime_ns);

}  // namespace mocapkf::batch
