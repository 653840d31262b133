#pragma once
// Reading a whole file into memory with one read, for the text motion readers.
#include <filesystem>
#include <string>

namespace mocapkf::io {

// The file's bytes. Throws ParseError(Unreadable) naming the file and the system's reason.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace mocapkf::io
