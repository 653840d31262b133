#include "analysis/fingerprint.hpp"

namespace mocapkf::analysis {

const Fingerprint* Fingerprints::find(std::string_view path) const {
  const auto it = by_path_.find(path);
  return it == by_path_.end() ? nullptr : &it->second;
}

bool Fingerprints::unchanged(std::string_view path, std::int64_t size, std::int64_t mtime_ns,
                             std::string_view params_key) const {
  const Fingerprint* fp = find(path);
  return fp != nullptr && fp->matches(size, mtime_ns, params_key);
}

void Fingerprints::add(std::string path, Fingerprint fingerprint) {
  by_path_.insert_or_assign(std::move(path), std::move(fingerprint));
}

std::vector<std::string> Fingerprints::paths() const {
  std::vector<std::string> out;
  out.reserve(by_path_.size());
  for (const auto& [path, fingerprint] : by_path_) out.push_back(path);
  return out;
}

}  // namespace mocapkf::analysis
