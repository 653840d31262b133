// The browse data path: what index time stores for browsing (clip_assets), how it is read back,
// the shared drawing's camera, and the site writer's incremental re-runs.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "analysis/analyse.hpp"
#include "analysis/assets.hpp"
#include "batch/scan.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "db/writer.hpp"
#include "eval/reconstruct.hpp"
#include "io/load.hpp"
#include "motion/fk.hpp"
#include "report/svg.hpp"
#include "site/pages.hpp"
#include "site/playback.hpp"
#include "site/site.hpp"
#include "source/reopen.hpp"
#include "support/test_support.hpp"

namespace mocapkf {
namespace {

using testing::TempDir;

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A model's page as write_site renders it: its whole detail, its run's parameters and its assets.
site::ClipPage full_page(const site::SiteModel& model, db::IndexReader& reader, std::size_t i,
                         const analysis::ClipAssets* assets) {
  site::ClipPage page = model.clips[i];
  const std::vector<std::int64_t> id{page.detail.clip.id};
  page.detail = reader.clips_of(id).at(0);
  if (page.detail.run_id) page.run_params = model.run_params.at(*page.detail.run_id);
  page.assets = assets;
  return page;
}

TEST(Assets, Int16Base64MatchesHandEncodedBytes) {
  // 00 00 | 01 00 | ff ff | ff 7f | 00 80, base64 by hand (and by Python's base64 module).
  const std::vector<std::int16_t> values{0, 1, -1, 32767, -32768};
  EXPECT_EQ(analysis::encode_int16(values), "AAABAP///38AgA==");
  EXPECT_EQ(analysis::decode_int16("AAABAP///38AgA=="), values);
  EXPECT_EQ(analysis::decode_int16(""), std::vector<std::int16_t>{});
  EXPECT_THROW(analysis::decode_int16("AAA"), std::invalid_argument);
  EXPECT_THROW(analysis::decode_int16("AA!A"), std::invalid_argument);
}

TEST(Assets, KeepsTheUnionOfKeyFramesQuantisedToThousandthsOfTheHeight) {
  motion::Skeleton sk;
  sk.joints.resize(2);
  sk.joints[1].parent = 0;
  motion::ClipPositions pos(4, 6);
  // Frame t: root at (t, 1, 2t), child 0.5 above it; height 2 → one unit is 0.002.
  for (int t = 0; t < 4; ++t) pos.row(t) << t, 1.0, 2.0 * t, t, 1.5, 2.0 * t;
  features::FeatureCurve curve;
  curve.smoothed = Eigen::VectorXd::LinSpaced(4, 0.0, 0.3);
  curve.candidates = {0, 3};
  const analysis::ClipAssets a = analysis::make_assets(sk, pos, curve, {{0, 3}, {0, 2, 3}}, 2.0);
  EXPECT_EQ(a.parents, (std::vector<int>{-1, 0}));
  EXPECT_EQ(a.pose_frames, (std::vector<int>{0, 2, 3}));
  ASSERT_EQ(a.poses.size(), 3u * 6u);
  // Pose of frame 2, horizontal origin at frame 0's root: (2, 1, 4) → (1000, 500, 2000).
  EXPECT_EQ(std::vector<std::int16_t>(a.poses.begin() + 6, a.poses.begin() + 12),
            (std::vector<std::int16_t>{1000, 500, 2000, 1000, 750, 2000}));
  EXPECT_EQ(a.curve_frames, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_FLOAT_EQ(a.curve[2], 0.2f);
  const std::vector<double> h = analysis::pose_in_heights(a, 1);
  EXPECT_DOUBLE_EQ(h[1], 0.5);  // 500 / 1000 heights
}

TEST(Playback, PackedPositionsMatchHandEncodedBits) {
  // Width 1, values 3, 5, 4: predictions 0, 3, 2·5 − 3 = 7; residuals 3, 2, −3; zigzag 6, 4, 5;
  // block width 3. Bits, LSB first: 11000 011 001 101 → bytes 0xC3 0x2C → base64 "wyw=".
  const std::vector<std::int16_t> values{3, 5, 4};
  EXPECT_EQ(site::pack_positions(values, 1), "wyw=");
  EXPECT_EQ(site::unpack_positions("wyw=", 3, 1), values);
  // Against a reference: 10 − 7 = 3, zigzag 6, width 3: 11000 011 → 0xC3 → "ww==".
  const std::vector<std::int16_t> reference{7};
  EXPECT_EQ(site::pack_positions({10}, 1, &reference), "ww==");
  EXPECT_EQ(site::unpack_positions("ww==", 1, 1, &reference), std::vector<std::int16_t>{10});
  EXPECT_THROW(site::unpack_positions("ww==", 3, 1), std::invalid_argument);  // ends early
  EXPECT_THROW(site::pack_positions({1, 2, 3}, 2), std::invalid_argument);    // not whole rows
  // Width 20 and residual 2^19 − 1 for each of 16 values: they run past int16, and are refused.
  std::string bytes(1 + 16 * 20 / 8, '\xff');
  bytes[0] = static_cast<char>(0xf4);  // 5-bit width 20 (10100), then ones
  EXPECT_THROW(site::unpack_positions(analysis::encode_base64(bytes), 16, 1), std::invalid_argument);
}

TEST(Playback, PackingIsLosslessOverTheWholeInt16Range) {
  // Rows of 6 over 40 samples: smooth motion, jumps between the extremes, and a reference far away.
  std::vector<std::int16_t> values, reference;
  for (int t = 0; t < 40; ++t)
    for (int c = 0; c < 6; ++c) {
      const int smooth = static_cast<int>(1000 * std::sin(0.1 * t + c));
      values.push_back(static_cast<std::int16_t>(t % 7 == 3 ? (c % 2 ? 32767 : -32768) : smooth));
      reference.push_back(static_cast<std::int16_t>(t % 5 == 0 ? -32768 : 32767 - t * c));
    }
  const std::string packed = site::pack_positions(values, 6);
  EXPECT_EQ(site::unpack_positions(packed, values.size(), 6), values);
  EXPECT_EQ(site::unpack_positions(site::pack_positions(values, 6, &reference), values.size(), 6, &reference), values);
  // Smooth motion packs far below int16's 16 bits a value.
  std::vector<std::int16_t> walk;
  for (int t = 0; t < 300; ++t)
    for (int c = 0; c < 60; ++c)
      walk.push_back(static_cast<std::int16_t>(std::lround(800 * std::sin(0.05 * t + c) + 3 * t)));
  EXPECT_LT(site::pack_positions(walk, 60).size(), analysis::encode_int16(walk).size() / 3);
}

TEST(Playback, TheStepKeepsTheRateAskedForWhenTheFrameTimeIsRounded) {
  // CMU's frame time 0.00833333 s is 120.00005 fps: still every 4th frame at 30, every 8th at 15.
  EXPECT_EQ(site::playback_step(1 / 0.00833333, 30), 4);
  EXPECT_EQ(site::playback_step(1 / 0.00833333, 15), 8);
  EXPECT_EQ(site::playback_step(120.00048, 15), 8);  // the synthetic library's rate
  EXPECT_EQ(site::playback_step(1 / 0.0333333, 30), 1);
  EXPECT_EQ(site::playback_step(120, 24), 5);
  EXPECT_EQ(site::playback_step(120, 20), 6);
  // At most the rate asked for: 100 fps at 30 keeps every 4th frame (25 fps), not every 3rd (33).
  EXPECT_EQ(site::playback_step(100, 30), 4);
  EXPECT_EQ(site::playback_step(121, 30), 5);  // 0.8 % over: not a rounded 120
  EXPECT_EQ(site::playback_step(24, 30), 1);
  EXPECT_EQ(site::playback_step(0, 30), 1);
}

TEST(Svg, SideCameraLooksAcrossTheDirectionOfTravel) {
  std::vector<report::Pose> walk;
  for (int t = 0; t < 5; ++t) walk.push_back({t, 0.0, {0.01 * (t % 2), 0.5, 0.4 * t, 0.0, 1.0, 0.4 * t}});
  const report::Camera c = report::side_camera(walk);
  EXPECT_NEAR(c.ax, 0.0, 0.05);
  EXPECT_NEAR(c.az, 1.0, 1e-3);  // travels +z: z runs left to right on screen
  const std::string svg = report::key_poses_svg({-1, 0}, walk, c, report::PoseStripOptions{});
  EXPECT_EQ(count_of(svg, "class=\"pose\""), 5u);
}

// The row `index` writes for the BVH file `file` at library path `path`, analysed with the
// defaults (or with other methods).
analysis::ClipRecord analysed_record(const std::filesystem::path& file, const std::string& path,
                                     const std::vector<std::string>& methods = analysis::AnalysisOptions{}.methods) {
  const motion::Clip clip = io::load_clip(file);
  analysis::ClipRecord r;
  r.meta.path = path;
  r.meta.size = static_cast<std::int64_t>(std::filesystem::file_size(file));
  r.meta.mtime_ns = batch::unix_ns(std::filesystem::last_write_time(file));
  r.meta.format = "bvh";
  r.meta.motion_type = "unknown";
  r.meta.frames = clip.frames();
  r.meta.fps = clip.fps();
  r.params_key = "{}";
  analysis::AnalysisOptions options;
  options.methods = methods;
  r.analysis = analysis::analyse_clip(clip, options);
  return r;
}

class SiteFromIndex : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir / "lib");
    source = dir.copy(std::filesystem::path(MOCAPKF_TEST_DATA) / "cmu_daz" / "09_06.bvh", "lib/clip.bvh");
    const analysis::ClipRecord r = analysed_record(source, "clip.bvh");
    expected = r.analysis->assets;
    db::IndexWriter writer(db_path);
    writer.begin_run({{"dir", (dir / "lib").string()}}, 1);
    writer.write(r);
    writer.finish_run({1, 1, 0, 0});
  }
  TempDir dir{"mocapkf_site"};
  std::filesystem::path db_path = dir / "i.sqlite";
  std::filesystem::path source;
  analysis::ClipAssets expected;
};

