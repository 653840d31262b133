// The method table (keyframes/methods.hpp): what every method shares, and what is derived from
// the table — the params key, the stored parameters, the docs list.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "analysis/analyse.hpp"
#include "analysis/record.hpp"
#include "io/load.hpp"
#include "keyframes/methods.hpp"
#include "meta/member_count.hpp"
#include "motion/fk.hpp"
#include "support/rigs.hpp"

using namespace mocapkf;
using namespace mocapkf::keyframes;

namespace {

template <class T>
constexpr bool is_optional = false;
template <class T>
constexpr bool is_optional<std::optional<T>> = true;

// A different valid value of the same type.
template <class T>
void perturb(T& value) {
  if constexpr (std::is_same_v<T, bool>)
    value = !value;
  else if constexpr (std::is_arithmetic_v<T>)
    value = value + 1;
  else if constexpr (is_optional<T>)
    value = value ? *value + 1 : 1;
  else
    value.push_back(value.empty() ? 1.0 : value.back() + 1.0);  // a list of values
}

// Perturbs field number `index` of method `M`'s settings; false when it has no such field.
template <class M>
bool perturb_field(Params& params, int index) {
  int i = 0;
  bool done = false;
  M::Settings::fields(params.of<M>(), [&](auto field) {
    if (i++ == index) {
      perturb(field.value);
      done = true;
    }
  });
  return done;
}

// A 40-frame clip of a swinging arm, with its positions and curve.
struct Swing {
  motion::Clip clip;
  motion::ClipPositions positions;
  features::FeatureCurve curve;
  Swing() {
    clip.skeleton =
        mocapkf::testing::make_skeleton({{"Hips", ""}, {"Arm", "Hips", 10, 0, 0}, {"Arm_End", "Arm", 10, 0, 0, true}});
    clip.values = motion::ChannelMatrix::Zero(40, clip.skeleton.channel_count());
    clip.frame_time = 1.0 / 30.0;
    for (int t = 0; t < 40; ++t) clip.values(t, clip.skeleton.channel_count() - 1) = 60.0 * std::sin(t / 5.0);
    positions = motion::forward_kinematics(clip);
    curve.smoothed = curve.projected = Eigen::VectorXd::LinSpaced(40, 0.0, 1.0);
    curve.candidates = {0, 39};
  }
  SelectionInput input() const { return {clip, positions, curve, 20.0}; }
};

// Settings with a member its fields() forgets.
struct Forgotten {
  double listed = 1.0;
  int forgotten = 2;
  template <class S, class F>
  static constexpr void fields(S& x, F&& f) {
    f(Field{"listed", x.listed, "", ""});
  }
};

}  // namespace

