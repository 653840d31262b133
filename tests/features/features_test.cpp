// The feature curve's stages against answers worked out by hand (or, for Lowess, by an
// independent exact-rational implementation; see the test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/analyse.hpp"
#include "features/curve.hpp"
#include "features/distances.hpp"
#include "features/lowess.hpp"
#include "features/pca.hpp"
#include "features/peaks.hpp"
#include "features/roles.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"
#include "motion/fk.hpp"
#include "support/rigs.hpp"

using namespace mocapkf;
using namespace mocapkf::features;
using mocapkf::testing::JointSpec;
using mocapkf::testing::knee_bend_clip;
using mocapkf::testing::make_skeleton;
using mocapkf::testing::mb_rig;

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

std::string bound_name(const motion::Skeleton& s, const RoleBinding& b, Role r) {
  return s.joints[static_cast<std::size_t>(b[r])].name;
}

}  // namespace

// ---------------------------------------------------------------- peaks

TEST(Peaks, SampledSineHasItsExtremaAtTheQuarterPeriods) {
  // sin(2πt/40), t = 0..99: maxima at t = 10, 50, 90; minima at 30, 70.
  Eigen::VectorXd y(100);
  for (int t = 0; t < 100; ++t) y[t] = std::sin(2 * kPi * t / 40.0);
  EXPECT_EQ(find_peaks(y), (std::vector<int>{10, 50, 90}));
  EXPECT_EQ(find_valleys(y), (std::vector<int>{30, 70}));
  EXPECT_EQ(extrema_candidates(y), (std::vector<int>{0, 10, 30, 50, 70, 90, 99}));
  // −y swaps peaks and valleys and leaves the candidates alone.
  EXPECT_EQ(find_peaks(-y), (std::vector<int>{30, 70}));
  EXPECT_EQ(extrema_candidates(-y), extrema_candidates(y));
}

TEST(Peaks, FlatTopCountsOnceAtItsFirstSample) {
  EXPECT_EQ(find_peaks(vec({0, 1, 3, 3, 3, 1, 0})), (std::vector<int>{2}));
  EXPECT_EQ(find_valleys(vec({5, 1, 1, 1, 5})), (std::vector<int>{1}));
}

TEST(Peaks, PlateausIntoAnEndOrIntoAFurtherRiseAreNotPeaks) {
  EXPECT_TRUE(find_peaks(vec({0, 1, 2, 2, 2})).empty());               // plateau at the clip end
  EXPECT_TRUE(find_peaks(vec({3, 3, 1, 0})).empty());                  // plateau from the start: no rise
  EXPECT_EQ(find_peaks(vec({0, 2, 2, 3, 1})), (std::vector<int>{3}));  // shelf, then the real top
  EXPECT_EQ(find_peaks(vec({0, 1, 3, 3, 3, 1, 0, 2, 2})), (std::vector<int>{2}));
  EXPECT_EQ(find_valleys(vec({0, 1, 3, 3, 3, 1, 0, 2, 2})), (std::vector<int>{6}));
}

