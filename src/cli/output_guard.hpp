#pragma once
// Whether a command may write an output file: never over what it reads, and over an existing
// file only with --force.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mocapkf::cli {

// Why `out` may not be written, or "" when it may: an existing file needs `force`, and a file at
// or under `protect` (the indexed library, or the input file itself) is never overwritten, not
// even with `force`; `what` names `protect` in the message ("the indexed library").
std::string output_refusal(const std::filesystem::path& out, const std::filesystem::path& protect, bool force,
                           const std::string& what);

// An output option and the file it names, if given.
struct NamedOutput {
  std::string option;  // "--keyframes"
  const std::optional<std::string>* path;
};

// Why two of `outputs` may not be written, or "": one file named by two options would be written
// twice, the second replacing the first.
std::string shared_output_refusal(const std::vector<NamedOutput>& outputs);

}  // namespace mocapkf::cli
