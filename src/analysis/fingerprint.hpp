#pragma once
// What an index holds for one path, enough to decide whether an incremental run can skip it.
// db/ reads it from the index, batch/ decides with it; neither includes the other.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mocapkf::analysis {

struct Fingerprint {
  std::int64_t size = 0;
  std::int64_t mtime_ns = 0;
  std::string params_key;
  bool failed = false;  // the path's last result was a failure (recorded in `failures`)

  bool matches(std::int64_t file_size, std::int64_t file_mtime_ns, std::string_view key) const {
    return size == file_size && mtime_ns == file_mtime_ns && params_key == key;
  }
};

// A snapshot of every path's fingerprint, taken once at the start of a run so that a scanning
// thread can consult it while the writer writes.
class Fingerprints {
 public:
  // nullptr when the path is neither indexed nor recorded as failed.
  const Fingerprint* find(std::string_view path) const;
  // True when the path was indexed — or failed — with this size, mtime and params key.
  bool unchanged(std::string_view path, std::int64_t size, std::int64_t mtime_ns, std::string_view params_key) const;
  std::size_t size() const { return by_path_.size(); }
  std::vector<std::string> paths() const;  // sorted
  void add(std::string path, Fingerprint fingerprint);

 private:
  std::map<std::string, Fingerprint, std::less<>> by_path_;
};

}  // namespace mocapkf::analysis
