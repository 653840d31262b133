#pragma once
// One `index` run per database at a time. The run holds an exclusive flock(2) on `<db>.lock`
// for as long as it writes, and records in it who it is; the kernel drops the lock when the
// process ends, however it ends (kill -9 included), so a lock is never stale. The file stays
// after the run: removing it would let two later runs lock two different files.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace mocapkf::db {

// What a holder wrote into the lock file (empty fields while it has not written them yet).
struct LockHolder {
  std::int64_t pid = 0;
  std::string host;
  std::string since;  // UTC, ISO 8601

  // "pid 1234 on host hal since 2026-12-15T07:20:00Z", or "" when nothing is known.
  std::string describe() const;
};

class RunLock {
 public:
  // `<db>.lock`.
  static std::filesystem::path lock_file(const std::filesystem::path& db);
  // Takes the lock, or returns nullopt and fills `holder` when another process holds it.
  // Throws DbError naming the lock file when it cannot be created or locked.
  static std::optional<RunLock> try_acquire(const std::filesystem::path& db, LockHolder& holder);
  // Waits until the lock is free, then takes it.
  static RunLock acquire(const std::filesystem::path& db);

  ~RunLock();
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  RunLock(int fd, const std::filesystem::path& file);
  int fd_ = -1;
};

// The holder recorded in `<db>.lock` (all fields empty when there is none).
LockHolder read_lock_holder(const std::filesystem::path& db);

}  // namespace mocapkf::db