TEST(Peaks, EndpointsAreNeverPeaksButAlwaysCandidates) {
  EXPECT_TRUE(find_peaks(vec({5, 1, 5})).empty());
  EXPECT_EQ(extrema_candidates(vec({5, 1, 5})), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(extrema_candidates(vec({1, 2, 3, 4})), (std::vector<int>{0, 3}));
  EXPECT_EQ(extrema_candidates(vec({7})), (std::vector<int>{0}));
  EXPECT_EQ(extrema_candidates(vec({2, 2, 2, 2})), (std::vector<int>{0, 3}));
}

// ---------------------------------------------------------------- lowess

TEST(Lowess, SpanIsAShareOfTheClipMadeOddAndNeverBelowTheMinimum) {
  EXPECT_EQ(lowess_span(1000, 0.05, 5), 49);  // round(50) = 50 → 49
  EXPECT_EQ(lowess_span(1100, 0.05, 5), 55);
  EXPECT_EQ(lowess_span(60, 0.05, 5), 5);  // round(3) = 3 < 5
  EXPECT_EQ(lowess_span(4, 0.05, 5), 3);   // no more than the frames, odd
  EXPECT_EQ(lowess_span(2, 0.05, 5), 1);
}

TEST(Lowess, StraightLineAndConstantAreFixedPoints) {
  Eigen::VectorXd line(20), flat = Eigen::VectorXd::Constant(20, 3.7), out;
  for (int t = 0; t < 20; ++t) line[t] = 2.0 + 0.5 * t;
  for (int span : {3, 5, 7, 19, 21}) {
    lowess(line, span, out);
    EXPECT_TRUE(out.isApprox(line, 1e-12)) << "span " << span << ": " << out.transpose();
    lowess(flat, span, out);
    EXPECT_TRUE(out.isApprox(flat, 1e-12)) << "span " << span;
  }
}

TEST(Lowess, MatchesAnIndependentExactComputationOfMatlabsDefinition) {
  // y = 1 4 2 8 5 7 3, span 5. Exact rationals from a separate Python implementation of the
  // definition (window of 5 points, centred or shifted at the ends, tricube weights over the
  // distance to the farthest point, weighted least-squares line evaluated at the point).
  // By hand for the middle of the window at i = 2: weights (7/8)³ = 343/512 at ±1, 1 at 0, 0
  // at ±2, so (343/512 · (4 + 8) + 2) / (1 + 686/512) = 2570/599.
  const Eigen::VectorXd y = vec({1, 4, 2, 8, 5, 7, 3});
  Eigen::VectorXd out;
  lowess(y, 5, out);
  const Eigen::VectorXd expected =
      vec({161261065158.0 / 118167679459.0, 2478892864.0 / 918280137.0, 2570.0 / 599.0, 6497.0 / 1198.0,
           7705.0 / 1198.0, 4717614035.0 / 918280137.0, 911611298951.0 / 236335358918.0});
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(out[i], expected[i], 1e-12) << "sample " << i;
}

TEST(Lowess, TooShortASpanOrSeriesIsACopy) {
  const Eigen::VectorXd y = vec({1, 9, 2});
  Eigen::VectorXd out;
  lowess(y, 1, out);
  EXPECT_EQ(out, y);
  lowess(vec({4, 5}), 5, out);
  EXPECT_EQ(out, vec({4, 5}));
}

TEST(Lowess, IsLinearSoNegatingTheInputNegatesTheOutputExactly) {
  Eigen::VectorXd y(50), a, b;
  for (int t = 0; t < 50; ++t) y[t] = std::sin(0.3 * t) + 0.01 * t * t;
  lowess(y, 9, a);
  lowess(-y, 9, b);
  EXPECT_EQ(a, -b);
}

// ---------------------------------------------------------------- PCA

TEST(Pca, RankOneDataGivesItsDirectionAndAllTheVariance) {
  // x(t) = m + u · s(t): every centred sample lies along u.
  const Eigen::VectorXd u = vec({1, 3, -2, 0.5, 0, 0, 0, 0, 1});
  const Eigen::VectorXd m = vec({5, 4, 3, 2, 1, 0, -1, -2, -3});
  Eigen::MatrixXd x(9, 40);
  for (int t = 0; t < 40; ++t) x.col(t) = m + u * std::sin(0.7 * t + 0.2);
  const PrincipalComponent pc = first_principal_component(x);
  const Eigen::VectorXd unit = u.normalized();
  EXPECT_NEAR(std::abs(pc.direction.dot(unit)), 1.0, 1e-12);
  EXPECT_NEAR(pc.explained_variance, 1.0, 1e-12);
  // The largest component (3) is made positive, so the direction is +u/|u|, and the
  // projection is |u| · (s(t) − mean s).
  EXPECT_TRUE(pc.direction.isApprox(unit, 1e-10));
  Eigen::VectorXd s(40);
  for (int t = 0; t < 40; ++t) s[t] = std::sin(0.7 * t + 0.2);
  EXPECT_TRUE(pc.projection.isApprox((s.array() - s.mean()).matrix() * u.norm(), 1e-10));
}

TEST(Pca, ExplainedVarianceIsTheLargestEigenvalueShare) {
  // Two orthogonal zero-mean signals with amplitudes 3 and 1: eigenvalues 9 : 1.
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(9, 80);
  for (int t = 0; t < 80; ++t) {
    x(0, t) = 3 * std::cos(2 * kPi * t / 20);
    x(1, t) = std::sin(2 * kPi * t / 20);
  }
  const PrincipalComponent pc = first_principal_component(x);
  EXPECT_NEAR(pc.explained_variance, 0.9, 1e-12);
  EXPECT_NEAR(pc.direction[0], 1.0, 1e-12);
}

TEST(Pca, ConstantDataHasNoVariance) {
  const PrincipalComponent pc = first_principal_component(Eigen::MatrixXd::Constant(9, 30, 2.5));
  EXPECT_EQ(pc.explained_variance, 0.0);
  EXPECT_TRUE(pc.projection.isZero(0.0));
  EXPECT_EQ(pc.projection.size(), 30);
}

// ---------------------------------------------------------------- roles

TEST(RoleTable, EmbeddedTableParsesAndNamesEverySchemeForEveryRole) {
  const RoleTable& table = default_role_table();
  const std::vector<std::string> schemes{"cmu_mb", "cmu_asf", "daz", "bandai", "mixamo", "biovision", "anatomical"};
  EXPECT_EQ(table.schemes, schemes);
  for (const std::string& scheme : schemes)
    for (int r = 0; r < kRoleCount; ++r) {
      bool found = false;
      for (const RoleEntry& e : table.entries) found |= e.scheme == scheme && e.role == static_cast<Role>(r);
      EXPECT_TRUE(found) << scheme << " lacks " << to_string(static_cast<Role>(r));
    }
}

TEST(RoleTable, MalformedRowsAreReportedWithTheirLine) {
  try {
    parse_role_table("# ok\nHips\tx\tHips\nElbow\tx\tLeftElbow\n", "t.tsv");
    FAIL() << "unknown role accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t.tsv:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Elbow"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_role_table("Hips\tx\n", "t.tsv"), std::invalid_argument);
  EXPECT_THROW(parse_role_table("Hips\tx\tHips\textra\n", "t.tsv"), std::invalid_argument);
  EXPECT_EQ(parse_role_table("Head\ts\tHead\r\n\n", "t.tsv").entries.size(), 1u);  // CRLF is fine
}

TEST(RoleTable, NamesAreMatchedWithoutPrefixOrCase) {
  EXPECT_EQ(normalise_joint_name("mixamorig:LeftUpLeg"), "leftupleg");
  EXPECT_EQ(normalise_joint_name("a:b:Head"), "head");
  EXPECT_EQ(normalise_joint_name("HIPS"), "hips");
}

TEST(Roles, CmuMotionBuilderNamesBindExactly) {
  const motion::Skeleton s = make_skeleton(mb_rig());
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "cmu_mb");
  EXPECT_TRUE(b.approximated.empty());
  for (int r = 0; r < kRoleCount; ++r) {
    const auto role = static_cast<Role>(r);
    const std::string expected = role == Role::HeadTop ? "Head_End" : std::string(to_string(role));
    EXPECT_EQ(bound_name(s, b, role), expected);
  }
}

