#include "batch/scan.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <system_error>

#include "io/load.hpp"
#include "io/parse_error.hpp"
#include "io/text_file.hpp"
#include "motion/clip.hpp"

namespace mocapkf::batch {

namespace fs = std::filesystem;

std::int64_t unix_ns(fs::file_time_type time) {
  // file_clock's epoch is the library's own (libstdc++: 2174): convert to system_clock's, 1970.
  const auto since_1970 = std::chrono::file_clock::to_sys(time).time_since_epoch();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(since_1970).count();
}

bool file_fingerprint(const fs::path& file, std::int64_t& size, std::int64_t& mtime_ns) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::is_regular_file(status)) return false;
  const auto bytes = fs::file_size(file, ec);
  if (ec) return false;
  const auto time = fs::last_write_time(file, ec);
  if (ec) return false;
  size = static_cast<std::int64_t>(bytes);
  mtime_ns = unix_ns(time);
  return true;
}

namespace {

// An AMC's fingerprint takes the later of its own and its skeleton's mtime.
void fold_skeleton_mtime(const fs::path& asf, std::int64_t& mtime_ns) {
  std::int64_t asf_size = 0;
  std::int64_t asf_mtime = 0;
  if (file_fingerprint(asf, asf_size, asf_mtime)) mtime_ns = std::max(mtime_ns, asf_mtime);
}

}  // namespace

bool source_fingerprint(const fs::path& file, const fs::path& asf, std::int64_t& size, std::int64_t& mtime_ns) {
  if (!file_fingerprint(file, size, mtime_ns)) return false;
  if (!asf.empty()) fold_skeleton_mtime(asf, mtime_ns);
  return true;
}

namespace {

std::string relative_of(const fs::path& file, const fs::path& root) {
  return file.lexically_relative(root).generic_string();
}

Job make_job(const fs::path& file, const fs::path& root) {
  Job job;
  job.file = file;
  job.relative = relative_of(file, root);
  if (!file_fingerprint(file, job.size, job.mtime_ns)) {
    const auto reason = io::not_regular_reason(file);
    job.error = job.relative + ": " + (reason ? *reason : std::string("vanished while the library was scanned"));
    return job;
  }
  if (io::format_of(file) != motion::Format::AsfAmc) return job;
  try {
    job.asf = io::find_asf_for(file);
    job.asf_relative = relative_of(*job.asf, root);
    fold_skeleton_mtime(*job.asf, job.mtime_ns);
  } catch (const io::ParseError& e) {
    job.error = e.what();
    // Adding an .asf to the folder changes the folder's mtime: folding it in makes an
    // incremental run retry this AMC then, and skip it while nothing changed.
    std::int64_t dir_mtime = 0;
    std::error_code ec;
    const auto dir_time = fs::last_write_time(file.parent_path(), ec);
    if (!ec) {
      dir_mtime = unix_ns(dir_time);
      job.mtime_ns = std::max(job.mtime_ns, dir_mtime);
    }
  }
  return job;
}

}  // namespace

bool ScanReport::incomplete_under(std::string_view relative) const {
  for (const FolderError& folder : unreadable)
    if (folder.relative.empty() || relative.substr(0, folder.relative.size()) == folder.relative) return true;
  return false;
}

ScanReport scan_library(const fs::path& root_in) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(root_in, ec), ec);
  if (ec || !fs::is_directory(root, ec))
    throw std::runtime_error(root_in.string() + ": not a folder (or not readable)");

  ScanReport report;
  std::vector<fs::path> files;
  // Depth first over an explicit stack of paths: each folder is listed completely and closed
  // before its subfolders are, so only one directory descriptor is ever open. Links to folders
  // are not followed (symlink_status), so a link loop cannot recurse forever.
  std::vector<fs::path> pending{root};
  while (!pending.empty()) {
    const fs::path folder = std::move(pending.back());
    pending.pop_back();
    const auto unreadable = [&](const std::string& what, const std::error_code& error) {
      std::string relative = folder == root ? std::string() : relative_of(folder, root) + "/";
      report.unreadable.push_back(
          {relative, (relative.empty() ? std::string("./") : relative) + ": " + what + ": " + error.message()});
    };
    fs::directory_iterator it(folder, ec);
    if (ec) {
      if (folder == root) throw std::runtime_error(root_in.string() + ": cannot list folder: " + ec.message());
      unreadable("cannot list the folder", ec);
      continue;
    }
    std::vector<fs::path> subfolders;
    for (const fs::directory_iterator end; it != end; it.increment(ec)) {
      std::error_code type_ec;
      const fs::file_status own = it->symlink_status(type_ec);
      if (fs::is_directory(own)) {
        subfolders.push_back(it->path());
        continue;
      }
      if (fs::is_symlink(own) && fs::is_directory(fs::status(it->path(), type_ec))) continue;  // not followed
      if (io::format_of(it->path()) == motion::Format::Unknown) {
        ++report.ignored;
        continue;
      }
      files.push_back(it->path());  // FIFOs, devices, broken links: make_job records why they fail
    }
    if (ec) unreadable("the folder could not be read to the end", ec);
    std::sort(subfolders.begin(), subfolders.end(), std::greater<>());  // popped in ascending order
    for (fs::path& sub : subfolders) pending.push_back(std::move(sub));
  }
  std::sort(files.begin(), files.end(),
            [&](const fs::path& a, const fs::path& b) { return a.generic_string() < b.generic_string(); });
  std::sort(report.unreadable.begin(), report.unreadable.end(),
            [](const FolderError& a, const FolderError& b) { return a.relative < b.relative; });
  report.jobs.reserve(files.size());
  for (const fs::path& f : files) report.jobs.push_back(make_job(f, root));
  return report;
}

}  // namespace mocapkf::batch