TEST(MethodTable, IdsAreUniqueAndLookedUpByName) {
  std::set<std::string_view> ids;
  for (const MethodInfo& m : method_infos()) {
    EXPECT_TRUE(ids.insert(m.id).second) << m.id;
    EXPECT_EQ(&find_method(m.id), &m);
    EXPECT_FALSE(m.summary.empty()) << m.id;
  }
  EXPECT_EQ(method_list(), "amplitude, budget, uniform, saliency, quaternion, chord, nearopt, optimal, budget-exact");
  try {
    find_method("amplitud");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'amplitud' (known: amplitude, budget, uniform"), std::string::npos)
        << e.what();
  }
}

TEST(MethodTable, EverySettingsFieldIsListed) {
  // Compile-time already (MethodTable's static_assert); here the counts themselves.
  EXPECT_TRUE(lists_every_member<Amplitude::Settings>());
  EXPECT_EQ(meta::member_count<Amplitude::Settings>(), 3u);
  EXPECT_EQ(meta::member_count<Saliency::Settings>(), 2u);
  EXPECT_EQ(meta::member_count<Uniform::Settings>(), 0u);
  EXPECT_FALSE(lists_every_member<Forgotten>());
}

TEST(ParamsKey, ChangesWithEveryFieldOfEveryMethod) {
  int fields = 0;
  Methods::for_each([&]<class M>(std::type_identity<M>) {
    analysis::AnalysisOptions options;
    options.methods = {std::string(M::info.id)};
    const std::string base = analysis::params_key(options);
    EXPECT_EQ(base, analysis::params_key(options)) << "stable";
    for (int i = 0;; ++i) {
      analysis::AnalysisOptions changed = options;
      if (!perturb_field<M>(changed.params, i)) break;
      ++fields;
      EXPECT_NE(analysis::params_key(changed), base) << M::info.id << " field " << i;
    }
  });
  // tau, s, min_gap_s | sigmas_s, min_gap_s | max_sweeps | position_cost | max_segment | budget |
  // budget, max_segment (budget-exact)
  EXPECT_EQ(fields, 11);
}

TEST(ParamsKey, HoldsTheRevisionOfEveryChangedMethod) {
  // A method at revision 1 adds nothing (keys written before revisions existed stay valid);
  // budget is at revision 4 (its walk-down search), so an index from before re-analyses budget's clips.
  analysis::AnalysisOptions a;
  a.methods = {"amplitude", "uniform"};
  EXPECT_EQ(nlohmann::json::parse(analysis::params_key(a)).count("revisions"), 0u);
  a.methods = {"amplitude", "budget"};
  const nlohmann::json key = nlohmann::json::parse(analysis::params_key(a));
  ASSERT_EQ(key.count("revisions"), 1u);
  EXPECT_EQ(key["revisions"], (nlohmann::json{{"budget", Budget::info.revision}}));
  EXPECT_EQ(Budget::info.revision, 4);
}

TEST(ParamsKey, HoldsTheSettingsOfTheMethodsThatDecide) {
  analysis::AnalysisOptions a;
  a.methods = {"uniform"};
  const std::string base = analysis::params_key(a);
  // uniform takes amplitude's K when none is given: amplitude's settings decide too ...
  analysis::AnalysisOptions b = a;
  b.params.of<Amplitude>().tau = 0.75;
  EXPECT_NE(analysis::params_key(b), base);
  // ... but not once K is given, and a method not run never does.
  a.params.k = 10;
  b.params.k = 10;
  EXPECT_EQ(analysis::params_key(b), analysis::params_key(a));
  b = a;
  b.params.of<Optimal>().max_segment = 7;
  EXPECT_EQ(analysis::params_key(b), analysis::params_key(a));
  for (auto change : {+[](analysis::AnalysisOptions& o) {
                        o.methods = {"uniform", "chord"};
                      },
                      +[](analysis::AnalysisOptions& o) { o.params.k = 11; },
                      +[](analysis::AnalysisOptions& o) { o.params.interpolation = eval::Interpolation::Slerp; },
                      +[](analysis::AnalysisOptions& o) { o.curve.lowess_span_fraction = 0.1; },
                      +[](analysis::AnalysisOptions& o) { o.curve.lowess_min_span = 9; },
                      +[](analysis::AnalysisOptions& o) { o.keep_tpose = true; }}) {
    b = a;
    change(b);
    EXPECT_NE(analysis::params_key(b), analysis::params_key(a));
  }
}

TEST(SharedChecks, ApplyToEveryMethod) {
  const Swing s;
  Params params;
  params.k = 5;
  params.of<Budget>().budget = 1.0;
  params.of<BudgetExact>().budget = 1.0;
  Methods::for_each([&]<class M>(std::type_identity<M>) {
    const std::string id(M::info.id);
    const std::vector<int> keys = select(id, s.input(), params);
    ASSERT_FALSE(keys.empty()) << id;
    EXPECT_EQ(keys.front(), 0) << id;
    EXPECT_EQ(keys.back(), 39) << id;
    if (M::info.k != KUse::None) {
      EXPECT_EQ(keys.size(), 5u) << id;
    }

    const motion::ClipPositions short_positions = s.positions.topRows(39);
    const SelectionInput bad{s.clip, short_positions, s.curve, 20.0};
    EXPECT_THROW(select(id, bad, params), std::invalid_argument) << id;

    Params k_too_small = params;
    k_too_small.k = 1;
    if (M::info.k != KUse::None) {
      EXPECT_THROW(select(id, s.input(), k_too_small), std::invalid_argument) << id;
    }
    Params no_k = params;
    no_k.k.reset();
    if (M::info.k == KUse::Required) {
      EXPECT_THROW(select(id, s.input(), no_k), std::invalid_argument) << id;
    }
    Params k_all = params;
    k_all.k = 40;
    if (M::info.k != KUse::None) {
      EXPECT_EQ(select(id, s.input(), k_all).size(), 40u) << id;
    }
  });
  Params no_budget = params;
  no_budget.of<Budget>().budget.reset();
  EXPECT_THROW(select("budget", s.input(), no_budget), std::invalid_argument);
  EXPECT_THROW(check_runnable("budget", no_budget), std::invalid_argument);
  EXPECT_NO_THROW(check_runnable("uniform", no_budget));
  EXPECT_THROW(select("nope", s.input(), params), std::invalid_argument);
}

TEST(Analysis, SelectsEachMethodOnceAndReusesTheDefaultK) {
  const motion::Clip clip = io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/cmu_daz/09_06.bvh");
  analysis::AnalysisOptions options;
  options.methods = {"uniform", "amplitude", "chord"};
  const analysis::ClipAnalysis r = analysis::analyse_clip(clip, options);
  ASSERT_EQ(r.methods.size(), 3u);
  const std::size_t k = r.methods[1].keyframes.size();  // amplitude's own count
  EXPECT_EQ(r.methods[0].keyframes.size(), k);
  EXPECT_EQ(r.methods[2].keyframes.size(), k);
  EXPECT_EQ(r.methods[0].params["k"], k);
  EXPECT_EQ(r.methods[1].params["k"], nullptr);  // amplitude chose its own
  EXPECT_EQ(r.methods[1].params["interp"], "linear");
}

TEST(Docs, KeyframesMdListsEveryMethodWithItsParameters) {
  std::ifstream in(std::string(MOCAPKF_TEST_DATA) + "/../../docs/keyframes.md");
  ASSERT_TRUE(in) << "docs/keyframes.md";
  std::stringstream text;
  text << in.rdbuf();
  for (const MethodInfo& m : method_infos()) {
    Params p;
    if (m.k == KUse::Required) p.k = 33;
    const char* needs_k = m.k == KUse::Required ? "yes" : m.k == KUse::Optional ? "no (optional)" : "no (ignored)";
    const std::string row =
        "| `" + std::string(m.id) + "` | " + needs_k + " | `" + parameters_json(m.id, p).dump() + "` |";
    EXPECT_NE(text.str().find(row), std::string::npos) << "docs/keyframes.md lacks the row\n" << row;
  }
}
