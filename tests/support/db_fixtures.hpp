#pragma once
// Hand-made index records for db_test and query_cli_test: every number is chosen by the test.
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "analysis/record.hpp"
#include "test_support.hpp"

namespace mocapkf::testing {

struct MethodSpec {
  std::string method{};
  double ratio_pct = 0.0;
  double paper_error = 0.0;
  double pos_mean_pct = 0.0;
  double pos_max_pct = 0.0;
  double pos_mean_cm = std::numeric_limits<double>::quiet_NaN();
  double pos_max_cm = std::numeric_limits<double>::quiet_NaN();
  double pos_p99_pct = 0.0;
  double pos_p99_cm = std::numeric_limits<double>::quiet_NaN();
  std::optional<int> frames_within_1cm{};
  std::vector<int> keyframes{};  // default: {0, frames − 1}
};

struct ClipSpec {
  std::string path{};
  std::string motion_type = "unknown";
  int frames = 100;
  double fps = 120.0;
  std::string description{};
  std::string trial{};
  std::vector<MethodSpec> methods{};
  std::int64_t size = 1000;
  std::int64_t mtime_ns = 1'700'000'000'000'000'000;
  std::string params_key = R"({"methods":["amplitude","uniform"]})";
};

inline analysis::ClipRecord make_record(const ClipSpec& spec) {
  analysis::ClipRecord r;
  r.meta.path = spec.path;
  r.meta.size = spec.size;
  r.meta.mtime_ns = spec.mtime_ns;
  r.meta.format = spec.path.ends_with(".amc") ? "asf/amc" : "bvh";
  r.meta.trial = spec.trial;
  r.meta.description = spec.description;
  r.meta.motion_type = spec.motion_type;
  r.meta.frames = spec.frames;
  r.meta.fps = spec.fps;
  r.meta.joints = 31;
  r.meta.channels = 96;
  r.meta.height = 70.0;
  r.meta.length_unit = "in/0.45";
  r.params_key = spec.params_key;
  analysis::ClipAnalysis a;
  a.file_frames = spec.frames;
  a.first_frame = 0;
  a.frames = spec.frames;
  a.height = 70.0;
  a.explained_variance = 0.75;
  for (const MethodSpec& m : spec.methods) {
    analysis::MethodResult res;
    res.method = m.method;
    res.params = {{"interp", "linear"}};
    res.keyframes = m.keyframes.empty() ? std::vector<int>{0, spec.frames - 1} : m.keyframes;
    res.metrics.frames = spec.frames;
    res.metrics.k = static_cast<int>(std::lround(m.ratio_pct * spec.frames / 100.0));
    res.metrics.ratio_pct = m.ratio_pct;
    res.metrics.paper_error = m.paper_error;
    res.metrics.paper_rmse = std::sqrt(m.paper_error);
    res.metrics.pos_mean_pct = m.pos_mean_pct;
    res.metrics.pos_max_pct = m.pos_max_pct;
    res.metrics.pos_mean = m.pos_mean_pct * 0.7;  // % of a 70-unit skeleton
    res.metrics.pos_max = m.pos_max_pct * 0.7;
    res.metrics.pos_mean_cm = m.pos_mean_cm;
    res.metrics.pos_max_cm = m.pos_max_cm;
    res.metrics.pos_p99 = m.pos_p99_pct * 0.7;
    res.metrics.pos_p99_pct = m.pos_p99_pct;
    res.metrics.pos_p99_cm = m.pos_p99_cm;
    res.metrics.frames_within_1cm = m.frames_within_1cm;
    a.methods.push_back(std::move(res));
  }
  r.analysis = std::move(a);
  return r;
}

inline analysis::ClipRecord make_failure(const std::string& path, const std::string& error, std::int64_t size = 500,
                                         std::int64_t mtime_ns = 42) {
  analysis::ClipRecord r;
  r.meta.path = path;
  r.meta.size = size;
  r.meta.mtime_ns = mtime_ns;
  r.meta.format = "bvh";
  r.error = error;
  r.params_key = R"({"methods":["amplitude","uniform"]})";
  return r;
}

}  // namespace mocapkf::testing
