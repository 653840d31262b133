#include "cli/clip_lookup.hpp"

#include <iostream>

#include "cli/text_output.hpp"

namespace mocapkf::cli {

std::optional<db::ClipDetail> find_one_clip(db::IndexReader& reader, const std::string& clip, const std::string& db,
                                            const std::string& command) {
  std::vector<db::ClipDetail> found = reader.find_clips(clip);
  if (found.size() == 1) return std::move(found.front());
  const std::string prefix = "mocapkf " + command + ": ";
  if (found.size() > 1) {
    std::cerr << prefix << "'" << printable(clip) << "' is ambiguous; " << found.size() << " clips match:\n";
    for (const auto& d : found) std::cerr << "  " << printable(d.clip.path) << '\n';
    std::cerr << "Give the relative path to choose one.\n";
    return std::nullopt;
  }
  const auto failed = reader.find_failures(clip);
  for (const auto& f : failed)
    std::cerr << prefix << printable(f.path) << " could not be indexed: " << printable(f.error) << '\n';
  if (failed.empty()) std::cerr << prefix << "no clip matches '" << printable(clip) << "' in " << db << '\n';
  return std::nullopt;
}

std::filesystem::path library_root(db::IndexReader& reader, const db::ClipDetail& clip,
                                   const std::optional<std::string>& root) {
  if (root) return *root;
  if (!clip.run_id) return {};
  const nlohmann::json params = reader.run_params(*clip.run_id);
  if (params.is_object() && params.contains("dir") && params["dir"].is_string())
    return params["dir"].get<std::string>();
  return {};
}

}  // namespace mocapkf::cli
