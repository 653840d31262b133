// `export CLIP --gltf OUT.glb` and `extract FILE --gltf OUT.glb` end to end: what they write, what
// they refuse, and that the index never changes. (The files' content is checked by
// tests/gltf/gltf_writer_test.cpp and re-imported by tests/gltf/reimport.test.mjs.)
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Result = mocapkf::testing::CliResult;

const fs::path kData = MOCAPKF_TEST_DATA;

std::string q(const fs::path& p) { return mocapkf::testing::shell_quoted(p.string()); }

class GltfExport : public ::testing::Test {
 protected:
  void SetUp() override {
    lib_ = dir_ / "lib";
    fs::create_directories(lib_ / "a");
    fs::create_directories(lib_ / "b");
    fs::copy_file(kData / "cmu_daz/09_06.bvh", lib_ / "a/09_06.bvh");
    fs::copy_file(kData / "cmu_daz/02_03.bvh", lib_ / "a/02_03.bvh");
    fs::copy_file(kData / "cmu_daz/02_03.bvh", lib_ / "b/02_03.bvh");  // "02_03" matches two clips
    db_ = dir_ / "index.sqlite";
    ASSERT_EQ(run("index " + q(lib_) + " --db " + q(db_) + " --json").exit_code, 0);
  }
  Result run(const std::string& args) const { return mocapkf::testing::run_cli_line(args, "timeout 120 "); }
  Result export_gltf(const std::string& clip, const fs::path& out, const std::string& extra = "") const {
    return run("export " + clip + " --db " + q(db_) + " --gltf " + q(out) + " " + extra);
  }
  std::string show(const std::string& clip) const { return run("show " + clip + " --db " + q(db_) + " --json").out; }

  mocapkf::testing::TempDir dir_{"mocapkf_gltf_export"};
  fs::path lib_, db_;
};

