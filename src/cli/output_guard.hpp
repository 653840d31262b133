#pragma once
// Whether a command may write an output file: never over what it reads, and over an existing
// file only with --force.
#include <filesystem>
#include <string>

namespace mocapkf::cli {

// Why `out` may not be written, or "" when it may: an existing file needs `force`, and a file at
// or under `protect` (the indexed library, or the input file itself) is never overwritten, not
// even with `force`; `what` names `protect` in the message ("the indexed library").
std::string output_refusal(const std::filesystem::path& out, const std::filesystem::path& protect, bool force,
                           const std::string& what);

}  // namespace mocapkf::cli