TEST_F(SiteFromIndex, AssetsRoundTripThroughTheIndex) {
  db::IndexReader reader(db_path);
  const auto assets = reader.all_assets();
  ASSERT_EQ(assets.size(), 1u);
  const analysis::ClipAssets& a = assets.begin()->second;
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a.parents, expected.parents);
  EXPECT_EQ(a.pose_frames, expected.pose_frames);
  EXPECT_EQ(a.poses, expected.poses);
  EXPECT_EQ(a.candidates, expected.candidates);
  ASSERT_EQ(a.curve.size(), expected.curve.size());
  for (std::size_t i = 0; i < a.curve.size(); ++i) EXPECT_NEAR(a.curve[i], expected.curve[i], 5e-5);
}

TEST_F(SiteFromIndex, AClipWithoutAssetsIsReindexedAndAnOldSchemaIsNamed) {
  {
    db::Connection c(db_path, db::Connection::Mode::ReadWriteCreate);
    c.exec("DELETE FROM clip_assets");
  }
  {
    db::IndexWriter writer(db_path);
    const db::Fingerprints fingerprints = writer.fingerprints();  // kept: find() points into it
    const db::Fingerprint* fp = fingerprints.find("clip.bvh");
    ASSERT_NE(fp, nullptr);
    EXPECT_EQ(fp->params_key, "");  // never matches: the next run re-analyses it
  }
  {
    db::Connection c(db_path, db::Connection::Mode::ReadWriteCreate);
    c.exec("PRAGMA user_version = 1");
  }
  const db::DbError e = testing::error_of<db::DbError>([&] { db::IndexReader reader(db_path); });
  EXPECT_NE(std::string(e.what()).find("older"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("mocapkf index"), std::string::npos) << e.what();
}

TEST_F(SiteFromIndex, ReRunRewritesOnlyChangedPagesAndFlagsAChangedSource) {
  db::IndexReader reader(db_path);
  site::SiteModel model = site::build_model(reader, db_path, {});
  ASSERT_EQ(model.clips.size(), 1u);
  EXPECT_EQ(model.clips[0].source_state, site::SourceState::Available);
  const std::filesystem::path out = dir / "site";
  const site::WriteReport first = site::write_site(model, reader, out, {});
  EXPECT_EQ(first.written, 1);
  EXPECT_EQ(first.playable, 1);
  const std::string html = testing::read_file(out / "clips" / (model.clips[0].slug + ".html"));
  for (const auto& m : model.clips[0].detail.clip.methods)
    EXPECT_NE(html.find("data-method=\"" + m.method + "\" data-k=\"" + std::to_string(m.metrics.k) + "\""),
              std::string::npos);
  // Each method is named with the interpolation its row was measured under (budget's default is cubic).
  EXPECT_NE(html.find("budget/cubic"), std::string::npos);
  for (const auto& m : model.clips[0].detail.clip.methods)  // the export commands include the glTF file
    EXPECT_NE(html.find("--gltf clip-" + m.method + ".glb"), std::string::npos) << m.method;
  // One strip per method holding its key frames (the index's: the model keeps none); the poses
  // once for the page, packed as the index packs them, so they decode to the stored poses exactly.
  const std::vector<db::ClipDetail> stored_clips = reader.all_clips();
  ASSERT_EQ(stored_clips.size(), 1u);
  for (const auto& m : stored_clips[0].clip.methods) {
    ASSERT_FALSE(m.frames.empty());
    std::string frames;
    for (int f : m.frames) {
      if (!frames.empty()) frames += ' ';
      frames += std::to_string(f);
    }
    EXPECT_NE(html.find("data-method=\"" + m.method + "\" data-k=\"" + std::to_string(m.metrics.k) +
                        "\" data-colour=\"" + report::method_colour(m.method) + "\" data-frames=\"" + frames + "\""),
              std::string::npos)
        << m.method;
  }
  EXPECT_EQ(count_of(html, "window.MKF_POSES = "), 1u);
  const std::size_t poses_at = html.find("\"poses\":\"") + 9;
  const auto stored = reader.all_assets();
  ASSERT_EQ(stored.size(), 1u);
  const analysis::ClipAssets& assets = stored.begin()->second;
  EXPECT_EQ(analysis::unpack_poses(analysis::decode_base64(html.substr(poses_at, html.find('"', poses_at) - poses_at)),
                                   assets.pose_frames.size(), assets.parents),
            assets.poses);
  // Where the bytes go: every part is the size of its files on disk, and they add up.
  auto size_of = [&](const std::filesystem::path& rel) { return std::filesystem::file_size(out / rel); };
  const std::string slug = model.clips[0].slug;
  EXPECT_EQ(first.parts.at("clips"), size_of("clips/" + slug + ".html"));
  EXPECT_EQ(first.parts.at("play"), size_of("play/" + slug + ".js"));
  EXPECT_EQ(first.parts.at("thumbs"), size_of("thumbs/" + slug + ".svg"));
  EXPECT_EQ(first.parts.at("data"), size_of("data/library.js") + size_of("data/bytes.js"));  // it counts itself
  EXPECT_EQ(first.parts.at("index.html"), size_of("index.html"));
  EXPECT_EQ(first.parts.at("site-state.json"), size_of("site-state.json"));
  EXPECT_EQ(first.parts.at("assets"),
            size_of("assets/site.css") + size_of("assets/library.js") + size_of("assets/clip.js"));
  std::uintmax_t sum = 0;
  for (const auto& [part, bytes] : first.parts) sum += bytes;
  EXPECT_EQ(first.bytes, sum);
  EXPECT_NE(testing::read_file(out / "data" / "bytes.js").find("\"data\":" + std::to_string(first.parts.at("data"))),
            std::string::npos);
  EXPECT_EQ(first.rendered, 1);
  const site::WriteReport second = site::write_site(model, reader, out, {});
  EXPECT_EQ(second.rendered, 0);  // decided from the inputs: nothing drawn
  EXPECT_EQ(second.written, 0);
  EXPECT_EQ(second.unchanged, 1);
  EXPECT_EQ(second.playable, 1);
  // A page whose file went away is rendered again, and only that one.
  std::filesystem::remove(out / "clips" / (model.clips[0].slug + ".html"));
  const site::WriteReport again = site::write_site(model, reader, out, {});
  EXPECT_EQ(again.rendered, 1);
  EXPECT_EQ(again.written, 1);
  // A changed index row (here: the description) renders the page again.
  {
    db::Connection c(db_path, db::Connection::Mode::ReadWriteCreate);
    c.exec("UPDATE clips SET description = 'a new description'");
  }
  const site::SiteModel relabelled = site::build_model(reader, db_path, {});
  const site::WriteReport fourth = site::write_site(relabelled, reader, out, {});
  EXPECT_EQ(fourth.rendered, 1);
  EXPECT_EQ(fourth.written, 1);
  EXPECT_NE(testing::read_file(out / "clips" / (model.clips[0].slug + ".html")).find("a new description"),
            std::string::npos);

  std::ofstream(source, std::ios::app) << "\n";  // the file changes after indexing
  site::SiteModel changed = site::build_model(reader, db_path, {});
  EXPECT_EQ(changed.clips[0].source_state, site::SourceState::Changed);
  const site::WriteReport third = site::write_site(changed, reader, out, {});
  EXPECT_EQ(third.written, 1);
  EXPECT_EQ(third.playable, 0);
  EXPECT_NE(testing::read_file(out / "clips" / (changed.clips[0].slug + ".html")).find("id=\"source-changed\""),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out / "play" / (changed.clips[0].slug + ".js")));
}