TEST(Roles, CmuAsfBoneNamesBindToTheBonesStartJoints) {
  const motion::Skeleton s = make_skeleton({{"root", ""},
                                            {"lhipjoint", "root"},
                                            {"lfemur", "lhipjoint"},
                                            {"ltibia", "lfemur"},
                                            {"lfoot", "ltibia"},
                                            {"rhipjoint", "root"},
                                            {"rfemur", "rhipjoint"},
                                            {"rtibia", "rfemur"},
                                            {"rfoot", "rtibia"},
                                            {"lowerback", "root"},
                                            {"upperback", "lowerback"},
                                            {"thorax", "upperback"},
                                            {"lowerneck", "thorax"},
                                            {"upperneck", "lowerneck"},
                                            {"head", "upperneck"},
                                            {"head_End", "head", 0, 0, 0, true},
                                            {"lclavicle", "thorax"},
                                            {"lhumerus", "lclavicle"},
                                            {"lradius", "lhumerus"},
                                            {"lwrist", "lradius"},
                                            {"rclavicle", "thorax"},
                                            {"rhumerus", "rclavicle"},
                                            {"rradius", "rhumerus"},
                                            {"rwrist", "rradius"}});
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "cmu_asf");
  EXPECT_TRUE(b.approximated.empty());
  EXPECT_EQ(bound_name(s, b, Role::Hips), "root");
  EXPECT_EQ(bound_name(s, b, Role::LeftUpLeg), "lfemur");
  EXPECT_EQ(bound_name(s, b, Role::RightFoot), "rfoot");
  EXPECT_EQ(bound_name(s, b, Role::LeftArm), "lhumerus");
  EXPECT_EQ(bound_name(s, b, Role::RightHand), "rwrist");
  EXPECT_EQ(bound_name(s, b, Role::Spine1), "thorax");
  EXPECT_EQ(bound_name(s, b, Role::HeadTop), "head_End");
}

TEST(Roles, DazNamesBindAndTheMissingHeadEndSiteFallsBackToTheHead) {
  // As in the cgspeed DAZ release: the head carries the eyes, no end site of its own.
  const motion::Skeleton s = make_skeleton({{"hip", ""},
                                            {"abdomen", "hip"},
                                            {"chest", "abdomen"},
                                            {"neck", "chest"},
                                            {"head", "neck"},
                                            {"leftEye", "head"},
                                            {"leftEye_End", "leftEye", 0, 0, 0, true},
                                            {"rightEye", "head"},
                                            {"rCollar", "chest"},
                                            {"rShldr", "rCollar"},
                                            {"rForeArm", "rShldr"},
                                            {"rHand", "rForeArm"},
                                            {"lCollar", "chest"},
                                            {"lShldr", "lCollar"},
                                            {"lForeArm", "lShldr"},
                                            {"lHand", "lForeArm"},
                                            {"rButtock", "hip"},
                                            {"rThigh", "rButtock"},
                                            {"rShin", "rThigh"},
                                            {"rFoot", "rShin"},
                                            {"lButtock", "hip"},
                                            {"lThigh", "lButtock"},
                                            {"lShin", "lThigh"},
                                            {"lFoot", "lShin"}});
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "daz");
  EXPECT_EQ(b.approximated, (std::vector<std::string>{"HeadTop=head"}));
  EXPECT_EQ(bound_name(s, b, Role::HeadTop), "head");
  EXPECT_EQ(bound_name(s, b, Role::LeftUpLeg), "lThigh");
  EXPECT_EQ(bound_name(s, b, Role::LeftArm), "lShldr");
  EXPECT_EQ(bound_name(s, b, Role::Spine1), "chest");
  EXPECT_EQ(bound_name(s, b, Role::Hips), "hip");
}

