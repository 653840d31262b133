#pragma once
// Whole files in and out, for the text motion readers and writers.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace mocapkf::io {

// The file's bytes. Throws ParseError(Unreadable) naming the file and the system's reason.
std::string read_text_file(const std::filesystem::path& path);

// Creates (or truncates) `path` and lets `write` fill it. Throws std::runtime_error naming the
// file and the system's reason when it cannot be opened or the bytes do not reach it.
void write_text_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace mocapkf::io
