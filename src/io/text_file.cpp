#include "io/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "io/parse_error.hpp"

namespace mocapkf::io {

namespace {
[[noreturn]] void fail_unreadable(const std::filesystem::path& path, const std::string& reason) {
  throw ParseError(ParseError::Kind::Unreadable, path.string(), 0, 0, "cannot read the file: " + reason);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
}  // namespace

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec) fail_unreadable(path, ec.message());
  if (std::filesystem::is_directory(status)) fail_unreadable(path, "it is a directory");

  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) fail_unreadable(path, std::strerror(errno));

  std::string text;
  if (std::filesystem::is_regular_file(status)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) fail_unreadable(path, ec.message());
    text.resize(static_cast<std::size_t>(size));
    const std::size_t got = std::fread(text.data(), 1, text.size(), file.get());
    if (std::ferror(file.get())) fail_unreadable(path, std::strerror(errno));
    text.resize(got);  // the file may have shrunk since it was measured
  }
  // Pipes and other special files have no size up front; files that grew: read what follows.
  char chunk[65536];
  while (std::size_t got = std::fread(chunk, 1, sizeof chunk, file.get())) text.append(chunk, got);
  if (std::ferror(file.get())) fail_unreadable(path, std::strerror(errno));
  return text;
}

void write_text_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open " + path.string() + " for writing: " + std::strerror(errno));
  write(out);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
}

}  // namespace mocapkf::io
