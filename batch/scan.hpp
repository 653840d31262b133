#pragma once
// Walking a library: every motion file under a folder, in a deterministic order.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mocapkf::batch {

// One motion file to index. A file whose skeleton cannot be paired still becomes a Job, with
// `error` set, so the failure is recorded rather than silently dropped.
struct Job {
  std::filesystem::path file;                // absolute path of the .bvh or .amc
  std::string relative;                      // path relative to the library root, '/'-separated
  std::optional<std::filesystem::path> asf;  // the paired skeleton of an .amc
  std::string asf_relative;
  std::int64_t size = 0;             // bytes (AMC: the AMC's size)
  std::int64_t mtime_ns = 0;         // AMC: the later of AMC and ASF, so a new ASF re-indexes
  std::optional<std::string> error;  // pairing or stat failure
};

// A folder the walk could not read completely (permission denied, too many open files, removed
// mid-walk, ...): the files under it are unknown, so nothing under it may be pruned.
struct FolderError {
  std::string relative;  // '/'-separated, relative to the root, with a trailing '/' ("a/b/")
  std::string error;     // "a/b/: cannot list the folder: Permission denied"
};

struct ScanReport {
  std::vector<Job> jobs;                // sorted by `relative`
  std::vector<FolderError> unreadable;  // sorted by `relative`
  int ignored = 0;                      // files that are not motion files (.asf, .txt, ...)

  // True when `relative` lies under a folder that was not fully read.
  bool incomplete_under(std::string_view relative) const;
};

// Finds .bvh and .amc files (extensions case-insensitive) under `root`. Does not follow
// symbolic links to folders, so link loops cannot trap it. Every folder that cannot be read
// completely is reported in `unreadable`, and the walk goes on with the others. It holds one
// directory open at a time, so depth costs no file descriptors. Throws std::runtime_error if
// `root` itself is not a readable folder.
ScanReport scan_library(const std::filesystem::path& root);

// A file time as ns since 1970-01-01 UTC (Unix time), what the index stores as mtime_ns.
std::int64_t unix_ns(std::filesystem::file_time_type time);
// Size and modification time of a file (unix_ns); false if it cannot be stat'ed.
bool file_fingerprint(const std::filesystem::path& file, std::int64_t& size, std::int64_t& mtime_ns);
// What the index stores as a motion file's size and mtime (Job::size, Job::mtime_ns): the file's
// size, and its mtime or, for an AMC (`asf` not empty), the later of its own and its skeleton's,
// so a new skeleton re-indexes the clip (a skeleton that cannot be stat'ed adds nothing). False
// if `file` cannot be stat'ed.
bool source_fingerprint(const std::filesystem::path& file, const std::filesystem::path& asf, std::int64_t& size,
                        std::int64_t& mtime_ns);

}  // namespace mocapkf::batch
