// The parse floor: how fast this machine can read a library's files and turn every number of
// their motion data into doubles, doing nothing else. scripts/bench.sh compares `mocapkf index`
// against it. Usage: parse_floor DIR THREADS  → one JSON line.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Parses every numeric token after the BVH "Frame Time:" line (AMC: after ":DEGREES"; bone
// names are skipped) into `values`, reusing its storage.
std::size_t parse_numbers(const std::string& text, std::vector<double>& values) {
  std::size_t pos = text.find("Frame Time:");
  if (pos == std::string::npos) pos = text.find(":DEGREES");
  if (pos == std::string::npos) return 0;
  pos = text.find('\n', pos);
  if (pos == std::string::npos) return 0;
  values.clear();
  const char* p = text.data() + pos;
  const char* end = text.data() + text.size();
  while (p < end) {
    while (p < end && is_space(*p)) ++p;
    if (p >= end) break;
    double v;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec == std::errc()) {
      values.push_back(v);
      p = next;
    } else {
      while (p < end && !is_space(*p)) ++p;  // a bone name
    }
  }
  return values.size();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: parse_floor DIR THREADS\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(argv[1])) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".bvh" || ext == ".amc") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  const int threads = std::max(1, std::atoi(argv[2]));

  std::atomic<std::size_t> next{0}, bytes{0}, values{0};
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      std::string buffer;
      std::vector<double> numbers;
      for (std::size_t i; (i = next++) < files.size();) {
        std::ifstream in(files[i], std::ios::binary);
        const auto size = static_cast<std::size_t>(fs::file_size(files[i]));
        buffer.resize(size);
        in.read(buffer.data(), static_cast<std::streamsize>(size));
        bytes += size;
        values += parse_numbers(buffer, numbers);
      }
    });
  for (auto& t : pool) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("{\"files\":%zu,\"bytes\":%zu,\"values\":%zu,\"threads\":%d,\"seconds\":%.6f}\n", files.size(),
              bytes.load(), values.load(), threads, seconds);
  return 0;
}
