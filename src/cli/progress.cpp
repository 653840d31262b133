#include "cli/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace mocapkf::cli {

ProgressBar::ProgressBar() : enabled_(::isatty(STDERR_FILENO) == 1) {}

std::string human_count(double v) {
  char buffer[32];
  if (v >= 1e9)
    std::snprintf(buffer, sizeof buffer, "%.2fG", v / 1e9);
  else if (v >= 1e6)
    std::snprintf(buffer, sizeof buffer, "%.2fM", v / 1e6);
  else if (v >= 1e4)
    std::snprintf(buffer, sizeof buffer, "%.1fk", v / 1e3);
  else
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
  return buffer;
}

std::string human_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

void ProgressBar::update(int done, int total, double elapsed_s, const std::string& rate, const std::string& extra) {
  if (!enabled_) return;
  constexpr int kWidth = 28;
  const double share = total > 0 ? static_cast<double>(done) / total : 1.0;
  const int filled = static_cast<int>(share * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  const double eta = done > 0 ? elapsed_s * (total - done) / done : NAN;
  std::fprintf(stderr, "\r[%s] %d/%d  %s  ETA %s  %s\033[K", bar.c_str(), done, total, rate.c_str(),
               human_duration(eta).c_str(), extra.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\r\033[K");
  drawn_ = false;
}

}  // namespace mocapkf::cli
