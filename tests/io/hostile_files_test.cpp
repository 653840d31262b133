// Hostile inputs for the readers and the walk: special files are refused without being
// opened, frame times and declared sizes are bounded, and a walk reports every folder it could
// not read instead of stopping.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "analysis/analyse.hpp"
#include "batch/scan.hpp"
#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"
#include "io/parse_error.hpp"
#include "io/text_file.hpp"
#include "keyframes/saliency.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mocapkf;
using io::ParseError;
using Kind = ParseError::Kind;
using mocapkf::testing::TempDir;

const fs::path kData = MOCAPKF_TEST_DATA;

ParseError load_error(const fs::path& path, const io::LoadOptions& options = {}) {
  return mocapkf::testing::error_of<ParseError>([&] { io::load_clip(path, options); });
}

// A small valid BVH whose "Frame Time:" line says `frame_time`.
std::string bvh_with_frame_time(const std::string& frame_time) {
  const std::string text = mocapkf::testing::read_file(kData / "other/bandai2_run_normal_001.bvh");
  return std::regex_replace(text, std::regex("Frame Time:[^\\n]*"), "Frame Time: " + frame_time);
}

}  // namespace

// ---------------------------------------------------------------- special files (item 1)

TEST(SpecialFiles, AFifoIsRefusedWithoutBlocking) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "x.bvh").c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  const ParseError e = load_error(dir / "x.bvh");  // would block forever if the FIFO were opened
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_EQ(e.kind(), Kind::Unreadable);
  EXPECT_NE(std::string(e.what()).find("FIFO (named pipe), not a regular file"), std::string::npos) << e.what();
}

TEST(SpecialFiles, PrefetchingTouchesOnlyRegularFilesAndNeverBlocks) {
  // browse prefetches the next clips' files: a FIFO, a device, a folder or a missing name in
  // their place must not block it or throw (the read that follows reports them), and a regular
  // file reads the same afterwards.
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "f.bvh").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "z.bvh");
  fs::copy_file(kData / "cmu_mb/01_01.bvh", dir / "a.bvh");
  const auto start = std::chrono::steady_clock::now();
  for (const char* name : {"f.bvh", "z.bvh", "missing.bvh", "", "a.bvh"})
    EXPECT_NO_THROW(io::prefetch_file(dir / name));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  std::ifstream in(kData / "cmu_mb/01_01.bvh", std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  EXPECT_EQ(io::read_text_file(dir / "a.bvh", 1u << 30), bytes.str());
  EXPECT_EQ(load_error(dir / "f.bvh").kind(), Kind::Unreadable);
}

TEST(SpecialFiles, ALinkToDevZeroIsACharacterDevice) {
  TempDir dir;
  fs::create_symlink("/dev/zero", dir / "z.bvh");
  const ParseError e = load_error(dir / "z.bvh");
  EXPECT_EQ(e.kind(), Kind::Unreadable);
  EXPECT_NE(std::string(e.what()).find("a character device"), std::string::npos) << e.what();
}

TEST(SpecialFiles, ASocketIsRefused) {
  TempDir dir;
  const fs::path path = dir / "s.bvh";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.string().size(), sizeof address.sun_path);
  std::strcpy(address.sun_path, path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  const ParseError e = load_error(path);
  ::close(fd);
  EXPECT_NE(std::string(e.what()).find("a socket"), std::string::npos) << e.what();
}

TEST(SpecialFiles, LinkLoopsAndBrokenLinksSayWhatTheyAre) {
  TempDir dir;
  fs::create_symlink(dir / "b.bvh", dir / "a.bvh");
  fs::create_symlink(dir / "a.bvh", dir / "b.bvh");
  fs::create_symlink(dir / "gone.bvh", dir / "broken.bvh");
  EXPECT_NE(std::string(load_error(dir / "a.bvh").what()).find("symbolic link loop"), std::string::npos);
  EXPECT_NE(std::string(load_error(dir / "broken.bvh").what()).find("broken symbolic link"), std::string::npos);
  EXPECT_NE(std::string(load_error(dir / "none.bvh").what()).find("no such file"), std::string::npos);
  EXPECT_EQ(io::not_regular_reason(dir / "a.bvh"), "a symbolic link loop (too many levels of symbolic links)");
}