TEST(Roles, BandaiNamesBindAndAnyEndSiteUnderTheHeadIsTheHeadTop) {
  const motion::Skeleton s = make_skeleton({{"joint_Root", ""},
                                            {"Hips", "joint_Root"},
                                            {"Spine", "Hips"},
                                            {"Chest", "Spine"},
                                            {"Neck", "Chest"},
                                            {"Head", "Neck"},
                                            {"Site", "Head", 0, 0, 0, true},  // whatever the reader calls an end site
                                            {"Shoulder_L", "Chest"},
                                            {"UpperArm_L", "Shoulder_L"},
                                            {"LowerArm_L", "UpperArm_L"},
                                            {"Hand_L", "LowerArm_L"},
                                            {"Shoulder_R", "Chest"},
                                            {"UpperArm_R", "Shoulder_R"},
                                            {"LowerArm_R", "UpperArm_R"},
                                            {"Hand_R", "LowerArm_R"},
                                            {"UpperLeg_L", "Hips"},
                                            {"LowerLeg_L", "UpperLeg_L"},
                                            {"Foot_L", "LowerLeg_L"},
                                            {"UpperLeg_R", "Hips"},
                                            {"LowerLeg_R", "UpperLeg_R"},
                                            {"Foot_R", "LowerLeg_R"}});
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "bandai");
  EXPECT_TRUE(b.approximated.empty());
  EXPECT_EQ(bound_name(s, b, Role::Hips), "Hips");
  EXPECT_EQ(bound_name(s, b, Role::HeadTop), "Site");
  EXPECT_EQ(bound_name(s, b, Role::LeftFoot), "Foot_L");
  EXPECT_EQ(bound_name(s, b, Role::RightArm), "UpperArm_R");
  EXPECT_EQ(bound_name(s, b, Role::Spine1), "Chest");
}

TEST(Roles, AHugeDeepSkeletonBindsLikeASmallOne) {
  // Hips → a spine of 40,000 joints → two arms and a 20,000-joint unnamed neck: the shoulders
  // are where the arms branch and the head is the neck's deepest joint. Walking every joint's
  // chain (as role binding once did) costs ~10^9 steps here; the binding is linear now.
  motion::Skeleton s;
  auto add = [&](const char* prefix, int number, int parent, bool end_site = false) {
    motion::Joint j;
    j.name = prefix;  // appended, not `prefix + to_string`: GCC 12 warns falsely (-Wrestrict) on that
    if (number >= 0) j.name += std::to_string(number);
    j.parent = parent;
    j.offset = {0, 1, 0};
    j.end_site = end_site;
    s.joints.push_back(std::move(j));
    return static_cast<int>(s.joints.size()) - 1;
  };
  int spine = add("Hips", -1, -1);
  for (int i = 0; i < 40000; ++i) spine = add("s", i, spine);
  int arm = add("LeftArm", -1, spine);
  add("LeftHand", -1, add("LeftForeArm", -1, arm));
  arm = add("RightArm", -1, spine);
  add("RightHand", -1, add("RightForeArm", -1, arm));
  int neck = spine;
  for (int i = 0; i < 20000; ++i) neck = add("n", i, neck);
  add("n_End", -1, neck, true);
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(bound_name(s, b, Role::Spine1), "s39999");
  EXPECT_EQ(bound_name(s, b, Role::Head), "n19999");
  EXPECT_EQ(bound_name(s, b, Role::HeadTop), "n_End");
  EXPECT_EQ(bound_name(s, b, Role::LeftHand), "LeftHand");
  EXPECT_EQ(bound_name(s, b, Role::LeftUpLeg), "Hips");  // no legs: both stand in at the hips
}

TEST(Roles, MixamoPrefixIsIgnoredAndSpine2IsWhereTheArmsBranch) {
  std::vector<JointSpec> specs;
  for (JointSpec j : std::vector<JointSpec>{{"Hips", ""},
                                            {"Spine", "Hips"},
                                            {"Spine1", "Spine"},
                                            {"Spine2", "Spine1"},
                                            {"Neck", "Spine2"},
                                            {"Head", "Neck"},
                                            {"HeadTop_End", "Head"},
                                            {"LeftShoulder", "Spine2"},
                                            {"LeftArm", "LeftShoulder"},
                                            {"LeftForeArm", "LeftArm"},
                                            {"LeftHand", "LeftForeArm"},
                                            {"RightShoulder", "Spine2"},
                                            {"RightArm", "RightShoulder"},
                                            {"RightForeArm", "RightArm"},
                                            {"RightHand", "RightForeArm"},
                                            {"RightUpLeg", "Hips"},
                                            {"RightLeg", "RightUpLeg"},
                                            {"RightFoot", "RightLeg"},
                                            {"LeftUpLeg", "Hips"},
                                            {"LeftLeg", "LeftUpLeg"},
                                            {"LeftFoot", "LeftLeg"}}) {
    j.name = "mixamorig:" + j.name;
    if (!j.parent.empty()) j.parent = "mixamorig:" + j.parent;
    specs.push_back(j);
  }
  const motion::Skeleton s = make_skeleton(specs);
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "mixamo");
  EXPECT_TRUE(b.approximated.empty());
  EXPECT_EQ(bound_name(s, b, Role::Spine1), "mixamorig:Spine2");
  EXPECT_EQ(bound_name(s, b, Role::HeadTop), "mixamorig:HeadTop_End");
  EXPECT_EQ(bound_name(s, b, Role::LeftUpLeg), "mixamorig:LeftUpLeg");
}

