#pragma once
// The per-clip record: the one value that crosses from the analysis into batch/ (which makes
// records) and db/ (which stores them). Neither depends on the other; both speak this.
#include <cstdint>
#include <optional>
#include <string>

#include "analysis/analyse.hpp"

namespace mocapkf::analysis {

struct ClipMeta {
  std::string path;           // relative to the indexed directory, '/'-separated
  std::int64_t size = 0;      // bytes (for AMC: the AMC's own size)
  std::int64_t mtime_ns = 0;  // modification time, ns since the epoch (AMC: max of AMC and ASF)
  std::string format;         // "bvh" or "asf/amc"
  std::string asf_path;       // the paired ASF (relative), empty for BVH
  std::string subject;        // "01" for CMU trial 01_02, else empty
  std::string trial;          // "01_02" for CMU trials, else the file stem
  std::string description;    // from the CMU index, a labels file, or empty
  std::string motion_type;    // walk, run, jump, ... or "unknown"
  int frames = 0;             // in the file
  double fps = 0.0;
  int joints = 0;
  int channels = 0;
  double height = 0.0;      // skeleton height, file units
  std::string length_unit;  // "in/0.45", "cm", ... or "unknown"
};

struct ClipRecord {
  ClipMeta meta;
  std::optional<analysis::ClipAnalysis> analysis;  // set when the clip was analysed
  std::optional<std::string> error;                // set when reading or analysis failed
  std::string params_key;                          // params_key(options): equal keys → no re-run
};

}  // namespace mocapkf::analysis