TEST(SpecialFiles, ALinkToARegularFileIsRead) {
  TempDir dir;
  fs::create_symlink(kData / "cmu_mb/05_06.bvh", dir / "link.bvh");
  EXPECT_EQ(io::load_clip(dir / "link.bvh").frames(), 885);
}

TEST(SpecialFiles, AFifoSkeletonIsAMissingSkeletonNotAHang) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "01.asf").c_str(), 0600), 0);
  fs::copy_file(kData / "cmu_asfamc/09_06-run.amc", dir / "01_01.amc");
  const ParseError e = mocapkf::testing::error_of<ParseError>([&] { io::find_asf_for(dir / "01_01.amc"); });
  EXPECT_EQ(e.kind(), Kind::MissingSkeleton);
  EXPECT_NE(std::string(e.what()).find("its skeleton 01.asf cannot be used: it is a FIFO"), std::string::npos)
      << e.what();
  EXPECT_EQ(load_error(dir / "01_01.amc").kind(), Kind::MissingSkeleton);
}

// ---------------------------------------------------------------- frame time (item 2)

TEST(FrameTime, OutsideThePlausibleRangeIsABadNumber) {
  for (const char* bad : {"1e-12", "1e-7", "0.00009", "1001", "1e300"}) {
    const ParseError e =
        mocapkf::testing::error_of<ParseError>([&] { io::parse_bvh(bvh_with_frame_time(bad), "t.bvh"); });
    EXPECT_EQ(e.kind(), Kind::BadNumber) << bad;
    EXPECT_NE(std::string(e.what()).find("outside the plausible range [0.0001, 1000] s"), std::string::npos)
        << e.what();
  }
  EXPECT_DOUBLE_EQ(io::parse_bvh(bvh_with_frame_time("0.0001"), "t.bvh").frame_time, 1e-4);
  EXPECT_DOUBLE_EQ(io::parse_bvh(bvh_with_frame_time("1000"), "t.bvh").frame_time, 1000.0);
}

TEST(FrameTime, EveryMethodRunsAtTheFastestAllowedRate) {
  // 10 kHz: Gaussian scales of 0.2 s are 2000 frames on a 68-frame clip. The scales are capped
  // at four clip lengths, so this costs what a 68-frame clip costs (it took 4.4 GB at 1e-7 s).
  motion::Clip clip = io::parse_bvh(bvh_with_frame_time("0.0001"), "t.bvh");
  analysis::AnalysisOptions options;
  options.methods = {"amplitude", "uniform", "saliency", "quaternion", "chord", "optimal"};
  const analysis::ClipAnalysis result = analysis::analyse_clip(clip, options);
  ASSERT_EQ(result.methods.size(), options.methods.size());
  for (const auto& m : result.methods) {
    EXPECT_GE(m.keyframes.size(), 2u) << m.method;
    EXPECT_EQ(m.keyframes.front(), 0) << m.method;
  }
}