TEST(Roles, TheOtherFixturesNamingStylesBind) {
  // tests/data/other/test_mocapbank_crlf.bvh: LeftHip/LeftKnee/LeftAnkle, LeftShoulder/LeftWrist, Chest2.
  const motion::Skeleton mocapbank = make_skeleton({{"Hips", ""},
                                                    {"Chest", "Hips"},
                                                    {"Chest2", "Chest"},
                                                    {"LeftCollar", "Chest2"},
                                                    {"LeftShoulder", "LeftCollar"},
                                                    {"LeftElbow", "LeftShoulder"},
                                                    {"LeftWrist", "LeftElbow"},
                                                    {"RightCollar", "Chest2"},
                                                    {"RightShoulder", "RightCollar"},
                                                    {"RightElbow", "RightShoulder"},
                                                    {"RightWrist", "RightElbow"},
                                                    {"Neck", "Chest2"},
                                                    {"Head", "Neck"},
                                                    {"Head_End", "Head", 0, 0, 0, true},
                                                    {"LeftHip", "Hips"},
                                                    {"LeftKnee", "LeftHip"},
                                                    {"LeftAnkle", "LeftKnee"},
                                                    {"RightHip", "Hips"},
                                                    {"RightKnee", "RightHip"},
                                                    {"RightAnkle", "RightKnee"}});
  RoleBinding b = bind_roles(mocapbank);
  EXPECT_EQ(b.scheme, "anatomical");
  EXPECT_TRUE(b.approximated.empty());
  EXPECT_EQ(bound_name(mocapbank, b, Role::Spine1), "Chest2");
  EXPECT_EQ(bound_name(mocapbank, b, Role::LeftArm), "LeftShoulder");
  EXPECT_EQ(bound_name(mocapbank, b, Role::RightFoot), "RightAnkle");

  // tests/data/other/bvhio_example.bvh: Chest, LeftUpArm/LeftLowArm, LeftUpLeg/LeftLowLeg.
  const motion::Skeleton bvhio = make_skeleton({{"Hips", ""},
                                                {"Chest", "Hips"},
                                                {"Neck", "Chest"},
                                                {"Head", "Neck"},
                                                {"Head_End", "Head", 0, 0, 0, true},
                                                {"LeftCollar", "Chest"},
                                                {"LeftUpArm", "LeftCollar"},
                                                {"LeftLowArm", "LeftUpArm"},
                                                {"LeftHand", "LeftLowArm"},
                                                {"RightCollar", "Chest"},
                                                {"RightUpArm", "RightCollar"},
                                                {"RightLowArm", "RightUpArm"},
                                                {"RightHand", "RightLowArm"},
                                                {"LeftUpLeg", "Hips"},
                                                {"LeftLowLeg", "LeftUpLeg"},
                                                {"LeftFoot", "LeftLowLeg"},
                                                {"RightUpLeg", "Hips"},
                                                {"RightLowLeg", "RightUpLeg"},
                                                {"RightFoot", "RightLowLeg"}});
  b = bind_roles(bvhio);
  EXPECT_EQ(b.scheme, "biovision");
  EXPECT_TRUE(b.approximated.empty());
  EXPECT_EQ(bound_name(bvhio, b, Role::LeftArm), "LeftUpArm");
  EXPECT_EQ(bound_name(bvhio, b, Role::Spine1), "Chest");
}

TEST(Roles, MatchingIgnoresCase) {
  std::vector<JointSpec> specs = mb_rig();
  for (JointSpec& j : specs) {
    for (char& c : j.name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (char& c : j.parent) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  const motion::Skeleton s = make_skeleton(specs);
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "cmu_mb");
  EXPECT_TRUE(b.approximated.empty());
  EXPECT_EQ(bound_name(s, b, Role::LeftUpLeg), "LEFTUPLEG");
}

TEST(Roles, MissingRolesFallBackAlongTheirChainAndSaySo) {
  std::vector<JointSpec> specs = mb_rig();
  auto rename = [&](const std::string& from, const std::string& to) {
    for (JointSpec& j : specs) {
      if (j.name == from) j.name = to;
      if (j.parent == from) j.parent = to;
    }
  };
  rename("Spine1", "UpperChest");    // arms' common ancestor stands in
  rename("LeftFoot", "LeftAnkleX");  // two joints below LeftUpLeg
  rename("RightUpLeg", "RThighX");   // two joints above RightFoot
  rename("Head_End", "Crown");       // still an end site under Head: exact
  const motion::Skeleton s = make_skeleton(specs);
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "cmu_mb");
  EXPECT_EQ(b.approximated,
            (std::vector<std::string>{"LeftFoot=LeftAnkleX", "RightUpLeg=RThighX", "Spine1=UpperChest"}));
  EXPECT_EQ(bound_name(s, b, Role::HeadTop), "Crown");
}