TEST_F(SiteFromIndex, ThePlayerHoldsEachMethodsOwnRebuildAndTheOtherCurveAtTheSameKeys) {
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  const auto stored = reader.all_assets();
  const site::ClipPage page = full_page(model, reader, 0, &stored.at(model.clips[0].detail.clip.id));
  std::string js = site::playback_js(page, 30, site::clip_camera(page));
  const std::string prefix = "window.MKF_PLAY = ";
  ASSERT_EQ(js.rfind(prefix, 0), 0u);
  const nlohmann::json play = nlohmann::json::parse(js.substr(prefix.size(), js.size() - prefix.size() - 2));
  const std::size_t width = 3 * play["parents"].size(), frames = play["frames"].get<std::size_t>();
  const int step = play["step"].get<int>();
  const std::vector<std::int16_t> original =
      site::unpack_positions(play["original"].get<std::string>(), frames * width, width);
  // What every stream must hold: the FK positions of every step-th row, quantised as the poses
  // are (height / 1000, horizontally from the first frame's root), of the motion that
  // eval::reconstruct rebuilds from all frames.
  const source::Reopened reopened = source::reopen(page.detail, {{}, page.source, page.asf, page.source_state});
  const motion::Clip& clip = reopened.analysed;
  const double unit = motion::skeleton_height(clip.skeleton) / analysis::kPoseUnitsPerHeight;
  motion::ForwardKinematics fk(clip.skeleton);
  motion::FramePositions p(3, static_cast<Eigen::Index>(clip.skeleton.joints.size()));
  fk.frame(clip.values.row(0).data(), p);
  const double ox = p(0, 0), oz = p(2, 0);
  auto expected_positions = [&](const motion::ChannelMatrix& values) {
    std::vector<std::int16_t> out;
    auto q = [](double v) { return static_cast<std::int16_t>(std::clamp(std::round(v), -32767.0, 32767.0)); };
    for (Eigen::Index t = 0; t < values.rows(); t += step) {
      fk.frame(values.row(t).data(), p);
      for (Eigen::Index j = 0; j < p.cols(); ++j)
        out.insert(out.end(), {q((p(0, j) - ox) / unit), q(p(1, j) / unit), q((p(2, j) - oz) / unit)});
    }
    return out;
  };
  EXPECT_EQ(original, expected_positions(clip.values));
  // Each rebuild is coded alone, against the original or against the method's own rebuild.
  std::map<std::string, std::vector<std::int16_t>> own_rebuilds;
  auto decoded = [&](const char* kind, const std::string& method) {
    const std::string ref = play["refs"][kind][method].get<std::string>();
    const std::vector<std::int16_t>* reference = ref == "none"      ? nullptr
                                                 : ref == "rebuilt" ? &own_rebuilds.at(method)
                                                                    : &original;
    EXPECT_TRUE(ref == "none" || ref == "original" || (ref == "rebuilt" && std::string(kind) == "other")) << ref;
    return site::unpack_positions(play[kind][method].get<std::string>(), frames * width, width, reference);
  };
  ASSERT_FALSE(page.detail.clip.methods.empty());
  for (const db::MethodStats& m : page.detail.clip.methods) {
    const eval::Interpolation own_interp = source::stored_interpolation(m);
    const std::string own(eval::to_string(own_interp));
    EXPECT_EQ(play["interp"][m.method], own) << m.method;
    EXPECT_EQ(play["other_interp"][m.method], own == "cubic" ? "linear" : "cubic") << m.method;
    const auto rebuilt = own_rebuilds[m.method] = decoded("rebuilt", m.method);
    const auto other = decoded("other", m.method);
    EXPECT_EQ(rebuilt, expected_positions(eval::reconstruct(clip, m.frames, own_interp))) << m.method;
    EXPECT_EQ(other, expected_positions(eval::reconstruct(
                         clip, m.frames, own == "cubic" ? eval::Interpolation::Linear : eval::Interpolation::Cubic)))
        << m.method;
    // Both curves pass through the keys: at a key frame that is sampled, both are the original.
    int sampled_keys = 0;
    for (int k : m.frames) {
      if (k % step != 0) continue;
      ++sampled_keys;
      const std::size_t row = static_cast<std::size_t>(k / step) * width;
      for (std::size_t i = 0; i < width; ++i) {
        ASSERT_EQ(rebuilt[row + i], original[row + i]) << m.method << " key " << k;
        ASSERT_EQ(other[row + i], original[row + i]) << m.method << " key " << k;
      }
    }
    EXPECT_GT(sampled_keys, 0) << m.method;
    EXPECT_NE(rebuilt, other) << m.method << ": between keys the two curves differ";
  }
}

