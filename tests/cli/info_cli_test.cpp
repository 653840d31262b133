// `mocapkf info` end to end: runs the built binary on fixtures and checks what it prints and
// its exit codes.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
const fs::path kData = MOCAPKF_TEST_DATA;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string quoted(const std::string& s) {
  std::string out = "'";
  out.append(s).append("'");
  return out;
}

// Runs `mocapkf ARGS`, capturing stdout (pipe) and stderr (a temp file).
RunResult run(const std::vector<std::string>& args) {
  const fs::path err_file = fs::temp_directory_path() / ("mocapkf_info_test_" + std::to_string(::getpid()) + ".err");
  std::string command = quoted(MOCAPKF_BINARY);
  for (const std::string& a : args) command.append(" ").append(quoted(a));
  command.append(" 2>").append(quoted(err_file.string()));
  RunResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  r.err.assign(std::istreambuf_iterator<char>(err), {});
  fs::remove(err_file);
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::set<std::string> keys_of(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (const auto& item : object.items()) keys.insert(item.key());
  return keys;
}

const std::string kAmc01 = (kData / "cmu_asfamc" / "01_01.amc").string();
const std::string kAmc09 = (kData / "cmu_asfamc" / "09_06-run.amc").string();
const std::string kBvh01 = (kData / "cmu_mb" / "01_01.bvh").string();

TEST(InfoCliTest, JsonForAsfAmc) {
  const RunResult r = run({"info", "--json", kAmc01, kAmc09});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  const nlohmann::json a = nlohmann::json::parse(lines[0]);
  const nlohmann::json b = nlohmann::json::parse(lines[1]);
  const std::set<std::string> expected_keys = {"file",       "format", "joints",     "channels", "frames",
                                               "frame_time", "fps",    "duration_s", "height",   "up_axis"};
  EXPECT_EQ(keys_of(a), expected_keys);
  EXPECT_EQ(keys_of(b), expected_keys);
  EXPECT_EQ(a.at("file"), kAmc01);
  EXPECT_EQ(a.at("format"), "asf/amc");
  EXPECT_EQ(a.at("joints"), 31);    // root + 30 ASF bones
  EXPECT_EQ(a.at("channels"), 62);  // the CMU dof count
  EXPECT_EQ(a.at("frames"), 2751);  // frame-number lines in 01_01.amc
  EXPECT_DOUBLE_EQ(a.at("frame_time").get<double>(), 1.0 / 120.0);
  EXPECT_DOUBLE_EQ(a.at("fps").get<double>(), 120.0);
  EXPECT_NEAR(a.at("duration_s").get<double>(), 2751.0 / 120.0, 1e-12);
  // Rest pose of 01.asf from its direction·length y components: head top (lowerback … head,
  // +11.4264) minus the lowest toe tip (rhipjoint … rtoes, -16.2890) = 27.7154 units.
  EXPECT_NEAR(a.at("height").get<double>(), 27.7154, 1e-4);
  EXPECT_EQ(b.at("frames"), 141);
  EXPECT_NEAR(b.at("height").get<double>(), 27.8381, 1e-4);  // same sums over 09-run.asf
}

TEST(InfoCliTest, TableForHumans) {
  const RunResult r = run({"info", kAmc01, kAmc09});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[0].rfind("file", 0), 0u) << lines[0];
  for (const char* column :
       {"format", "joints", "channels", "frames", "frame time", "fps", "duration s", "height", "unit", "height cm"})
    EXPECT_NE(lines[0].find(column), std::string::npos) << column;
  EXPECT_EQ(lines[1].rfind(kAmc01, 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find(" 2751 "), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("in/0.45"), std::string::npos) << lines[1];
  // 27.7154 units × 2.54/0.45 cm = 156.4 cm; 2751 frames / 120 fps = 22.93 s.
  EXPECT_NE(lines[1].find("156.4"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("22.93"), std::string::npos) << lines[1];
  // Aligned: every column of the header starts where the rows' columns do (equal line widths
  // for right-aligned last columns).
  EXPECT_EQ(lines[1].size(), lines[0].size());
  EXPECT_EQ(lines[2].size(), lines[0].size());
}

TEST(InfoCliTest, FailingFileInJsonAndExitCode) {
  const std::string bad = (fs::path(MOCAPKF_ERROR_CORPUS) / "asfamc" / "nan.amc").string();
  const std::string tiny = (fs::path(MOCAPKF_ERROR_CORPUS) / "asfamc" / "tiny.asf").string();
  const RunResult r = run({"info", "--json", "--asf", tiny, bad, kAmc09});
  EXPECT_EQ(r.exit_code, 1);  // kExitInputFailed
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  const nlohmann::json e = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(keys_of(e), (std::set<std::string>{"file", "error"}));
  EXPECT_EQ(e.at("file"), bad);
  // The ParseError what(): file:line:col: detail ("up nan" is line 5, the value at column 4).
  EXPECT_EQ(e.at("error").get<std::string>().rfind(bad + ":5:4: ", 0), 0u) << e.at("error");
  // --asf applies to every .amc: 09_06-run.amc against the 2-bone tiny.asf names unknown bones.
  const nlohmann::json second = nlohmann::json::parse(lines[1]);
  EXPECT_NE(second.at("error").get<std::string>().find("lowerback"), std::string::npos) << second;
}

TEST(InfoCliTest, FailingFileGoesToStderrWithoutJson) {
  const std::string missing = (kData / "cmu_asfamc" / "77_01.amc").string();
  const std::string asf = (kData / "cmu_asfamc" / "01.asf").string();
  const RunResult r = run({"info", asf, kAmc09, missing});
  EXPECT_EQ(r.exit_code, 1);
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;  // header + the one good file
  EXPECT_EQ(out[1].rfind(kAmc09, 0), 0u);
  const std::vector<std::string> err = lines_of(r.err);
  ASSERT_EQ(err.size(), 2u) << r.err;
  EXPECT_NE(err[0].find(asf), std::string::npos) << err[0];
  EXPECT_NE(err[0].find("skeleton"), std::string::npos) << err[0];
  EXPECT_NE(err[1].find(missing), std::string::npos) << err[1];
}

TEST(InfoCliTest, NoFileIsUsageError) { EXPECT_EQ(run({"info"}).exit_code, 2); }

TEST(InfoCliTest, Bvh) {
  const RunResult r = run({"info", "--json", kBvh01});
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(lines_of(r.out).at(0));
  EXPECT_EQ(j.at("format"), "bvh");
  EXPECT_EQ(j.at("joints"), 31);    // ROOT + JOINTs of the MotionBuilder skeleton
  EXPECT_EQ(j.at("channels"), 96);  // fixture README: 96 values per line
  EXPECT_EQ(j.at("frames"), 2752);
  EXPECT_DOUBLE_EQ(j.at("frame_time").get<double>(), 0.0083333);
  // Same subject, same rest pose (the conversion keeps ASF units) minus the thorax bone the MB
  // skeleton drops: 27.7154 - 2.06488 × 0.999531 (thorax direction y) = 25.6515.
  EXPECT_NEAR(j.at("height").get<double>(), 25.6515, 1e-3);
}

}  // namespace