TEST(Roles, NoHeadEndSiteAndNoSpine1FallBackToHeadAndToTheSpineBetweenHipsAndHead) {
  // Arms hang off the hips here, so their common ancestor is no spine joint: the middle joint
  // between Hips and Head (Spine, Chest, Neck → Chest) stands in.
  const motion::Skeleton s = make_skeleton({{"Hips", ""},
                                            {"Spine", "Hips"},
                                            {"Chest", "Spine"},
                                            {"Neck", "Chest"},
                                            {"Head", "Neck"},
                                            {"LeftArm", "Hips"},
                                            {"LeftHand", "LeftArm"},
                                            {"RightArm", "Hips"},
                                            {"RightHand", "RightArm"},
                                            {"LeftUpLeg", "Hips"},
                                            {"LeftFoot", "LeftUpLeg"},
                                            {"RightUpLeg", "Hips"},
                                            {"RightFoot", "RightUpLeg"}});
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.approximated, (std::vector<std::string>{"HeadTop=Head", "Spine1=Chest"}));
}

TEST(Roles, ASkeletonWithNoKnownNamesStillBindsEveryRole) {
  // tests/data/other/sinusoidal.bvh: base → child1 → child2 → child3.
  const motion::Skeleton s =
      make_skeleton({{"base", ""}, {"child1", "base"}, {"child2", "child1"}, {"child3", "child2"}});
  const RoleBinding b = bind_roles(s);
  EXPECT_EQ(b.scheme, "");
  EXPECT_EQ(b.approximated.size(), static_cast<std::size_t>(kRoleCount));
  EXPECT_EQ(b.approximated.front(), "Hips=base");
  for (int r = 0; r < kRoleCount; ++r) EXPECT_GE(b.joints[static_cast<std::size_t>(r)], 0);
  EXPECT_THROW(bind_roles(motion::Skeleton{}), std::invalid_argument);
}

// ---------------------------------------------------------------- distances and the curve

TEST(Distances, RestPoseDistancesOfTheHandBuiltRig) {
  const motion::Skeleton s = make_skeleton(mb_rig());
  const motion::FramePositions rest = motion::rest_positions(s);
  motion::ClipPositions positions(1, rest.size());
  positions.row(0) = Eigen::Map<const Eigen::RowVectorXd>(rest.data(), rest.size());
  const double height = 2.0;
  const Eigen::MatrixXd d = joint_distances(positions, bind_roles(s), height);
  ASSERT_EQ(d.rows(), 9);
  ASSERT_EQ(d.cols(), 1);
  // Hips (0,100,0); LeftUpLeg (10,100,0); LeftFoot (10,10,0); Head (0,150,0); Head_End (0,165,0);
  // Spine1 (0,130,0); LeftArm (15,140,0); LeftHand (65,140,0).
  EXPECT_NEAR(d(0), 90 / height, 1e-12);                              // d1 hip–foot
  EXPECT_NEAR(d(1), 90 / height, 1e-12);                              // d2
  EXPECT_NEAR(d(2), 20 / height, 1e-12);                              // d3 feet apart
  EXPECT_NEAR(d(3), 50 / height, 1e-12);                              // d4 shoulder–hand
  EXPECT_NEAR(d(4), 50 / height, 1e-12);                              // d5
  EXPECT_NEAR(d(5), 50 / height, 1e-12);                              // d6 head–hips
  EXPECT_NEAR(d(6), 35 / height, 1e-12);                              // d7 head top–Spine1
  EXPECT_NEAR(d(7), std::sqrt(55.0 * 55 + 40 * 40) / height, 1e-12);  // d8 hand–hip
  EXPECT_NEAR(d(8), std::sqrt(55.0 * 55 + 40 * 40) / height, 1e-12);  // d9
  EXPECT_THROW(joint_distances(positions, bind_roles(s), 0.0), std::invalid_argument);
  EXPECT_THROW(joint_distances(motion::ClipPositions(1, 6), bind_roles(s), 1.0), std::invalid_argument);
}

TEST(Curve, KneeBendingPeriodicallyHasCandidatesAtTheBendExtremes) {
  // θ(t) peaks at t = 20, 60, 100 and is straight at 0, 40, 80, 120. Only d1 (shrinks with θ)
  // and d3 (grows with θ) move, both monotonically in θ, so c(t) is a monotone function of θ(t)
  // and its extrema are θ's. Lowess (span 5) keeps them: θ is symmetric about each extreme.
  const motion::Clip clip = knee_bend_clip(121, 40);
  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  const double height = motion::skeleton_height(clip.skeleton);
  const FeatureCurve curve = compute_curve(clip.skeleton, positions, height);
  EXPECT_EQ(curve.distances.rows(), 9);
  EXPECT_EQ(curve.distances.cols(), 121);
  EXPECT_EQ(curve.smoothed.size(), 121);
  EXPECT_EQ(curve.candidates, (std::vector<int>{0, 20, 40, 60, 80, 100, 120}));
  EXPECT_TRUE(curve.approximated_roles.empty());
  // Nothing but d1 and d3 moves.
  for (int k : {1, 3, 4, 5, 6, 7, 8}) EXPECT_NEAR(curve.direction[k], 0.0, 1e-9) << "d" << k + 1;
  EXPECT_LT(curve.direction[0] * curve.direction[2], 0.0);  // d1 and d3 move against each other
  EXPECT_GT(curve.explained_variance, 0.99);                // two near-collinear functions of one angle
  // The stages are wired as documented.
  Eigen::VectorXd smoothed;
  lowess(curve.projected, lowess_span(121, 0.05, 5), smoothed);
  EXPECT_EQ(smoothed, curve.smoothed);
}

