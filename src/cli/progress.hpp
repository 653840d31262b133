#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#include <cstdint>
#include <string>

namespace mocapkf::cli {

class ProgressBar {
 public:
  ProgressBar();  // enabled iff stderr is a TTY
  bool enabled() const { return enabled_; }
  // done/total items, a rate figure for the middle ("12.3k frames/s"), and extra text.
  void update(int done, int total, double elapsed_s, const std::string& rate, const std::string& extra);
  void finish();  // clears the line

 private:
  bool enabled_;
  bool drawn_ = false;
};

// 1234567 → "1.23M", 4321 → "4.32k".
std::string human_count(double value);
// 75 → "1:15", 3700 → "1:01:40".
std::string human_duration(double seconds);

}  // namespace mocapkf::cli