// The MKF_PLAY object of a play/<slug>.js text.
nlohmann::json play_object(const std::string& js) {
  const std::string prefix = "window.MKF_PLAY = ";
  EXPECT_EQ(js.rfind(prefix, 0), 0u);
  return nlohmann::json::parse(js.substr(prefix.size(), js.size() - prefix.size() - 2));
}

std::vector<std::string> keys_of(const nlohmann::json& object) {
  std::vector<std::string> out;
  for (const auto& [key, value] : object.items()) out.push_back(key);
  return out;
}

TEST_F(SiteFromIndex, ALighterPlayerHoldsExactlyTheChosenStreamsAndTheSameMotion) {
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  const auto stored = reader.all_assets();
  const site::ClipPage page = full_page(model, reader, 0, &stored.at(model.clips[0].detail.clip.id));
  const report::Camera camera = site::clip_camera(page);
  const nlohmann::json full = play_object(site::playback_js(page, 30, camera));
  ASSERT_EQ(keys_of(full["rebuilt"]), (std::vector<std::string>{"amplitude", "budget", "nearopt", "uniform"}));
  const std::size_t width = 3 * full["parents"].size(), n = full["frames"].get<std::size_t>() * width;
  const std::vector<std::int16_t> original = site::unpack_positions(full["original"].get<std::string>(), n, width);
  auto stream = [&](const nlohmann::json& play, const char* kind, const std::string& method) {
    const std::string ref = play["refs"][kind][method].get<std::string>();
    std::vector<std::int16_t> own;
    if (ref == "rebuilt")
      own = site::unpack_positions(play["rebuilt"][method].get<std::string>(), n, width,
                                   play["refs"]["rebuilt"][method] == "none" ? nullptr : &original);
    return site::unpack_positions(play[kind][method].get<std::string>(), n, width,
                                  ref == "none"      ? nullptr
                                  : ref == "rebuilt" ? &own
                                                     : &original);
  };
  site::PlayerOptions budget_own;
  budget_own.methods = std::vector<std::string>{"budget"};
  budget_own.other_curves = false;
  const nlohmann::json light = play_object(site::playback_js(page, 30, camera, budget_own));
  EXPECT_EQ(keys_of(light["rebuilt"]), std::vector<std::string>{"budget"});
  EXPECT_EQ(keys_of(light["keys"]), std::vector<std::string>{"budget"});
  EXPECT_EQ(keys_of(light["refs"]), std::vector<std::string>{"rebuilt"});
  EXPECT_FALSE(light.contains("other"));
  EXPECT_FALSE(light.contains("other_interp"));
  EXPECT_EQ(light["original"], full["original"]);
  EXPECT_EQ(stream(light, "rebuilt", "budget"), stream(full, "rebuilt", "budget"));
  // Two methods with both curves: those two, each under both, the same motion as the full player's.
  site::PlayerOptions two;
  two.methods = std::vector<std::string>{"uniform", "amplitude"};
  const nlohmann::json pair = play_object(site::playback_js(page, 30, camera, two));
  EXPECT_EQ(keys_of(pair["rebuilt"]), (std::vector<std::string>{"amplitude", "uniform"}));
  EXPECT_EQ(keys_of(pair["other"]), (std::vector<std::string>{"amplitude", "uniform"}));
  for (const std::string m : {"amplitude", "uniform"}) {
    EXPECT_EQ(stream(pair, "rebuilt", m), stream(full, "rebuilt", m)) << m;
    EXPECT_EQ(stream(pair, "other", m), stream(full, "other", m)) << m;
  }
  site::PlayerOptions none;
  none.methods = std::vector<std::string>{};
  const nlohmann::json bare = play_object(site::playback_js(page, 30, camera, none));
  EXPECT_TRUE(bare["rebuilt"].empty());
  EXPECT_TRUE(bare["other"].empty());
  EXPECT_EQ(bare["original"], full["original"]);
  // The page: a one-method menu, no curves switch, and it says what the player leaves out.
  const std::string html = site::clip_page_html(page, model, true, "", budget_own);
  const std::size_t menu = html.find("<select id=\"method\">");
  ASSERT_NE(menu, std::string::npos);
  EXPECT_EQ(count_of(html.substr(menu, html.find("</select>", menu) - menu), "<option"), 1u);
  EXPECT_NE(html.find("<option value=\"budget\">"), std::string::npos);
  EXPECT_EQ(html.find("id=\"interp\""), std::string::npos);
  EXPECT_NE(html.find("carries the rebuilds of budget only"), std::string::npos);
  EXPECT_NE(html.find("amplitude, nearopt and uniform are in the tables"), std::string::npos);
  EXPECT_NE(html.find("--player-curves own"), std::string::npos);
  const std::string bare_html = site::clip_page_html(page, model, true, "", none);
  EXPECT_EQ(bare_html.find("id=\"method\""), std::string::npos);
  EXPECT_NE(bare_html.find("shows the original motion only"), std::string::npos);
  // A site whose player methods this clip does not have (a merged index): no menu, and it says so.
  site::PlayerOptions absent;
  absent.methods = std::vector<std::string>{"saliency"};
  const std::string absent_html = site::clip_page_html(page, model, true, "", absent);
  EXPECT_EQ(absent_html.find("id=\"method\""), std::string::npos);
  EXPECT_NE(absent_html.find("carries the rebuilds of saliency, which this clip does not have: it shows the original "
                             "motion only (<code>--player-methods all</code> carries every method)."),
            std::string::npos);
  // The full player says nothing of the kind.
  const std::string default_html = site::clip_page_html(page, model, true, "");
  EXPECT_EQ(default_html.find("player-scope"), std::string::npos);
  EXPECT_NE(default_html.find("id=\"interp\""), std::string::npos);
}