TEST(Curve, ARigidlyTranslatingBodyHasAFlatCurve) {
  motion::Clip clip = knee_bend_clip(50, 40);
  for (int t = 0; t < 50; ++t) {
    clip.values.row(t).setZero();
    clip.values(t, 0) = 3.0 * t;  // Hips Xposition only
    clip.values(t, 1) = 100.0;
  }
  const FeatureCurve curve =
      compute_curve(clip.skeleton, motion::forward_kinematics(clip), motion::skeleton_height(clip.skeleton));
  EXPECT_NEAR(curve.explained_variance, 0.0, 1e-12);
  EXPECT_EQ(curve.candidates, (std::vector<int>{0, 49}));
}

// ---------------------------------------------------------------- real fixtures (tests/data)

namespace {

struct RealCurve {
  motion::Clip clip;
  RoleBinding binding;
  FeatureCurve curve;
};

RealCurve real_curve(const std::string& relative) {
  RealCurve r;
  int first = 0;
  r.clip = analysis::analysed_frames(io::read_bvh(std::string(MOCAPKF_TEST_DATA) + "/" + relative), false, first);
  r.binding = bind_roles(r.clip.skeleton);
  r.curve =
      compute_curve(r.clip.skeleton, motion::forward_kinematics(r.clip), motion::skeleton_height(r.clip.skeleton));
  return r;
}

void expect_well_formed(const RealCurve& r) {
  const int frames = r.clip.frames();
  EXPECT_EQ(r.curve.distances.rows(), 9);
  EXPECT_EQ(r.curve.distances.cols(), frames);
  EXPECT_EQ(r.curve.smoothed.size(), frames);
  ASSERT_GE(r.curve.candidates.size(), 2u);
  EXPECT_EQ(r.curve.candidates.front(), 0);
  EXPECT_EQ(r.curve.candidates.back(), frames - 1);
  EXPECT_TRUE(std::is_sorted(r.curve.candidates.begin(), r.curve.candidates.end()));
  EXPECT_GT(r.curve.explained_variance, 0.0);
  EXPECT_LE(r.curve.explained_variance, 1.0);
  EXPECT_TRUE(r.curve.distances.allFinite());
  // Distances are shares of the body height: a real pose has none above ~1.5 heights.
  EXPECT_GT(r.curve.distances.minCoeff(), 0.0);
  EXPECT_LT(r.curve.distances.maxCoeff(), 1.5);
}

}  // namespace

TEST(RealFixtures, CmuMotionBuilderClipBindsEveryRoleExactly) {
  const RealCurve r = real_curve("cmu_mb/05_06.bvh");
  EXPECT_EQ(r.clip.frames(), 885);  // no inserted T-pose in this re-saved file
  EXPECT_EQ(r.binding.scheme, "cmu_mb");
  EXPECT_TRUE(r.curve.approximated_roles.empty());
  EXPECT_EQ(r.clip.skeleton.joints[static_cast<std::size_t>(r.binding[Role::HeadTop])].name, "Head_End");
  expect_well_formed(r);
}

TEST(RealFixtures, CmuMotionBuilderClipWithItsTposeLeftOut) {
  const RealCurve r = real_curve("cmu_mb/01_01.bvh");
  EXPECT_EQ(r.clip.frames(), 2751);  // 2,752 in the file, frame 0 the inserted T-pose
  EXPECT_EQ(r.binding.scheme, "cmu_mb");
  EXPECT_TRUE(r.curve.approximated_roles.empty());
  expect_well_formed(r);
}

TEST(RealFixtures, DazClipHasNoHeadEndSite) {
  const RealCurve r = real_curve("cmu_daz/09_06.bvh");
  EXPECT_EQ(r.binding.scheme, "daz");
  EXPECT_EQ(r.curve.approximated_roles, (std::vector<std::string>{"HeadTop=head"}));
  expect_well_formed(r);
}

TEST(RealFixtures, AsfNamedBvhBindsTheAsfBones) {
  const RealCurve r = real_curve("cmu_asfnames/16_01.bvh");
  EXPECT_EQ(r.binding.scheme, "cmu_asf");
  EXPECT_TRUE(r.curve.approximated_roles.empty());
  const auto& j = r.clip.skeleton.joints;
  EXPECT_EQ(j[static_cast<std::size_t>(r.binding[Role::Hips])].name, "hip");
  EXPECT_EQ(j[static_cast<std::size_t>(r.binding[Role::LeftUpLeg])].name, "lfemur");
  EXPECT_EQ(j[static_cast<std::size_t>(r.binding[Role::RightHand])].name, "rwrist");
  EXPECT_EQ(j[static_cast<std::size_t>(r.binding[Role::HeadTop])].name, "head_End");
  expect_well_formed(r);
}

