// The one metrics → JSON mapping (eval/metrics_json.hpp): its keys, one unit each, and null for
// what is not known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "eval/metrics_json.hpp"

using namespace mocapkf;

namespace {

eval::Metrics known_unit() {
  eval::Metrics m;
  m.frames = 200;
  m.k = 10;
  m.ratio_pct = 5;
  m.paper_error = 4;
  m.paper_rmse = 2;
  m.pos_mean = 1.4;  // file units of a 70-unit skeleton: 2 % of its height
  m.pos_max = 3.5;
  m.pos_p99 = 2.8;
  m.pos_mean_pct = 2;
  m.pos_max_pct = 5;
  m.pos_p99_pct = 4;
  m.pos_mean_cm = 0.5;
  m.pos_max_cm = 1.25;
  m.pos_p99_cm = 1;
  m.frames_within_1cm = 190;
  return m;
}

}  // namespace

TEST(MetricsJson, EveryKeyOnceWithItsUnit) {
  const nlohmann::json j = eval::metrics_json(known_unit());
  std::set<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{"k", "ratio_pct", "paper_error", "paper_rmse", "pos_mean", "pos_max",
                                         "pos_p99", "pos_mean_cm", "pos_max_cm", "pos_p99_cm", "pos_mean_units",
                                         "pos_max_units", "pos_p99_units", "frames_within_1cm"}));
  EXPECT_EQ(j["k"], 10);
  EXPECT_EQ(j["ratio_pct"], 5.0);
  EXPECT_EQ(j["paper_error"], 4.0);
  EXPECT_EQ(j["paper_rmse"], 2.0);
  EXPECT_EQ(j["pos_mean"], 2.0);  // % of height, not file units
  EXPECT_EQ(j["pos_max"], 5.0);
  EXPECT_EQ(j["pos_p99"], 4.0);
  EXPECT_EQ(j["pos_mean_cm"], 0.5);
  EXPECT_EQ(j["pos_max_cm"], 1.25);
  EXPECT_EQ(j["pos_p99_cm"], 1.0);
  EXPECT_EQ(j["pos_mean_units"], 1.4);
  EXPECT_EQ(j["pos_max_units"], 3.5);
  EXPECT_EQ(j["pos_p99_units"], 2.8);
  EXPECT_EQ(j["frames_within_1cm"], 190);
}

TEST(MetricsJson, AnUnknownUnitAndNonFiniteValuesAreNull) {
  eval::Metrics m = known_unit();
  m.pos_mean_cm = m.pos_max_cm = m.pos_p99_cm = std::nan("");  // what eval::measure leaves unknown
  m.frames_within_1cm.reset();
  m.paper_error = std::numeric_limits<double>::infinity();
  const nlohmann::json j = eval::metrics_json(m);
  EXPECT_TRUE(j["pos_mean_cm"].is_null());
  EXPECT_TRUE(j["pos_max_cm"].is_null());
  EXPECT_TRUE(j["pos_p99_cm"].is_null());
  EXPECT_TRUE(j["frames_within_1cm"].is_null());
  EXPECT_TRUE(j["paper_error"].is_null());
  EXPECT_EQ(j["pos_mean"], 2.0);
}

TEST(MetricsJson, AnIndexRowWithoutAColumnIsNullThere) {
  eval::Metrics m;  // as db::MethodStats reads a row written before pos_p99 existed: NULL is NaN
  m.k = 3;
  m.ratio_pct = 1.5;
  m.pos_mean_pct = 0.25;
  m.pos_p99 = m.pos_p99_pct = m.paper_rmse = std::nan("");
  const nlohmann::json j = eval::metrics_json(m);
  EXPECT_EQ(j["k"], 3);
  EXPECT_EQ(j["pos_mean"], 0.25);
  EXPECT_TRUE(j["pos_p99"].is_null());
  EXPECT_TRUE(j["pos_p99_units"].is_null());
  EXPECT_TRUE(j["paper_rmse"].is_null());
}

TEST(MetricsJson, KnownIsSetForFiniteValuesOnly) {
  EXPECT_EQ(eval::known(2.5), 2.5);
  EXPECT_EQ(eval::known(0.0), 0.0);
  EXPECT_FALSE(eval::known(std::nan("")).has_value());
  EXPECT_FALSE(eval::known(-std::numeric_limits<double>::infinity()).has_value());
}

// The field table (eval::Metrics::fields): one line per member, each column and JSON key once,
// and its unit agreeing with what the key's name says.
TEST(MetricsFields, EachColumnAndKeyOnceAndEachUnitAsItsNameSays) {
  eval::Metrics m = known_unit();
  std::set<std::string> members, columns, keys;
  int listed = 0;
  eval::Metrics::fields(m, [&](auto field) {
    ++listed;
    members.insert(std::string(field.member));
    if (!field.column.empty()) {
      EXPECT_TRUE(columns.insert(std::string(field.column)).second) << field.column;
    }
    if (!field.json.empty()) {
      EXPECT_TRUE(keys.insert(std::string(field.json)).second) << field.json;
    }
    const std::string key(field.json);
    const auto ends_with = [&](const std::string& tail) {
      return key.size() >= tail.size() && key.compare(key.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (ends_with("_cm")) {
      EXPECT_EQ(field.unit, eval::MetricUnit::Centimetres) << key;
    }
    if (ends_with("_units")) {
      EXPECT_EQ(field.unit, eval::MetricUnit::FileUnits) << key;
    }
    if (key == "pos_mean" || key == "pos_max" || key == "pos_p99") {
      EXPECT_EQ(field.unit, eval::MetricUnit::PercentOfHeight) << key;
    }
  });
  EXPECT_EQ(listed, 15);
  EXPECT_EQ(members.size(), 15u);
  // Every JSON key metrics_json writes comes from the table, and no other.
  std::set<std::string> written;
  const nlohmann::json j = eval::metrics_json(m);
  for (const auto& [key, value] : j.items()) written.insert(key);
  EXPECT_EQ(written, keys);
  // The table reaches the members: a value set through it is the member's.
  eval::Metrics::fields(m, [](auto field) {
    if (field.member == "pos_max_cm") field.value = 7.5;
  });
  EXPECT_EQ(m.pos_max_cm, 7.5);
}