TEST_F(GltfExport, WritesTheIndexedKeysOnTheFilesTimelineAndLeavesTheIndexAlone) {
  const std::string before = mocapkf::testing::read_file(db_);
  const json clip = json::parse(show("09_06"));
  const fs::path out = dir_ / "09_06.glb";
  const Result r = export_gltf("09_06", out, "--method uniform --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json* uniform = nullptr;
  for (const json& m : clip["methods"])
    if (m["method"] == "uniform") uniform = &m;
  ASSERT_NE(uniform, nullptr) << clip.dump();
  EXPECT_EQ(j["gltf"]["keys"], (*uniform)["keyframes"].size());
  EXPECT_EQ(j["gltf"]["sampler"], "LINEAR");
  EXPECT_EQ(mocapkf::testing::read_file(out).substr(0, 4), "glTF");
  // The file says where its keys sit: file frame = analysed index + the 5 frames left out.
  const std::string bytes = mocapkf::testing::read_file(out);
  const std::uint32_t json_length = *reinterpret_cast<const std::uint32_t*>(bytes.data() + 12);
  const json doc = json::parse(bytes.substr(20, json_length));
  const json& info = doc["asset"]["extras"]["mocapkf"];
  EXPECT_EQ(info["first_frame"], 5);
  ASSERT_EQ(info["keys"].size(), (*uniform)["keyframes"].size());
  for (std::size_t i = 0; i < info["keys"].size(); ++i)
    EXPECT_EQ(info["keys"][i].get<int>(), (*uniform)["keyframes"][i].get<int>() + 5);
  // glTF LINEAR is slerp: the index's linear figures are not the file's, and export says so.
  EXPECT_EQ(j["gltf"]["interp"], "linear");
  const Result text = export_gltf("09_06", out, "--method uniform --force");
  EXPECT_NE(text.err.find("glTF LINEAR is slerp"), std::string::npos) << text.err;
  EXPECT_EQ(mocapkf::testing::read_file(db_), before);  // nothing in the index changed
}

// A row indexed under cubic exports as CUBICSPLINE without --interp (its own interpolation), and
// the file plays the error the index stored for it; --interp cubic does the same for a linear row,
// and extract writes it too.
TEST_F(GltfExport, CubicRowsAndInterpCubicWriteCubicSplineThatPlaysTheIndexedError) {
  const fs::path cubic_db = dir_ / "cubic.sqlite";
  ASSERT_EQ(run("index " + q(lib_ / "a") + " --db " + q(cubic_db) + " --interp cubic --json").exit_code, 0);
  const json clip = json::parse(run("show 09_06 --db " + q(cubic_db) + " --json").out);
  const json* budget = nullptr;
  for (const json& m : clip["methods"])
    if (m["method"] == "budget") budget = &m;
  ASSERT_NE(budget, nullptr) << clip.dump();
  ASSERT_EQ((*budget)["params"]["interp"], "cubic");
  const fs::path out = dir_ / "cubic.glb";
  Result r = run("export 09_06 --db " + q(cubic_db) + " --method budget --gltf " + q(out) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["gltf"]["sampler"], "CUBICSPLINE");
  EXPECT_EQ(j["gltf"]["interp"], "cubic");
  EXPECT_EQ(j["gltf"]["keys"], (*budget)["k"]);
  EXPECT_NEAR(j["gltf"]["played"]["pos_mean_units"].get<double>(), (*budget)["pos_mean_units"].get<double>(), 1e-6);
  EXPECT_NEAR(j["gltf"]["played"]["pos_max_units"].get<double>(), (*budget)["pos_max_units"].get<double>(), 1e-6);
  const std::string bytes = mocapkf::testing::read_file(out);
  EXPECT_NE(bytes.find("\"CUBICSPLINE\""), std::string::npos);
  EXPECT_EQ(bytes.find("\"LINEAR\""), std::string::npos);

  r = export_gltf("09_06", out, "--method uniform --interp cubic --force --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["gltf"]["sampler"], "CUBICSPLINE");
  r = run("extract " + q(lib_ / "a/09_06.bvh") + " --interp cubic --gltf " + q(out) + " --force --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["gltf"]["sampler"], "CUBICSPLINE");
  EXPECT_NEAR(j["gltf"]["played"]["pos_mean_units"].get<double>(), j["pos_mean_units"].get<double>(), 1e-6);
}

TEST_F(GltfExport, AClipThatMatchesNothingOrSeveralIsAnError) {
  const fs::path out = dir_ / "x.glb";
  Result r = export_gltf("no_such_clip", out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no clip matches 'no_such_clip'"), std::string::npos) << r.err;
  r = export_gltf("02_03", out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is ambiguous; 2 clips match"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(GltfExport, RefusesExistingUnwritableAndLibraryFiles) {
  const fs::path out = dir_ / "keys.glb";
  std::ofstream(out) << "precious";
  Result r = export_gltf("09_06", out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("exists; pass --force to overwrite it"), std::string::npos) << r.err;
  EXPECT_EQ(mocapkf::testing::read_file(out), "precious");
  r = export_gltf("09_06", out, "--force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(mocapkf::testing::read_file(out).substr(0, 4), "glTF");

  const std::string source = mocapkf::testing::read_file(lib_ / "a/09_06.bvh");
  r = export_gltf("09_06", lib_ / "a/09_06.bvh", "--force");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is a file of the indexed library"), std::string::npos) << r.err;
  EXPECT_EQ(mocapkf::testing::read_file(lib_ / "a/09_06.bvh"), source);

  r = export_gltf("09_06", dir_ / "missing/folder/x.glb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no folder " + (dir_ / "missing/folder").string()), std::string::npos) << r.err;

  // extract never writes over its input, not even with --force.
  const fs::path input = dir_ / "in.bvh";
  fs::copy_file(kData / "other/test_simple.bvh", input);
  r = run("extract " + q(input) + " --method uniform --k 2 --gltf " + q(input) + " --force");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is the input file"), std::string::npos) << r.err;
  EXPECT_EQ(mocapkf::testing::read_file(input), mocapkf::testing::read_file(kData / "other/test_simple.bvh"));
}

// Joint names that are not UTF-8 (and so collide once made valid) become unique valid node names, each named; a
// skeleton with no rotation channel still gets a file (its translations animated).
TEST_F(GltfExport, OddNamesAndASkeletonWithoutRotationsGiveCorrectFiles) {
  const fs::path bvh = dir_ / "names.bvh";
  std::ofstream(bvh, std::ios::binary)
      << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Xposition Yposition Zposition\n"
         "\tJOINT Arm\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 Xposition Yposition Zposition\n"
         "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 10 0\n\t\t}\n\t}\n"
         "\tJOINT B\xfe\n\t{\n\t\tOFFSET 0 -10 0\n\t\tCHANNELS 3 Xposition Yposition Zposition\n\t}\n"
         "\tJOINT B\xff\n\t{\n\t\tOFFSET 5 0 0\n\t\tCHANNELS 3 Xposition Yposition Zposition\n\t}\n}\n"
         "MOTION\nFrames: 4\nFrame Time: 0.1\n"
         "0 0 0 0 10 0 0 -10 0 5 0 0\n1 0 0 0 11 0 0 -11 0 5 1 0\n2 0 0 0 12 0 0 -12 0 5 2 0\n3 0 0 0 13 0 0 -13 0 5 3 "
         "0\n";
  const fs::path out = dir_ / "names.glb";
  const Result r = run("extract " + q(bvh) + " --method uniform --k 3 --json --gltf " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& renamed = j["gltf"]["renamed_nodes"];
  ASSERT_EQ(renamed.size(), 2u) << renamed.dump();
  // Both become "B\uFFFD" as UTF-8; the second one is made unique.
  EXPECT_EQ(renamed[0]["written"], "B\xEF\xBF\xBD");
  EXPECT_EQ(renamed[1]["written"], "B\xEF\xBF\xBD_2");
  EXPECT_NE(r.err.find("is written as 'B\xEF\xBF\xBD_2'"), std::string::npos) << r.err;
  EXPECT_EQ(j["gltf"]["channels"], 4);                                        // four translations, no rotation
  EXPECT_DOUBLE_EQ(j["gltf"]["played"]["pos_max_units"].get<double>(), 0.0);  // linear data, linear keys
  EXPECT_EQ(mocapkf::testing::read_file(out).substr(0, 4), "glTF");
}

// A 100,000-frame clip: the file holds only the keys (O(K · joints)); the clip itself is what
// takes memory (T × C doubles), as for every command that reads it.
TEST_F(GltfExport, AHundredThousandFrameClip) {
  const fs::path bvh = dir_ / "long.bvh";
  {
    std::ofstream f(bvh);
    f << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
         "Yrotation\n\tJOINT Spine\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
         "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 10 0\n\t\t}\n\t}\n}\nMOTION\nFrames: 100000\nFrame Time: 0.008333\n";
    for (int t = 0; t < 100000; ++t)
      f << t * 0.01 << " 90 0 " << 30 * std::sin(t * 0.01) << ' ' << 20 * std::cos(t * 0.013) << " 0 "
        << 10 * std::sin(t * 0.02) << " 0 0\n";
  }
  const fs::path out = dir_ / "long.glb";
  const Result r = run("extract " + q(bvh) + " --method uniform --k 500 --interp slerp --json --gltf " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["gltf"]["keys"], 500);
  // glTF LINEAR is our slerp: the file plays extract's own figures.
  EXPECT_NEAR(j["gltf"]["played"]["pos_mean_units"].get<double>(), j["pos_mean_units"].get<double>(), 1e-9);
  EXPECT_NEAR(j["gltf"]["played"]["pos_max_units"].get<double>(), j["pos_max_units"].get<double>(), 1e-9);
  EXPECT_LT(fs::file_size(out), 64u * 1024u);  // 500 keys × 3 channels, not 100,000 frames
}

}  // namespace
