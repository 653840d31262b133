#include "io/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "io/parse_error.hpp"

namespace mocapkf::io {

namespace {

using Kind = ParseError::Kind;

[[noreturn]] void fail_unreadable(const std::filesystem::path& path, const std::string& reason) {
  throw ParseError(Kind::Unreadable, path.string(), 0, 0, "cannot read the file: " + reason);
}

std::string type_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string not_regular_message(mode_t mode) {
  return "it is " + type_name(mode) + ", not a regular file (only regular files are read)";
}

// Closes the descriptor on every path out of read_text_file.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// read(2) until `want` bytes or end of file; EINTR is retried.
std::size_t read_fully(int fd, char* out, std::size_t want, const std::filesystem::path& path) {
  std::size_t got = 0;
  while (got < want) {
    const ssize_t n = ::read(fd, out + got, want - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_unreadable(path, std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  return got;
}

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t{1} << 20) && bytes % (std::uint64_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::optional<std::string> not_regular_reason(const std::filesystem::path& path) {
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0)
    return S_ISREG(target.st_mode) ? std::nullopt : std::optional<std::string>(not_regular_message(target.st_mode));
  const int error = errno;
  struct stat link {};
  if (error == ELOOP) return "a symbolic link loop (too many levels of symbolic links)";
  if (error == ENOENT && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
    return "a broken symbolic link (its target does not exist)";
  if (error == ENOENT) return "no such file";
  return std::string(std::strerror(error));
}

void prefetch_file(const std::filesystem::path& path) {
  // O_NONBLOCK: a FIFO in the file's place does not block the open; only a regular file is advised.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  struct stat st {};
  if (fd.get() < 0 || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  ::posix_fadvise(fd.get(), 0, 0, POSIX_FADV_WILLNEED);
}

std::string read_text_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  // Checked before the open, so a FIFO or device is never opened at all ...
  if (const auto reason = not_regular_reason(path)) fail_unreadable(path, *reason);
  // ... and again on the descriptor: O_NONBLOCK keeps the open of a FIFO that replaced the file
  // meanwhile from blocking, and fstat then refuses it.
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) fail_unreadable(path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) fail_unreadable(path, std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail_unreadable(path, not_regular_message(st.st_mode));
  const int flags = ::fcntl(fd.get(), F_GETFL);
  if (flags >= 0) ::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);

  const auto size = static_cast<std::uint64_t>(std::max<off_t>(st.st_size, 0));
  if (size > max_bytes)
    throw ParseError(Kind::TooLarge, path.string(), 0, 0,
                     "the file is " + std::to_string(size) + " bytes, more than the limit of " + size_text(max_bytes) +
                         " for a motion file (raise it with --max-file-mb)");

  // Sniff the head before reading the rest: binary data is refused after 4 KiB.
  constexpr std::size_t kSniff = 4096;
  std::string text(static_cast<std::size_t>(std::min<std::uint64_t>(size, kSniff)), '\0');
  text.resize(read_fully(fd.get(), text.data(), text.size(), path));
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const std::string_view before(text.data(), nul);
    const auto line = static_cast<int>(std::count(before.begin(), before.end(), '\n')) + 1;
    const std::size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
    throw ParseError(
        Kind::Binary, path.string(), line, static_cast<int>(nul - line_start) + 1,
        "control byte 0x00 at byte offset " + std::to_string(nul) + ": this is binary data, not a text motion file");
  }
  if (text.size() == kSniff) {
    // The rest, plus one byte to notice a file that grew past the limit since fstat.
    const std::size_t head = text.size();
    const std::uint64_t want = std::min<std::uint64_t>(std::max(size, std::uint64_t{head}) + 1, max_bytes + 1);
    text.resize(static_cast<std::size_t>(want));
    text.resize(head + read_fully(fd.get(), text.data() + head, text.size() - head, path));
    if (text.size() > max_bytes)
      throw ParseError(
          Kind::TooLarge, path.string(), 0, 0,
          "the file grew past the limit of " + size_text(max_bytes) + " for a motion file while it was read");
    // A file that grew since fstat (a capture still being written): read what follows.
    char chunk[65536];
    while (const std::size_t got = read_fully(fd.get(), chunk, sizeof chunk, path)) {
      if (text.size() + got > max_bytes)
        throw ParseError(
            Kind::TooLarge, path.string(), 0, 0,
            "the file grew past the limit of " + size_text(max_bytes) + " for a motion file while it was read");
      text.append(chunk, got);
    }
  }
  return text;
}

void write_text_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  // Into a temporary file next to it, renamed over `path` once complete: a full disk or a crash
  // never leaves a half-written file, and a symlink at `path` is replaced, not followed.
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid());
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) {
    // The user's path, not the temporary one: that is the file they asked for.
    const int error = errno;
    std::error_code ec;
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    if (!std::filesystem::is_directory(folder, ec))
      throw std::runtime_error("cannot write " + path.string() + ": no folder " + folder.string());
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
  }
  write(out);
  out.close();
  std::error_code ec;
  if (!out) {
    const int error = errno;
    std::filesystem::remove(temp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error) +
                             (error == ENOSPC ? " (the disk is full)" : ""));
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace mocapkf::io