TEST_F(SiteFromIndex, ChangingThePlayerOptionsRewritesThePlayFileAndTheSameOptionsWriteNothing) {
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  const std::filesystem::path out = dir / "site";
  const std::filesystem::path play = out / "play" / (model.clips[0].slug + ".js");
  ASSERT_EQ(site::write_site(model, reader, out, {}).written, 1);
  const std::string full = testing::read_file(play), state = testing::read_file(out / "site-state.json");
  site::WriteOptions light;
  light.player.methods = std::vector<std::string>{"budget"};
  light.player.other_curves = false;
  const site::WriteReport lighter = site::write_site(model, reader, out, light);
  EXPECT_EQ(lighter.rendered, 1);
  EXPECT_EQ(lighter.written, 1);  // the page's menu and note changed too
  const std::string budget_only = testing::read_file(play);
  EXPECT_LT(budget_only.size(), full.size() / 2);
  EXPECT_EQ(keys_of(play_object(budget_only)["rebuilt"]), std::vector<std::string>{"budget"});
  EXPECT_EQ(lighter.parts.at("play"), budget_only.size());
  // The same options again: nothing rendered, nothing written.
  const site::WriteReport again = site::write_site(model, reader, out, light);
  EXPECT_EQ(again.rendered, 0);
  EXPECT_EQ(again.written, 0);
  EXPECT_EQ(testing::read_file(play), budget_only);
  // Only the curves changed: the play file again, with both curves of budget.
  light.player.other_curves = true;
  EXPECT_EQ(site::write_site(model, reader, out, light).rendered, 1);
  EXPECT_EQ(keys_of(play_object(testing::read_file(play))["other"]), std::vector<std::string>{"budget"});
  // Back to the default: the files and the state of the first run, byte for byte; naming every
  // method of the clip with both curves is the default player, so it renders nothing.
  EXPECT_EQ(site::write_site(model, reader, out, {}).rendered, 1);
  EXPECT_EQ(testing::read_file(play), full);
  EXPECT_EQ(testing::read_file(out / "site-state.json"), state);
  site::WriteOptions every;
  every.player.methods = std::vector<std::string>{"budget", "nearopt", "uniform", "amplitude"};
  EXPECT_EQ(site::write_site(model, reader, out, every).rendered, 0);
}