TEST(FrameTime, SaliencyRefusesScalesItCannotConvert) {
  EXPECT_THROW(keyframes::saliency::box_half_widths(1e12), std::invalid_argument);
  EXPECT_THROW(keyframes::saliency::box_half_widths(std::nan("")), std::invalid_argument);
  const motion::ClipPositions p = motion::ClipPositions::Random(10, 6);
  const Eigen::VectorXd s = keyframes::saliency::curve_saliency(p, {1e15, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(s.size(), 10);
  EXPECT_TRUE(s.allFinite());
}

// ---------------------------------------------------------------- limits (item 4)

TEST(Limits, AFileLargerThanTheLimitIsRefusedBeforeItIsRead) {
  TempDir dir;
  const fs::path big = dir / "big.bvh";
  { std::ofstream(big) << "HIERARCHY\n"; }
  fs::resize_file(big, std::uint64_t{3} << 30);  // 3 GB, sparse: costs nothing on disk
  const ParseError e = load_error(big);
  EXPECT_EQ(e.kind(), Kind::TooLarge);
  EXPECT_NE(std::string(e.what()).find("limit of 64 MiB for a motion file (raise it with --max-file-mb)"),
            std::string::npos)
      << e.what();
  // Raised limit: the sniff of the first 4 KiB finds the NULs of the sparse tail, nothing more is read.
  io::LoadOptions raised;
  raised.limits.max_file_bytes = std::uint64_t{4} << 30;
  EXPECT_EQ(load_error(big, raised).kind(), Kind::Binary);
}

TEST(Limits, JointsChannelsAndNamesAreCappedNamingTheLimit) {
  std::string many =
      "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int i = 0; i < 1200; ++i)
    many += " JOINT j" + std::to_string(i) + "\n {\n  OFFSET 0 1 0\n  CHANNELS 1 Xrotation\n }\n";
  many += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n";
  ParseError e = mocapkf::testing::error_of<ParseError>([&] { io::parse_bvh(many, "many.bvh"); });
  EXPECT_EQ(e.kind(), Kind::TooLarge);
  EXPECT_NE(std::string(e.what()).find(
                "more than 1000 joints (End Sites included): over the limit (raise it with --max-joints)"),
            std::string::npos)
      << e.what();

  io::ReadLimits few;
  few.max_channels = 100;
  e = mocapkf::testing::error_of<ParseError>([&] { io::parse_bvh(many, "many.bvh", few); });
  EXPECT_NE(std::string(e.what()).find("more than 100 channels"), std::string::npos) << e.what();

  const std::string long_name =
      "HIERARCHY\nROOT " + std::string(300, 'n') + "\n{\n OFFSET 0 0 0\n}\nMOTION\nFrames: 0\nFrame Time: 0.01\n";
  e = mocapkf::testing::error_of<ParseError>([&] { io::parse_bvh(long_name, "name.bvh"); });
  EXPECT_NE(std::string(e.what()).find("joint name of 300 bytes"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("limit of 256 bytes (raise it with --max-name-bytes)"), std::string::npos);
}

TEST(Limits, FramesTimesJointsIsCapped) {
  // One root channel and 999 End Sites: 12 bytes of text per frame, 24 kB of positions per frame.
  std::string text = "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n";
  for (int i = 0; i < 999; ++i) text += " End Site\n {\n  OFFSET 0 1 0\n }\n";
  text += "}\nMOTION\nFrames: 9000\nFrame Time: 0.01\n";
  for (int f = 0; f < 9000; ++f) text += "0\n";
  const ParseError e = mocapkf::testing::error_of<ParseError>([&] { io::parse_bvh(text, "tips.bvh"); });
  EXPECT_EQ(e.kind(), Kind::TooLarge);
  EXPECT_NE(std::string(e.what()).find("9000 frames × 1000 joints is more than the limit of 8388608"),
            std::string::npos)
      << e.what();
}

TEST(Limits, AsfBonesAndNamesAreCapped) {
  std::string asf =
      ":version 1.10\n:name t\n:units\n  length 1\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n"
      "  position 0 0 0\n  orientation 0 0 0\n:bonedata\n";
  for (int i = 0; i < 600; ++i)
    asf += "  begin\n    id " + std::to_string(i) + "\n    name b" + std::to_string(i) +
           "\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n";
  const ParseError e = mocapkf::testing::error_of<ParseError>([&] { io::parse_asf(asf, "t.asf"); });
  EXPECT_EQ(e.kind(), Kind::TooLarge);
  EXPECT_NE(std::string(e.what()).find("raise it with --max-joints"), std::string::npos) << e.what();
}

// ---------------------------------------------------------------- AMC frame numbers (item 6)

TEST(AmcFrames, TheLargestFrameNumberIsRefusedNotOverflowed) {
  const motion::Skeleton skeleton = io::read_asf(kData / "cmu_asfamc/09-run.asf");
  const std::string amc = mocapkf::testing::read_file(kData / "cmu_asfamc/09_06-run.amc");
  // Renumber so the first frame is the largest long long: the next frame number cannot follow it.
  std::string text = std::regex_replace(amc, std::regex("\n1\n"), "\n9223372036854775807\n");
  const ParseError e = mocapkf::testing::error_of<ParseError>([&] { io::parse_amc(text, "t.amc", skeleton); });
  EXPECT_EQ(e.kind(), Kind::Syntax);
  EXPECT_NE(std::string(e.what()).find("does not follow frame 9223372036854775807"), std::string::npos) << e.what();
}

// ---------------------------------------------------------------- the walk (item 3)

TEST(Walk, DeepNestingCostsOneDescriptorAtATime) {
  TempDir dir;
  fs::path deep = dir.path();
  for (int i = 0; i < 100; ++i) deep /= std::to_string(i) + "_d";
  fs::create_directories(deep);
  fs::copy_file(kData / "cmu_mb/05_06.bvh", deep / "deep.bvh");
  for (int i = 0; i < 20; ++i) dir.copy(kData / "cmu_mb/05_06.bvh", std::to_string(i) + "_f.bvh");

  // Only a few descriptors above those already open: a walk holding one per level would fail.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &saved), 0);
  int highest = 0;
  for (const auto& e : fs::directory_iterator("/proc/self/fd"))
    highest = std::max(highest, std::stoi(e.path().filename().string()));
  rlimit low = saved;
  low.rlim_cur = static_cast<rlim_t>(highest + 4);
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &low), 0);
  batch::ScanReport report;
  try {
    report = batch::scan_library(dir.path());
  } catch (...) {
    ::setrlimit(RLIMIT_NOFILE, &saved);
    throw;
  }
  ::setrlimit(RLIMIT_NOFILE, &saved);
  EXPECT_TRUE(report.unreadable.empty()) << report.unreadable.front().error;
  EXPECT_EQ(report.jobs.size(), 21u);
}

TEST(Walk, IncompleteFoldersCoverWhatIsUnderThemOnly) {
  batch::ScanReport report;
  report.unreadable.push_back({"a/b/", "a/b/: cannot list the folder: Permission denied"});
  EXPECT_TRUE(report.incomplete_under("a/b/c.bvh"));
  EXPECT_TRUE(report.incomplete_under("a/b/x/y.bvh"));
  EXPECT_TRUE(report.incomplete_under("a/b/"));
  EXPECT_FALSE(report.incomplete_under("a/bc.bvh"));
  EXPECT_FALSE(report.incomplete_under("a/c.bvh"));
  report.unreadable.push_back({"", "./: the folder could not be read to the end: Input/output error"});
  EXPECT_TRUE(report.incomplete_under("anything.bvh"));
}

TEST(Walk, AnUnreadableFolderIsReportedAndTheWalkGoesOn) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "root reads every folder whatever its mode; the end-to-end test covers this case as "
                    "an unprivileged user (hostile_library_test, setpriv)";
  TempDir dir;
  dir.copy(kData / "cmu_mb/05_06.bvh", "a.bvh");
  fs::create_directories(dir / "locked/sub");
  dir.copy(kData / "cmu_mb/05_06.bvh", "locked/sub/x.bvh");
  dir.copy(kData / "cmu_mb/05_06.bvh", "z.bvh");
  fs::permissions(dir / "locked", fs::perms::none);
  const batch::ScanReport report = batch::scan_library(dir.path());
  ASSERT_EQ(report.unreadable.size(), 1u);
  EXPECT_EQ(report.unreadable[0].relative, "locked/");
  EXPECT_NE(report.unreadable[0].error.find("locked/: cannot list the folder: Permission denied"), std::string::npos);
  ASSERT_EQ(report.jobs.size(), 2u);  // the walk did not stop at the locked folder
  EXPECT_EQ(report.jobs[1].relative, "z.bvh");
}

TEST(Walk, SpecialFilesBecomeJobsWithTheirReason) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "f.bvh").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "z.bvh");
  const batch::ScanReport report = batch::scan_library(dir.path());
  ASSERT_EQ(report.jobs.size(), 2u);
  EXPECT_EQ(report.jobs[0].error, "f.bvh: it is a FIFO (named pipe), not a regular file (only regular files are read)");
  EXPECT_EQ(report.jobs[1].error, "z.bvh: it is a character device, not a regular file (only regular files are read)");
}
