#include "db/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string_view>
#include <utility>

#include "db/shards.hpp"
#include "db/sqlite.hpp"

namespace mocapkf::db {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw DbError(file.string() + ": " + what + ": " + std::strerror(errno));
}

int open_lock_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) fail(file, "cannot create the index's lock file");
  return fd;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

// Replaces the file's content with this process's pid, host and start time.
void record_holder(int fd, const std::filesystem::path& file) {
  // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on a chain of string operator+.
  std::string text = "pid=";
  text.append(std::to_string(::getpid()))
      .append("\nhost=")
      .append(host_name())
      .append("\nsince=")
      .append(utc_now())
      .append("\n");
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    fail(file, "cannot write the index's lock file");
}

}  // namespace

std::string LockHolder::describe() const {
  std::string out;
  auto add = [&out](std::string_view label, const std::string& value) {
    if (!out.empty()) out.push_back(' ');
    out.append(label).append(value);
  };
  if (pid > 0) add("pid ", std::to_string(pid));
  if (!host.empty()) add("on host ", host);
  if (!since.empty()) add("since ", since);
  return out;
}

std::filesystem::path RunLock::lock_file(const std::filesystem::path& db) { return db.string() + ".lock"; }

LockHolder read_lock_holder(const std::filesystem::path& db) {
  LockHolder holder;
  std::ifstream in(RunLock::lock_file(db));
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "pid")
      std::from_chars(value.data(), value.data() + value.size(), holder.pid);
    else if (key == "host")
      holder.host = value;
    else if (key == "since")
      holder.since = value;
  }
  return holder;
}

std::optional<RunLock> RunLock::try_acquire(const std::filesystem::path& db, LockHolder& holder) {
  const std::filesystem::path file = lock_file(db);
  const int fd = open_lock_file(file);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    errno = error;
    if (error != EWOULDBLOCK) fail(file, "cannot lock the index's lock file");
    holder = read_lock_holder(db);
    return std::nullopt;
  }
  return RunLock(fd, file);
}

RunLock RunLock::acquire(const std::filesystem::path& db) {
  const std::filesystem::path file = lock_file(db);
  const int fd = open_lock_file(file);
  int rc;
  while ((rc = ::flock(fd, LOCK_EX)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int error = errno;
    ::close(fd);
    errno = error;
    fail(file, "cannot lock the index's lock file");
  }
  return RunLock(fd, file);
}

RunLock::RunLock(int fd, const std::filesystem::path& file) : fd_(fd) {
  try {
    record_holder(fd_, file);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace mocapkf::db