// browse's default player: budget's rebuild alone, under its own curve (cubic) and the other one
// (linear), the same streams as the full player's; an upgrade from the full player rewrites the
// play file and the page once.
TEST_F(SiteFromIndex, TheDefaultPlayerCarriesExactlyBudgetsTwoStreams) {
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  ASSERT_EQ(model.methods, (std::vector<std::string>{"amplitude", "budget", "uniform", "nearopt"}));
  EXPECT_EQ(site::default_player_method(model), "budget");
  const site::PlayerOptions light = site::default_player(model);
  EXPECT_EQ(light.methods, std::vector<std::string>{"budget"});
  EXPECT_TRUE(light.other_curves);
  const std::filesystem::path out = dir / "site";
  const std::filesystem::path play = out / "play" / (model.clips[0].slug + ".js");
  const std::filesystem::path html = out / "clips" / (model.clips[0].slug + ".html");
  site::WriteOptions full;  // the full player at 30 samples a second: the default before
  full.playback_fps = 30;
  ASSERT_EQ(site::write_site(model, reader, out, full).written, 1);
  const nlohmann::json every = play_object(testing::read_file(play));
  site::WriteOptions fallback;
  fallback.playback_fps = 30;
  fallback.player = light;
  EXPECT_EQ(site::write_site(model, reader, out, fallback).rendered, 1);  // the upgrade: once
  EXPECT_EQ(site::write_site(model, reader, out, fallback).rendered, 0);
  const nlohmann::json one = play_object(testing::read_file(play));
  EXPECT_EQ(keys_of(one["rebuilt"]), std::vector<std::string>{"budget"});
  EXPECT_EQ(keys_of(one["other"]), std::vector<std::string>{"budget"});
  EXPECT_EQ(keys_of(one["keys"]), std::vector<std::string>{"budget"});
  EXPECT_EQ(one["interp"]["budget"], "cubic");
  EXPECT_EQ(one["other_interp"]["budget"], "linear");
  EXPECT_EQ(one["original"], every["original"]);
  EXPECT_EQ(one["keys"]["budget"], every["keys"]["budget"]);
  // The same motion as the full player's, stream by stream (decoded: the references may differ).
  const std::size_t width = 3 * every["parents"].size(), n = every["frames"].get<std::size_t>() * width;
  const std::vector<std::int16_t> original = site::unpack_positions(every["original"].get<std::string>(), n, width);
  auto decoded = [&](const nlohmann::json& p, const char* kind) {
    auto ref_of = [&](const char* k) { return p["refs"][k]["budget"].get<std::string>(); };
    const std::vector<std::int16_t> own = site::unpack_positions(p["rebuilt"]["budget"].get<std::string>(), n, width,
                                                                 ref_of("rebuilt") == "none" ? nullptr : &original);
    if (std::string(kind) == "rebuilt") return own;
    const std::string ref = ref_of("other");
    return site::unpack_positions(p["other"]["budget"].get<std::string>(), n, width,
                                  ref == "none"      ? nullptr
                                  : ref == "rebuilt" ? &own
                                                     : &original);
  };
  EXPECT_EQ(decoded(one, "rebuilt"), decoded(every, "rebuilt"));
  EXPECT_EQ(decoded(one, "other"), decoded(every, "other"));
  EXPECT_NE(decoded(one, "rebuilt"), decoded(one, "other"));
  // The page: a one-method menu, the curves switch, and what the player leaves out.
  const std::string page = testing::read_file(html);
  const std::size_t menu = page.find("<select id=\"method\">");
  ASSERT_NE(menu, std::string::npos);
  EXPECT_EQ(count_of(page.substr(menu, page.find("</select>", menu) - menu), "<option"), 1u);
  EXPECT_NE(page.find("<option value=\"budget\">"), std::string::npos);
  EXPECT_NE(page.find("id=\"interp\""), std::string::npos);
  EXPECT_NE(page.find("carries the rebuilds of budget only (<code>--player-methods all</code> carries every method); "
                      "amplitude, nearopt and uniform are in the tables"),
            std::string::npos);
  EXPECT_EQ(count_of(page, "class=\"strip\""), 4u);  // the strips keep every method
  // The sampling is part of the key too: the default 15 samples a second rewrites it once more.
  site::WriteOptions by_default;
  by_default.player = light;
  EXPECT_EQ(by_default.playback_fps, site::kDefaultPlaybackFps);
  EXPECT_EQ(site::write_site(model, reader, out, by_default).rendered, 1);
  const nlohmann::json sampled = play_object(testing::read_file(play));
  EXPECT_EQ(sampled["step"].get<int>(), 120 / 15);                                // the clip is 120 fps
  EXPECT_EQ(sampled["frames"].get<int>(), (every["frames"].get<int>() + 1) / 2);  // ⌈⌈F/4⌉/2⌉ = ⌈F/8⌉
}