TEST(RealFixtures, OtherNamingSchemesBindWithoutStandIns) {
  const std::vector<std::pair<std::string, std::string>> files{
      {"other/bandai1_kick_normal_001.bvh", "bandai"},
      {"other/bandai2_run_normal_001.bvh", "bandai"},
      {"other/test_freebvh_mixamo.bvh", "mixamo"},
      {"other/test_mocapbank_crlf.bvh", "anatomical"},
  };
  for (const auto& [file, scheme] : files) {
    const RealCurve r = real_curve(file);
    EXPECT_EQ(r.binding.scheme, scheme) << file;
    EXPECT_TRUE(r.curve.approximated_roles.empty()) << file;
    expect_well_formed(r);
  }
  // bvhio_example has 2 frames only: roles bind, the curve is all ends.
  const RealCurve two = real_curve("other/bvhio_example.bvh");
  EXPECT_EQ(two.binding.scheme, "biovision");
  EXPECT_TRUE(two.curve.approximated_roles.empty());
  EXPECT_EQ(two.curve.candidates, (std::vector<int>{0, 1}));
}

TEST(RealFixtures, ARigWithNoKnownNamesStillGetsACurve) {
  const RealCurve r = real_curve("other/sinusoidal.bvh");  // base, child1..3, no End Sites
  EXPECT_EQ(r.binding.scheme, "");
  EXPECT_EQ(r.curve.approximated_roles.size(), static_cast<std::size_t>(kRoleCount));
  EXPECT_EQ(r.curve.smoothed.size(), r.clip.frames());
}

TEST(RealFixtures, AsfAmcClipBindsTheAsfBonesAndTheHeadTip) {
  const motion::Clip clip = io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/cmu_asfamc/01_01.amc");
  const RoleBinding b = bind_roles(clip.skeleton);
  EXPECT_EQ(b.scheme, "cmu_asf");
  EXPECT_TRUE(b.approximated.empty());
  const auto& j = clip.skeleton.joints;
  EXPECT_EQ(j[static_cast<std::size_t>(b[Role::Hips])].name, "root");
  EXPECT_EQ(j[static_cast<std::size_t>(b[Role::LeftUpLeg])].name, "lfemur");
  EXPECT_EQ(j[static_cast<std::size_t>(b[Role::LeftHand])].name, "lwrist");
  EXPECT_EQ(j[static_cast<std::size_t>(b[Role::Spine1])].name, "thorax");
  EXPECT_EQ(j[static_cast<std::size_t>(b[Role::HeadTop])].name, "head_End");
  const FeatureCurve curve =
      compute_curve(clip.skeleton, motion::forward_kinematics(clip), motion::skeleton_height(clip.skeleton));
  EXPECT_EQ(curve.smoothed.size(), clip.frames());
  EXPECT_GT(curve.explained_variance, 0.0);
  EXPECT_LT(curve.distances.maxCoeff(), 1.5);
  EXPECT_GT(curve.distances.minCoeff(), 0.0);
}

TEST(RealFixtures, TheSameTrialAsAmcAndAsBvhGivesTheSameDistances) {
  // 01_01: the AMC and the cgspeed MB BVH (one T-pose frame more) are one capture on two
  // skeletons (different bone layouts, proportions, units and names). Each distance must
  // follow the same course in time. d1–d6 join joints the two rigs share one to one (hips,
  // feet, shoulders, wrists, head): correlation above 0.99. d7–d9 also depend on the spine and
  // head tip, which cgspeed rebuilt differently (LowerBack/Spine/Spine1 for lowerback/
  // upperback/thorax): above 0.9. And the first principal direction agrees up to sign.
  const motion::Clip amc = io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/cmu_asfamc/01_01.amc");
  int first = 0;
  const motion::Clip bvh =
      analysis::analysed_frames(io::read_bvh(std::string(MOCAPKF_TEST_DATA) + "/cmu_mb/01_01.bvh"), false, first);
  ASSERT_EQ(first, 1);
  ASSERT_EQ(amc.frames(), bvh.frames());
  const FeatureCurve a =
      compute_curve(amc.skeleton, motion::forward_kinematics(amc), motion::skeleton_height(amc.skeleton));
  const FeatureCurve b =
      compute_curve(bvh.skeleton, motion::forward_kinematics(bvh), motion::skeleton_height(bvh.skeleton));
  for (int k = 0; k < 9; ++k) {
    const Eigen::ArrayXd x = a.distances.row(k).transpose().array() - a.distances.row(k).mean();
    const Eigen::ArrayXd y = b.distances.row(k).transpose().array() - b.distances.row(k).mean();
    const double correlation = (x * y).sum() / std::sqrt((x * x).sum() * (y * y).sum());
    EXPECT_GT(correlation, k < 6 ? 0.99 : 0.9) << "d" << k + 1;
  }
  EXPECT_GT(std::abs(a.direction.dot(b.direction)), 0.95);
}
