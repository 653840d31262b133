#include "cli/output_guard.hpp"

namespace mocapkf::cli {

namespace fs = std::filesystem;

std::string output_refusal(const fs::path& out, const fs::path& protect, bool force, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out, ec))) return "";
  const fs::path target = fs::weakly_canonical(out, ec);
  const fs::path guarded = fs::weakly_canonical(protect, ec);
  const std::string relative = target.lexically_relative(guarded).generic_string();
  if (!relative.empty() && relative.rfind("..", 0) != 0)
    return out.string() + " is " + (relative == "." ? what : "a file of " + what) + " (" + guarded.string() +
           "); it is never overwritten";
  if (!force) return out.string() + " exists; pass --force to overwrite it";
  return "";
}

std::string shared_output_refusal(const std::vector<NamedOutput>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const std::optional<std::string>& a = *outputs[i].path;
      const std::optional<std::string>& b = *outputs[j].path;
      std::error_code ec;
      if (a && b && fs::weakly_canonical(*a, ec) == fs::weakly_canonical(*b, ec))
        return outputs[i].option + " and " + outputs[j].option + " name the same file (" + *b + "); give each its own";
    }
  return "";
}

}  // namespace mocapkf::cli
