#pragma once
// Whole files in and out, for the text motion readers and writers.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace mocapkf::io {

// Why `path` cannot be read as a motion file, or nullopt when it is a regular file (directly
// or through symbolic links). Only regular files are ever opened: a FIFO would block the open,
// a device such as /dev/zero never ends. The reason names the file type ("a FIFO (named pipe)",
// "a character device", "a symbolic link loop", "a broken symbolic link", ...). Never opens it.
std::optional<std::string> not_regular_reason(const std::filesystem::path& path);

// The file's bytes, at most `max_bytes` of them. Opens regular files only, without blocking
// (O_NONBLOCK, then fstat of the open descriptor, so a file swapped for a FIFO between the check
// and the open is still refused). Throws ParseError(Unreadable) naming the file and the reason,
// and ParseError(TooLarge) naming the limit when the file is larger than `max_bytes`. Sniffs
// first: a NUL byte in the first 4 KiB is ParseError(Binary) before the rest is read, so a huge
// sparse or binary file costs 4 KiB, not its size.
std::string read_text_file(const std::filesystem::path& path, std::uint64_t max_bytes);

// Asks the kernel to start reading a regular file into the page cache now (posix_fadvise
// WILLNEED), so that a later read_text_file of it finds its bytes there instead of waiting for
// the disk: a caller that knows which files come next overlaps their reading with other work.
// Does nothing for anything else or on any error (the later read reports it).
void prefetch_file(const std::filesystem::path& path);

// Lets `write` fill a temporary file next to `path`, then renames it over `path` (atomic: never
// half a file; a symlink at `path` is replaced, not followed). Throws std::runtime_error naming
// the file and the system's reason (a full disk says so) when the bytes do not reach it.
void write_text_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace mocapkf::io
