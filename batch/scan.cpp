#include "batch/scan.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>
#include <system_error>

#include "io/load.hpp"
#include "io/parse_error.hpp"
#include "motion/clip.hpp"

namespace mocapkf::batch {

namespace fs = std::filesystem;

bool file_fingerprint(const fs::path& file, std::int64_t& size, std::int64_t& mtime_ns) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::is_regular_file(status)) return false;
  const auto bytes = fs::file_size(file, ec);
  if (ec) return false;
  const auto time = fs::last_write_time(file, ec);
  if (ec) return false;
  size = static_cast<std::int64_t>(bytes);
  mtime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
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
    job.error = job.relative + ": cannot read file status (vanished or a broken link?)";
    return job;
  }
  if (io::format_of(file) != motion::Format::AsfAmc) return job;
  try {
    job.asf = io::find_asf_for(file);
    job.asf_relative = relative_of(*job.asf, root);
    std::int64_t asf_size = 0;
    std::int64_t asf_mtime = 0;
    if (file_fingerprint(*job.asf, asf_size, asf_mtime)) job.mtime_ns = std::max(job.mtime_ns, asf_mtime);
  } catch (const io::ParseError& e) {
    job.error = e.what();
    // Adding an .asf to the folder changes the folder's mtime: folding it in makes an
    // incremental run retry this AMC then, and skip it while nothing changed.
    std::int64_t dir_mtime = 0;
    std::error_code ec;
    const auto dir_time = fs::last_write_time(file.parent_path(), ec);
    if (!ec) {
      dir_mtime = std::chrono::duration_cast<std::chrono::nanoseconds>(dir_time.time_since_epoch()).count();
      job.mtime_ns = std::max(job.mtime_ns, dir_mtime);
    }
  }
  return job;
}

}  // namespace

ScanReport scan_library(const fs::path& root_in) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(root_in, ec), ec);
  if (ec || !fs::is_directory(root, ec))
    throw std::runtime_error(root_in.string() + ": not a folder (or not readable)");

  ScanReport report;
  std::vector<fs::path> files;
  // Directory symlinks are not followed (the default): a link loop cannot recurse forever.
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  if (ec) throw std::runtime_error(root_in.string() + ": cannot list folder: " + ec.message());
  for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
    if (ec) {
      report.warnings.push_back(relative_of(it->path(), root) + ": " + ec.message());
      ec.clear();
      continue;
    }
    std::error_code type_ec;
    if (it->is_directory(type_ec)) continue;
    const motion::Format format = io::format_of(it->path());
    if (format == motion::Format::Unknown) {
      ++report.ignored;
      continue;
    }
    files.push_back(it->path());
  }
  std::sort(files.begin(), files.end(), [&](const fs::path& a, const fs::path& b) {
    return a.generic_string() < b.generic_string();
  });
  report.jobs.reserve(files.size());
  for (const fs::path& f : files) report.jobs.push_back(make_job(f, root));
  return report;
}

}  // namespace mocapkf::batch