// An index without budget: the default player carries the paper's method, amplitude, alone.
TEST(Site, WithoutBudgetTheDefaultPlayerCarriesAmplitudesTwoStreams) {
  TempDir dir{"mocapkf_site_paper"};
  std::filesystem::create_directories(dir / "lib");
  const std::filesystem::path file =
      dir.copy(std::filesystem::path(MOCAPKF_TEST_DATA) / "cmu_daz" / "09_06.bvh", "lib/clip.bvh");
  const std::filesystem::path db_path = dir / "i.sqlite";
  {
    db::IndexWriter writer(db_path);
    writer.begin_run({{"dir", (dir / "lib").string()}}, 1);
    writer.write(analysed_record(file, "clip.bvh", {"uniform", "amplitude", "nearopt"}));
    writer.finish_run({1, 1, 0, 0});
  }
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  ASSERT_EQ(model.methods, (std::vector<std::string>{"amplitude", "uniform", "nearopt"}));
  EXPECT_EQ(site::default_player_method(model), "amplitude");
  site::WriteOptions options;
  options.player = site::default_player(model);
  ASSERT_EQ(site::write_site(model, reader, dir / "site", options).written, 1);
  const nlohmann::json play = play_object(testing::read_file(dir / "site" / "play" / (model.clips[0].slug + ".js")));
  EXPECT_EQ(keys_of(play["rebuilt"]), std::vector<std::string>{"amplitude"});
  EXPECT_EQ(keys_of(play["other"]), std::vector<std::string>{"amplitude"});
  EXPECT_EQ(play["interp"]["amplitude"], "linear");
  EXPECT_EQ(play["other_interp"]["amplitude"], "cubic");
  // Neither: the index's first method; no method at all: the original only.
  site::SiteModel other;
  other.methods = {"nearopt", "uniform"};
  EXPECT_EQ(site::default_player_method(other), "nearopt");
  other.methods.clear();
  EXPECT_EQ(site::default_player_method(other), "");
  EXPECT_EQ(site::default_player(other).methods, std::vector<std::string>{});
}

