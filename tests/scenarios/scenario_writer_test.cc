// ScenarioToYaml is the loader's inverse: what `wrft scenarios show` prints loads back into the
// same scenario, bit for bit, for every shipped suite and for awkward hand-made names.
#include "scenarios/scenario_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>
#include <string>

#include "scenarios/scenario_loader.h"

namespace wrft::scenarios {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Doubles compared bit for bit (-0.0 is not 0.0 here).
void ExpectSameBits(double a, double b) {
  uint64_t bits_a = 0, bits_b = 0;
  std::memcpy(&bits_a, &a, sizeof a);
  std::memcpy(&bits_b, &b, sizeof b);
  EXPECT_EQ(bits_a, bits_b) << a << " against " << b;
}

// Every field but where it came from.
void ExpectSameScenario(const ScenarioSpec& a, const ScenarioSpec& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.network_path, b.network_path);
  EXPECT_EQ(a.route_files, b.route_files);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.seed, b.seed);
  ExpectSameBits(a.duration_s, b.duration_s);
  ExpectSameBits(a.planning_period_s, b.planning_period_s);
  EXPECT_EQ(a.tags, b.tags);
  ExpectSameBits(a.warmup_s, b.warmup_s);
  ASSERT_EQ(a.flows.size(), b.flows.size());
  for (size_t i = 0; i < a.flows.size(); ++i) {
    EXPECT_EQ(a.flows[i].from_edge, b.flows[i].from_edge);
    EXPECT_EQ(a.flows[i].to_edge, b.flows[i].to_edge);
    ExpectSameBits(a.flows[i].vehicles_per_hour, b.flows[i].vehicles_per_hour);
    ExpectSameBits(a.flows[i].begin_s, b.flows[i].begin_s);
    ExpectSameBits(a.flows[i].end_s, b.flows[i].end_s);
    EXPECT_EQ(a.flows[i].vehicle_type, b.flows[i].vehicle_type);
    EXPECT_EQ(a.flows[i].depart_lane, b.flows[i].depart_lane);
    EXPECT_EQ(a.flows[i].depart_speed, b.flows[i].depart_speed);
  }
  ASSERT_EQ(a.pedestrian_flows.size(), b.pedestrian_flows.size());
  for (size_t i = 0; i < a.pedestrian_flows.size(); ++i) {
    EXPECT_EQ(a.pedestrian_flows[i].from_edge, b.pedestrian_flows[i].from_edge);
    EXPECT_EQ(a.pedestrian_flows[i].to_edge, b.pedestrian_flows[i].to_edge);
    ExpectSameBits(a.pedestrian_flows[i].persons_per_hour, b.pedestrian_flows[i].persons_per_hour);
    ExpectSameBits(a.pedestrian_flows[i].begin_s, b.pedestrian_flows[i].begin_s);
    ExpectSameBits(a.pedestrian_flows[i].end_s, b.pedestrian_flows[i].end_s);
  }
  EXPECT_EQ(a.ego.route_edges, b.ego.route_edges);
  EXPECT_EQ(a.ego.start_lane_index, b.ego.start_lane_index);
  ExpectSameBits(a.ego.start_position_m, b.ego.start_position_m);
  ExpectSameBits(a.ego.start_speed_mps, b.ego.start_speed_mps);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].type, b.events[i].type);
    ExpectSameBits(a.events[i].time_s, b.events[i].time_s);
    EXPECT_EQ(a.events[i].lane, b.events[i].lane);
    ExpectSameBits(a.events[i].position_m, b.events[i].position_m);
    ExpectSameBits(a.events[i].duration_s, b.events[i].duration_s);
    EXPECT_EQ(a.events[i].tls, b.events[i].tls);
    EXPECT_EQ(a.events[i].from_edge, b.events[i].from_edge);
    EXPECT_EQ(a.events[i].to_edge, b.events[i].to_edge);
  }
}

class ScenarioYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wrft_scen_yaml_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ScenarioSpec RoundTrip(const ScenarioSpec& s) {
    const fs::path path = dir_ / "shown.yaml";
    std::ofstream(path) << ScenarioToYaml(s);
    return LoadScenarioFile(path.string());
  }
  fs::path dir_;
};

TEST_F(ScenarioYaml, EveryShippedBenchmarkScenarioLoadsBackUnchanged) {
  size_t checked = 0;
  for (const char* suite : {"smoke", "navmini", "hard", "navtest"}) {
    for (const ScenarioSpec& s : LoadSuite(suite).scenarios) {
      ExpectSameScenario(s, RoundTrip(s));
      ++checked;
    }
  }
  EXPECT_GT(checked, 300u);
}

TEST_F(ScenarioYaml, AwkwardNamesNumbersAndEveryOptionalFieldSurvive) {
  std::ofstream(dir_ / "net #1 [a].net.xml") << "<net/>";
  std::ofstream(dir_ / "extra.rou.xml") << "<routes/>";
  ScenarioSpec s;
  s.name = " odd: name # with a comment sign, 'quotes' \"and\"\na newline ";
  s.network_path = (dir_ / "net #1 [a].net.xml").string();
  s.route_files = {(dir_ / "extra.rou.xml").string()};
  s.mode = EvalMode::kOpenLoop;
  s.seed = 18446744073709551000ull;  // above 2^53: a double would round it
  s.duration_s = 0.1 + 0.2;          // 0.30000000000000004
  s.planning_period_s = 1.0 / 3.0;
  s.tags = {"yes", "null", "1e3", "-", "", "~", "ü"};
  s.warmup_s = 12.5;
  FlowSpec f;
  f.from_edge = "-123#0";
  f.to_edge = ":J1_0";
  f.vehicles_per_hour = 329.14712345678;
  f.begin_s = 1e-7;
  f.end_s = std::numeric_limits<double>::infinity();  // an endless flow
  f.vehicle_type = "bicycle";
  f.depart_lane = "random";
  f.depart_speed = "0";
  s.flows = {f};
  PedestrianFlowSpec p;
  p.from_edge = "true";
  p.to_edge = "~";
  p.persons_per_hour = 42.0;
  p.begin_s = 5e-324;  // the smallest subnormal
  p.end_s = 5e20;
  s.pedestrian_flows = {p};
  s.ego.route_edges = {"-123#0", "456", "[x]"};
  s.ego.start_lane_index = 2;
  s.ego.start_position_m = 16.888;
  s.ego.start_speed_mps = -0.0;
  EventSpec red;
  red.type = "red_light";
  red.time_s = 2.25;
  red.duration_s = 4.0;
  red.tls = "cluster_1_2";
  EventSpec walk;
  walk.type = "pedestrian_crossing";
  walk.from_edge = "w0";
  walk.to_edge = "w1";
  EventSpec stop;  // lasts to the end: the loader's default, which it does not take as a value
  stop.type = "stopped_vehicle";
  stop.lane = "east_0";
  stop.position_m = 212.34567890123;
  s.events = {red, walk, stop};
  ExpectSameScenario(s, RoundTrip(s));
}

TEST_F(ScenarioYaml, SaysWhereAFamilyInstanceCameFrom) {
  const ScenarioSpec s = LoadSuite("navmini").scenarios.front();
  ASSERT_FALSE(s.family.empty());
  EXPECT_THAT(ScenarioToYaml(s), HasSubstr("# " + s.name + ": instance " +
                                           std::to_string(s.family_index) + " of family " +
                                           s.family));
}

}  // namespace
}  // namespace wrft::scenarios