TEST_F(SiteFromIndex, AForeignFolderIsRefusedAndEveryFileInItKept) {
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  const std::filesystem::path out = dir / "mine";
  std::filesystem::create_directories(out / "clips");
  const auto write = [](const std::filesystem::path& p, const char* text) { std::ofstream(p) << text; };
  write(out / "index.html", "my own page");
  write(out / "notes.txt", "keep me");
  const auto refused = testing::error_of<site::FolderRefused>([&] { site::write_site(model, reader, out, {}); });
  EXPECT_NE(std::string(refused.what()).find("not a mocapkf site (it has no site-state.json)"), std::string::npos)
      << refused.what();
  // With force, the site may go beside other files, but never over one: index.html is taken.
  site::WriteOptions force;
  force.force = true;
  const auto taken = testing::error_of<site::FolderRefused>([&] { site::write_site(model, reader, out, force); });
  EXPECT_NE(std::string(taken.what()).find((out / "index.html").string() + ", which the site would replace"),
            std::string::npos)
      << taken.what();
  EXPECT_EQ(testing::read_file(out / "index.html"), "my own page");
  EXPECT_EQ(testing::read_file(out / "notes.txt"), "keep me");
  EXPECT_FALSE(std::filesystem::exists(out / "site-state.json"));
  // Beside other files and with nothing in the way, force writes it; from then on the folder is ours.
  std::filesystem::rename(out / "index.html", out / "index.old");
  EXPECT_EQ(site::write_site(model, reader, out, force).written, 1);
  EXPECT_EQ(site::folder_refusal(model, out, false), "");
  EXPECT_EQ(site::write_site(model, reader, out, {}).written, 0);
  EXPECT_EQ(testing::read_file(out / "notes.txt"), "keep me");
  EXPECT_EQ(testing::read_file(out / "index.old"), "my own page");
  // An empty or missing folder needs nothing.
  EXPECT_EQ(site::folder_refusal(model, dir / "nowhere", false), "");
  std::filesystem::create_directories(dir / "empty");
  EXPECT_EQ(site::folder_refusal(model, dir / "empty", false), "");
}

// Three clips of different skeletons and lengths in one index, for the batched reads of assets.
class SiteOfThreeClips : public ::testing::Test {
 protected:
  void SetUp() override {
    db::IndexWriter writer(db_path);
    writer.begin_run({{"dir", (dir / "lib").string()}}, 3);
    for (const char* name : {"cmu_daz/09_06.bvh", "cmu_daz/02_03.bvh", "other/sinusoidal.bvh"}) {
      std::filesystem::create_directories((dir / "lib" / name).parent_path());
      const std::filesystem::path file =
          dir.copy(std::filesystem::path(MOCAPKF_TEST_DATA) / name, "lib/" + std::string(name));
      writer.write(analysed_record(file, name));
    }
    writer.finish_run({3, 3, 0, 0});
  }
  TempDir dir{"mocapkf_site3"};
  std::filesystem::path db_path = dir / "i.sqlite";
};

TEST_F(SiteOfThreeClips, ASiteReadInBatchesOfOneIsTheSiteReadInOneBatch) {
  db::IndexReader reader(db_path);
  const site::SiteModel model = site::build_model(reader, db_path, {});
  ASSERT_EQ(model.clips.size(), 3u);
  site::WriteOptions one_by_one, all_at_once;
  one_by_one.batch = 1;
  one_by_one.threads = 2;
  all_at_once.batch = 1000;
  const site::WriteReport a = site::write_site(model, reader, dir / "a", one_by_one);
  const site::WriteReport b = site::write_site(model, reader, dir / "b", all_at_once);
  EXPECT_EQ(a.written, 3);
  EXPECT_EQ(b.written, 3);
  EXPECT_EQ(a.parts, b.parts);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "a")) {
    if (!entry.is_regular_file()) continue;
    const std::filesystem::path rel = std::filesystem::relative(entry.path(), dir / "a");
    EXPECT_EQ(testing::read_file(entry.path()), testing::read_file(dir / "b" / rel)) << rel;
    ++files;
  }
  EXPECT_EQ(files, 3u * 3u + 7u);  // page, thumbnail, playback per clip; index, data ×2, assets ×3, state
  // Each page was drawn from its own clip's assets: the page rendered from all_assets() is the same.
  const auto stored = reader.all_assets();
  ASSERT_EQ(stored.size(), 3u);
  for (std::size_t i = 0; i < model.clips.size(); ++i) {
    const site::ClipPage page = full_page(model, reader, i, &stored.at(model.clips[i].detail.clip.id));
    EXPECT_EQ(testing::read_file(dir / "a" / "clips" / (page.slug + ".html")),
              site::clip_page_html(page, model, true, ""))
        << page.detail.clip.path;
    EXPECT_EQ(testing::read_file(dir / "a" / "thumbs" / (page.slug + ".svg")), site::thumbnail_svg(page, model));
  }
  // assets_of gives what all_assets gives, for the ids it is asked for (an unknown id has no entry).
  const std::vector<std::int64_t> ids{model.clips[2].detail.clip.id, model.clips[0].detail.clip.id, 999999};
  const auto some = reader.assets_of(ids);
  ASSERT_EQ(some.size(), 2u);
  for (const std::int64_t id : {ids[0], ids[1]}) {
    EXPECT_EQ(some.at(id).poses, stored.at(id).poses);
    EXPECT_EQ(some.at(id).curve_frames, stored.at(id).curve_frames);
  }
}

TEST(Site, SlugsAreFileNameSafeAndDistinct) {
  EXPECT_EQ(site::slug_of("a/b c.bvh").substr(0, 10), "a_b_c.bvh-");
  EXPECT_NE(site::slug_of("a/b.bvh"), site::slug_of("a_b.bvh"));
}

}  // namespace
}  // namespace mocapkf
