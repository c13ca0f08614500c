// Scenario, family and suite YAML: expansion by seed and every validation message.
#include "scenarios/scenario_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace wrft::scenarios {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wrft_scen_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "road.net.xml") << "<net/>";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string ErrorOf(const std::string& path) {
    try {
      LoadScenarioFile(path);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

constexpr const char* kValid = R"(name: s1
network: road.net.xml
duration_s: 12
seed: 4
mode: closed-loop-reactive
tags: [a, b]
traffic:
  warmup_s: 5
  flows:
    - {from: e0, to: e1, vehicles_per_hour: 900}
ego:
  route: [e0, e1]
  start: {lane: 1, position_m: 10, speed_mps: 8}
)";

TEST_F(ScenarioFiles, LoadsEveryField) {
  const ScenarioSpec s = LoadScenarioFile(Write("s.yaml", kValid));
  EXPECT_EQ(s.name, "s1");
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(s.mode, EvalMode::kClosedLoopReactive);
  EXPECT_EQ(s.tags, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(s.flows.size(), 1u);
  EXPECT_DOUBLE_EQ(s.flows[0].vehicles_per_hour, 900.0);
  EXPECT_EQ(s.ego.route_edges, (std::vector<std::string>{"e0", "e1"}));
  EXPECT_EQ(s.ego.start_lane_index, 1);
  EXPECT_DOUBLE_EQ(s.warmup_s, 5.0);
  EXPECT_TRUE(fs::path(s.network_path).is_absolute());
}

TEST_F(ScenarioFiles, SeedsAreReadExactlyAndMustBeWholeNumbers) {
  const auto seed_of = [&](const std::string& value) {
    std::string text = kValid;
    text.replace(text.find("seed: 4"), 7, "seed: " + value);
    return LoadScenarioFile(Write("seed.yaml", text)).seed;
  };
  const auto error_of = [&](const std::string& value) {
    std::string text = kValid;
    text.replace(text.find("seed: 4"), 7, "seed: " + value);
    return ErrorOf(Write("seed.yaml", text));
  };
  EXPECT_EQ(seed_of("18446744073709551000"), 18446744073709551000ull);  // above 2^53
  EXPECT_EQ(seed_of("18446744073709551615"), 18446744073709551615ull);
  EXPECT_EQ(seed_of("1e3"), 1000u);
  EXPECT_EQ(seed_of("+5"), 5u);
  for (const char* bad : {"-1", "1.5", "1e30", ".nan", "18446744073709551616"}) {
    EXPECT_THAT(error_of(bad),
                HasSubstr("seed.yaml:4: seed: must be a whole number from 0 to 18446744073709551615"))
        << bad;
  }
  EXPECT_THAT(error_of("1.2345678901234567e19"),
              HasSubstr("seed.yaml:4: seed: above 2^53 write it in plain digits"));
  EXPECT_THAT(error_of("four"), HasSubstr("seed.yaml:4: seed: expected a number, got 'four'"));
  EXPECT_THAT(error_of("0x10"), HasSubstr("seed.yaml:4: seed: expected a number, got '0x10'"));
}

TEST_F(ScenarioFiles, EgoLaneMustBeAWholeLaneIndex) {
  for (const char* bad : {"1.5", "-1", "1e30", "256"}) {
    std::string text = kValid;
    text.replace(text.find("lane: 1,"), 8, std::string("lane: ") + bad + ",");
    EXPECT_THAT(ErrorOf(Write("lane.yaml", text)),
                HasSubstr("lane.yaml:13: ego.start.lane: must be a whole number in 0 .. 255"))
        << bad;
  }
}

TEST_F(ScenarioFiles, AnEventWithoutADurationLastsToTheEnd) {
  for (const char* duration : {"", ", duration_s: ~"}) {
    const ScenarioSpec s = LoadScenarioFile(
        Write("event.yaml", std::string(kValid) +
                                "events:\n  - {type: stopped_vehicle, lane: e0_0, position_m: 40" +
                                duration + "}\n"));
    ASSERT_EQ(s.events.size(), 1u);
    EXPECT_EQ(s.events[0].duration_s, EventSpec{}.duration_s) << duration;
  }
}

TEST_F(ScenarioFiles, TypeErrorNamesFileLineAndField) {
  std::string text = kValid;
  text.replace(text.find("speed_mps: 8"), 12, "speed_mps: fast");
  const std::string why = ErrorOf(Write("bad.yaml", text));
  EXPECT_THAT(why, HasSubstr("bad.yaml:13: ego.start.speed_mps: expected a number, got 'fast'"));
}

TEST_F(ScenarioFiles, UnknownFieldListsTheValidOnes) {
  std::string text = kValid;
  text.replace(text.find("duration_s"), 10, "durration_s");
  EXPECT_THAT(ErrorOf(Write("typo.yaml", text)),
              HasSubstr("durration_s: unknown field; valid fields: duration_s, ego, events"));
}

TEST_F(ScenarioFiles, MalformedYamlAndMissingFiles) {
  EXPECT_THAT(ErrorOf(Write("broken.yaml", "name: [unclosed\n")), HasSubstr("malformed YAML"));
  std::string text = kValid;
  text.replace(text.find("road.net.xml"), 12, "gone.net.xml");
  EXPECT_THAT(ErrorOf(Write("nonet.yaml", text)), HasSubstr("network: network file '"));
  EXPECT_THAT(ErrorOf((dir_ / "absent.yaml").string()),
              HasSubstr("absent.yaml: file does not exist"));
  std::string mode = kValid;
  mode.replace(mode.find("closed-loop-reactive"), 20, "sideways");
  EXPECT_THAT(ErrorOf(Write("mode.yaml", mode)),
              HasSubstr("mode: unknown mode 'sideways'; expected open-loop"));
}

TEST_F(ScenarioFiles, FamilyExpandsDeterministicallyWithinRanges) {
  std::string base = kValid;
  std::string indented;
  for (size_t pos = 0; pos < base.size();) {
    const size_t nl = base.find('\n', pos);
    indented += "  " + base.substr(pos, nl - pos) + "\n";
    pos = nl + 1;
  }
  const std::string fam = Write("fam.yaml",
                                "family: f\ncount: 6\nseed_base: 100\nvary:\n"
                                "  traffic.flows.0.vehicles_per_hour: [500, 700]\n"
                                "  ego.start.speed_mps: [2, 3]\nbase:\n" +
                                    indented);
  const std::vector<ScenarioSpec> a = LoadFamilyFile(fam), b = LoadFamilyFile(fam);
  ASSERT_EQ(a.size(), 6u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, "f_00" + std::to_string(i));
    EXPECT_EQ(a[i].seed, 100u + i);
    EXPECT_EQ(a[i].family, "f");
    EXPECT_GE(a[i].flows[0].vehicles_per_hour, 500.0);
    EXPECT_LE(a[i].flows[0].vehicles_per_hour, 700.0);
    EXPECT_GE(a[i].ego.start_speed_mps, 2.0);
    EXPECT_LE(a[i].ego.start_speed_mps, 3.0);
    EXPECT_EQ(a[i].flows[0].vehicles_per_hour, b[i].flows[0].vehicles_per_hour);
  }
  EXPECT_NE(a[0].flows[0].vehicles_per_hour, a[1].flows[0].vehicles_per_hour);
  const std::string bad =
      Write("badfam.yaml", "family: f\nvary:\n  ego.nothing: [1, 2]\nbase:\n" + indented);
  try {
    LoadFamilyFile(bad);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vary.ego.nothing: 'nothing' is not a field of base"));
    EXPECT_THAT(e.what(), HasSubstr("badfam.yaml:3"));  // the line of that vary key
  }
  // An unknown field inside base points at its own line, not at line 1.
  const std::string unknown =
      Write("unknownfam.yaml", "family: f\ncount: 2\nbase:\n" + indented + "  colour: red\n");
  const int line = 4 + static_cast<int>(std::count(indented.begin(), indented.end(), '\n'));
  try {
    LoadFamilyFile(unknown);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknownfam.yaml:" + std::to_string(line)));
    EXPECT_THAT(e.what(), HasSubstr("colour"));
  }
}

// Training seeds never meet the benchmarks': navtrain's scenarios are disjoint from navmini's,
// hard's and navtest's (when it exists), by seed and by name.
// A folder named like a suite in the current directory does not shadow the shipped suite.
TEST_F(ScenarioFiles, OutOfRangeValuesNameTheFieldAndTheRange) {
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = kValid;
    text.replace(text.find(from), from.size(), to);
    return ErrorOf(Write("range.yaml", text));
  };
  EXPECT_THAT(with("duration_s: 12", "duration_s: 1e9"),
              HasSubstr("duration_s: must be in (0, 3600] s (an hour at most)"));
  EXPECT_THAT(with("duration_s: 12", "duration_s: 12\nplanning_period_s: 5"),
              HasSubstr("planning_period_s: must be in (0, 4] s (the plan's 4 s horizon)"));
  EXPECT_THAT(with("vehicles_per_hour: 900", "vehicles_per_hour: .inf"),
              HasSubstr("traffic.flows[0].vehicles_per_hour: must be in (0, 20000]"));
  EXPECT_THAT(with("speed_mps: 8", "speed_mps: 1e9"),
              HasSubstr("ego.start.speed_mps: must be in [0, 100] m/s"));
  EXPECT_THAT(with("warmup_s: 5", "warmup_s: .nan"), HasSubstr("traffic.warmup_s: must be in"));
}

TEST_F(ScenarioFiles, SuiteCountsAreCheckedNotReplaced) {
  std::ofstream(dir_ / "fam.yaml") << "family: fam\ncount: 3\nbase:\n  network: road.net.xml\n"
                                      "  ego: {route: [e0]}\n";
  for (const char* bad : {"-5", ".nan", "2.5", "1e6"}) {
    SCOPED_TRACE(bad);
    const std::string suite =
        Write("suite.yaml", std::string("name: s\nfamilies:\n  - {file: fam.yaml, count: ") + bad + "}\n");
    try {
      LoadSuite(suite);
      FAIL() << "no error";
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), HasSubstr("families[0].count: must be a whole number in 1 .. 100000"));
    }
  }
  EXPECT_EQ(LoadSuite(Write("ok.yaml", "name: s\nfamilies:\n  - {file: fam.yaml}\n")).scenarios.size(),
            3u);
}

// `include`: the included suites' scenarios first, in order, each keeping its own mode unless the
// including suite sets one; the limit and the size check count them; cycles, a missing file and a
// name repeated across includes are errors naming the file and the field.
TEST_F(ScenarioFiles, SuitesIncludeOtherSuites) {
  std::ofstream(dir_ / "fam.yaml") << "family: fam\ncount: 3\nbase:\n  network: road.net.xml\n"
                                      "  ego: {route: [e0]}\n";
  Write("a.yaml", "name: a\nmode: closed-loop-reactive\nfamilies:\n  - {file: fam.yaml, count: 2}\n");
  Write("b.yaml", "name: b\nfamilies:\n  - {file: fam.yaml, count: 3, first_index: 10}\n");
  const SuiteSpec ab = LoadSuite(
      Write("ab.yaml", "name: ab\ninclude: [a.yaml, b.yaml]\n"
                       "families:\n  - {file: fam.yaml, count: 1, first_index: 20}\n"));
  EXPECT_EQ(ab.name, "ab");
  std::vector<std::string> names;
  for (const ScenarioSpec& s : ab.scenarios) names.push_back(s.name);
  EXPECT_THAT(names, ::testing::ElementsAre("fam_000", "fam_001", "fam_010", "fam_011", "fam_012",
                                            "fam_020"));
  EXPECT_EQ(ab.scenarios[1].mode, EvalMode::kClosedLoopReactive);  // a's own mode
  EXPECT_EQ(ab.scenarios[2].mode, EvalMode::kClosedLoopNonReactive);
  const SuiteSpec open = LoadSuite(Write("open.yaml", "name: o\nmode: open-loop\ninclude: [a.yaml]\n"));
  ASSERT_EQ(open.scenarios.size(), 2u);
  EXPECT_EQ(open.scenarios[0].mode, EvalMode::kOpenLoop);  // the including suite's mode wins
  // A limit stops inside an included suite.
  EXPECT_EQ(LoadSuite((dir_ / "ab.yaml").string(), 3).scenarios.back().name, "fam_010");
  const auto error_of = [&](const std::string& file) -> std::string {
    try {
      LoadSuite((dir_ / file).string());
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "no error";
  };
  Write("self.yaml", "name: s\ninclude: [self.yaml]\n");
  EXPECT_THAT(error_of("self.yaml"), HasSubstr("self.yaml:2: include[0]: the suite includes itself"));
  Write("x.yaml", "name: x\ninclude: [y.yaml]\n");
  Write("y.yaml", "name: y\nfamilies:\n  - {file: fam.yaml}\ninclude: [x.yaml]\n");
  EXPECT_THAT(error_of("x.yaml"), HasSubstr("y.yaml:4: include[0]: the suite includes itself ("));
  Write("gone.yaml", "name: g\ninclude: [a.yaml, nowhere.yaml]\n");
  EXPECT_THAT(error_of("gone.yaml"), HasSubstr("include[1]: suite file"));
  EXPECT_THAT(error_of("gone.yaml"), HasSubstr("nowhere.yaml' does not exist"));
  Write("twice.yaml", "name: t\ninclude: [a.yaml, a.yaml]\n");
  EXPECT_THAT(error_of("twice.yaml"),
              HasSubstr("scenario name 'fam_000' appears twice (its included suites count too: "
                        "from "));
  Write("empty.yaml", "name: e\n");
  Write("with_empty.yaml", "name: w\ninclude: [a.yaml, empty.yaml]\n");
  EXPECT_THAT(error_of("with_empty.yaml"), HasSubstr("with_empty.yaml:2: include[1]: the suite '"));
  EXPECT_THAT(error_of("with_empty.yaml"), HasSubstr("empty.yaml' lists no scenarios"));
  // A suite included twice at every level of a deep chain is read once per file: 30 levels
  // would be 2^30 reads without that; 33 levels are refused by depth.
  for (int k = 0; k < 34; ++k) {
    Write("chain" + std::to_string(k) + ".yaml",
          k == 0 ? std::string("name: c0\nfamilies:\n  - {file: fam.yaml, count: 1}\n")
                 : "name: c" + std::to_string(k) + "\ninclude: [chain" + std::to_string(k - 1) +
                       ".yaml, chain" + std::to_string(k - 1) + ".yaml]\n");
  }
  EXPECT_THAT(error_of("chain30.yaml"), HasSubstr("scenarios with its includes"));
  EXPECT_THAT(error_of("chain33.yaml"), HasSubstr("includes nest deeper than 32 suites"));
  Write("notlist.yaml", "name: n\ninclude: a.yaml\n");
  EXPECT_THAT(error_of("notlist.yaml"), HasSubstr("include: expected a list of suite files"));
  // A bad field inside an included suite names that suite's file.
  Write("bad.yaml", "name: bad\nfamilies:\n  - {file: fam.yaml, count: -1}\n");
  Write("outer.yaml", "name: o\ninclude: [bad.yaml]\n");
  EXPECT_THAT(error_of("outer.yaml"), HasSubstr("bad.yaml:3: families[0].count"));
}

TEST(ShippedSuites, AnIncludedHugeSuiteIsRefusedUpFront) {
  const fs::path dir = fs::temp_directory_path() / ("wrft_scen_inc_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string family = ScenariosDir() + "/families/lane_follow_dense.yaml";
  std::ofstream(dir / "big.yaml") << "name: big\nfamilies:\n  - {file: " << family
                                  << ", count: 60000}\n";
  std::ofstream(dir / "both.yaml") << "name: both\ninclude: [big.yaml]\nfamilies:\n  - {file: "
                                   << family << ", count: 60000, first_index: 60000}\n";
  try {
    LoadSuite((dir / "both.yaml").string(), 5);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("both.yaml: the suite lists 120000 scenarios in all, with its "
                                    "includes; at most 100000"));
  }
  fs::remove_all(dir);
}

TEST(ShippedSuites, NamesAreNotShadowedByFolders) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wrft_suite_cwd";
  std::filesystem::create_directories(dir / "smoke");
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  EXPECT_EQ(LoadSuite("smoke").scenarios.size(), 5u);
  EXPECT_THROW(LoadSuite("./smoke"), ScenarioError);  // a path: a folder, not a suite file
  std::filesystem::current_path(before);
}

// A suite's scenarios as (family, seed): what two suites must not share.
std::set<std::pair<std::string, uint64_t>> SeedsOf(const SuiteSpec& suite) {
  std::set<std::pair<std::string, uint64_t>> seeds;
  for (const ScenarioSpec& s : suite.scenarios) seeds.insert({s.family, s.seed});
  return seeds;
}

// navtest's suite file may be missing from a checkout; the seed checks then skip it.
bool SkippedAsMissing(const std::string& suite) {
  return suite == "navtest" &&
         !std::filesystem::exists(ScenariosDir() + "/suites/navtest.yaml");
}

// The given suites followed by every probe suite (diagnostics no training or validation suite
// may meet); the tests below check against them all, so a new probe is added here once.
std::vector<std::string> AndTheProbes(std::vector<std::string> suites) {
  for (const char* probe : {"probe_stopped_ahead", "probe_stopped_ahead_speed",
                            "probe_stopped_bend"}) {
    suites.push_back(probe);
  }
  return suites;
}

TEST(ShippedSuites, TrainingSeedsAreDisjointFromEveryBenchmark) {
  // navtrain_stop: navtrain plus GRPO states of a car standing ahead (stopped_ahead_train);
  // navtrain_places: navtrain plus stopped_vehicle moved to two other bends.
  const std::map<std::string, size_t> family_count = {
      {"navtrain", 12}, {"navtrain_stop", 13}, {"navtrain_places", 14}};
  for (const auto& [training, want_families] : family_count) {
    SCOPED_TRACE(training);
    const SuiteSpec train = LoadSuite(training);
    EXPECT_GE(train.scenarios.size(), 1000u);
    const std::set<std::pair<std::string, uint64_t>> seeds = SeedsOf(train);
    std::set<std::string> families;
    for (const ScenarioSpec& s : train.scenarios) families.insert(s.family);
    EXPECT_EQ(families.size(), want_families);  // every family
    EXPECT_EQ(seeds.size(), train.scenarios.size());
    for (const std::string& bench : AndTheProbes({"navmini", "hard", "smoke", "navtest"})) {
      if (SkippedAsMissing(bench)) continue;
      for (const ScenarioSpec& s : LoadSuite(bench).scenarios) {
        EXPECT_EQ(seeds.count({s.family, s.seed}), 0u) << bench << " " << s.name;
        // The probe's families are not training families (their seeds differ as well).
        if (bench.rfind("probe_", 0) == 0) {
          EXPECT_EQ(families.count(s.family), 0u);
        }
      }
    }
  }
}

// navtrain_dagger_stop (a DAgger round on the standing car) draws only training scenarios: each of
// its scenarios is one of navtrain_stop's.
TEST(ShippedSuites, StandingCarDaggerSuiteIsPartOfTheTrainingSuites) {
  const std::set<std::pair<std::string, uint64_t>> train = SeedsOf(LoadSuite("navtrain_stop"));
  const SuiteSpec dagger = LoadSuite("navtrain_dagger_stop");
  EXPECT_EQ(dagger.scenarios.size(), 270u);
  for (const ScenarioSpec& s : dagger.scenarios)
    EXPECT_EQ(train.count({s.family, s.seed}), 1u) << s.name;
}

// navtrain_speed_stop (a DAgger round on the standing car met at speed) draws training instances
// that no other suite draws: its seeds meet no benchmark, probe or other training suite.
TEST(ShippedSuites, SpeedStopDaggerSuiteMeetsNoOtherSuite) {
  const SuiteSpec dagger = LoadSuite("navtrain_speed_stop");
  EXPECT_EQ(dagger.scenarios.size(), 270u);
  const std::set<std::pair<std::string, uint64_t>> seeds = SeedsOf(dagger);
  EXPECT_EQ(seeds.size(), 270u);
  for (const std::string& other :
       AndTheProbes({"navtrain", "navtrain_dagger", "navtrain_stop", "navval", "navval_large",
                     "navmini", "hard", "smoke", "navtest"})) {
    if (SkippedAsMissing(other)) continue;
    for (const ScenarioSpec& s : LoadSuite(other).scenarios)
      EXPECT_EQ(seeds.count({s.family, s.seed}), 0u) << other << " " << s.name;
  }
}

// navtrain_mix (GRPO states weighted towards stopping) is navtrain plus navtrain_speed_stop,
// scenario for scenario, so it inherits their disjointness from every benchmark and probe.
TEST(ShippedSuites, StoppingMixIsNavtrainAndTheSpeedStopSuite) {
  const SuiteSpec mix = LoadSuite("navtrain_mix");
  const std::set<std::pair<std::string, uint64_t>> navtrain = SeedsOf(LoadSuite("navtrain"));
  const std::set<std::pair<std::string, uint64_t>> speed_stop =
      SeedsOf(LoadSuite("navtrain_speed_stop"));
  std::set<std::pair<std::string, uint64_t>> both = navtrain;
  both.insert(speed_stop.begin(), speed_stop.end());
  EXPECT_EQ(mix.scenarios.size(), navtrain.size() + speed_stop.size());
  EXPECT_EQ(SeedsOf(mix), both);
  std::set<std::string> names;
  for (const ScenarioSpec& s : mix.scenarios) names.insert(s.name);
  EXPECT_EQ(names.size(), mix.scenarios.size());  // the two stopped_vehicle ranges do not collide
  // In order too (GRPO draws its episodes from the suite's order): navtrain's, then the others.
  std::vector<ScenarioSpec> in_order = LoadSuite("navtrain").scenarios;
  for (ScenarioSpec& s : LoadSuite("navtrain_speed_stop").scenarios) in_order.push_back(s);
  ASSERT_EQ(in_order.size(), mix.scenarios.size());
  for (size_t i = 0; i < in_order.size(); ++i) {
    EXPECT_EQ(mix.scenarios[i].name, in_order[i].name) << i;
    EXPECT_EQ(mix.scenarios[i].seed, in_order[i].seed) << i;
  }
}

// navtrain_places (stage BB's GRPO states) is navtrain, navtrain_speed_stop's stop_and_go and the
// two moved stopped_vehicle families; the moved cars stand in neither of the probe's untrained
// bends (stopped_bend_mirror, stopped_bend_period), whose cars stand 400-510 m and 633-743 m along
// the same lane.
TEST(ShippedSuites, PlacesSuiteIsNavtrainPlusTheMovedCars) {
  const SuiteSpec places = LoadSuite("navtrain_places");
  const std::set<std::pair<std::string, uint64_t>> navtrain = SeedsOf(LoadSuite("navtrain"));
  std::map<std::string, size_t> added;  // family -> scenarios beyond navtrain
  for (const ScenarioSpec& s : places.scenarios) {
    if (navtrain.count({s.family, s.seed}) == 0) ++added[s.family];
  }
  EXPECT_EQ(places.scenarios.size(), navtrain.size() + 270u);
  EXPECT_EQ(SeedsOf(places).size(), places.scenarios.size());
  EXPECT_EQ(added, (std::map<std::string, size_t>{{"stop_and_go", 90},
                                                  {"stopped_vehicle_left_bend", 90},
                                                  {"stopped_vehicle_right_bend_ahead", 90}}));
  for (const ScenarioSpec& s : places.scenarios) {
    if (s.family.rfind("stopped_vehicle_", 0) != 0) continue;
    ASSERT_EQ(s.events.size(), 1u) << s.name;
    const double car_m = s.events[0].position_m;
    EXPECT_TRUE(car_m < 400.0 || (car_m > 510.0 && car_m < 633.0)) << s.name << " " << car_m;
    const double gap_m = car_m - s.ego.start_position_m;
    EXPECT_GE(gap_m, 90.0) << s.name;
    EXPECT_LE(gap_m, 200.0) << s.name;
  }
}

// navtrain_moved_cars (stage BC's imitation data) is navtrain_places's two moved stopped_vehicle
// families, scenario for scenario, so it inherits their disjointness from every other suite.
TEST(ShippedSuites, MovedCarsSuiteIsThePlacesSuitesMovedCars) {
  const SuiteSpec moved = LoadSuite("navtrain_moved_cars");
  std::set<std::pair<std::string, uint64_t>> want;
  for (const auto& key : SeedsOf(LoadSuite("navtrain_places"))) {
    if (key.first == "stopped_vehicle_left_bend" || key.first == "stopped_vehicle_right_bend_ahead")
      want.insert(key);
  }
  EXPECT_EQ(moved.scenarios.size(), 180u);
  EXPECT_EQ(SeedsOf(moved), want);
}

// navtrain_mix_noturns (stage X2's GRPO states) holds the scenarios of navtrain_mix without
// ramp_merge and unprotected_left (as a set), so it too meets no benchmark, probe or validation
// scenario.
TEST(ShippedSuites, MixWithoutTurnsIsTheMixLessTwoFamilies) {
  std::set<std::pair<std::string, uint64_t>> want;
  for (const auto& key : SeedsOf(LoadSuite("navtrain_mix"))) {
    if (key.first != "ramp_merge" && key.first != "unprotected_left") want.insert(key);
  }
  const SuiteSpec noturns = LoadSuite("navtrain_mix_noturns");
  EXPECT_EQ(noturns.scenarios.size(), 1170u);
  EXPECT_EQ(SeedsOf(noturns), want);
}

// navval, navval_large and navval2 (choosing among training runs and inference settings) share
// no seed with each other, the training suites or any benchmark.
TEST(ShippedSuites, ValidationSeedsMeetNoOtherSuite) {
  std::map<std::string, std::set<std::pair<std::string, uint64_t>>> val;  // by validation suite
  for (const auto& [suite, per_family] :
       {std::pair{"navval", 9u}, std::pair{"navval_large", 30u}, std::pair{"navval2", 30u}}) {
    std::set<std::string> families;
    for (const ScenarioSpec& s : LoadSuite(suite).scenarios) {
      val[suite].insert({s.family, s.seed});
      families.insert(s.family);
    }
    EXPECT_EQ(val[suite].size(), 12u * per_family) << suite;
    EXPECT_EQ(families.size(), 12u) << suite;
  }
  for (const auto& key : val["navval_large"])
    EXPECT_EQ(val["navval"].count(key), 0u) << key.first << " " << key.second;
  for (const auto& key : val["navval2"]) {
    EXPECT_EQ(val["navval"].count(key), 0u) << key.first << " " << key.second;
    EXPECT_EQ(val["navval_large"].count(key), 0u) << key.first << " " << key.second;
  }
  for (const std::string& other :
       AndTheProbes({"navtrain", "navtrain_dagger", "navtrain_stop", "navtrain_dagger_stop",
                     "navtrain_speed_stop", "navmini", "hard", "smoke", "navtest"})) {
    for (const ScenarioSpec& s : LoadSuite(other).scenarios) {
      for (const auto& [suite, keys] : val)
        EXPECT_EQ(keys.count({s.family, s.seed}), 0u)
            << suite << " meets " << other << " " << s.name;
    }
  }
}

// --limit builds only the first N scenarios, every entry still checked; a suite of more than
// 100,000 scenarios in all is refused before any is built (building 200,000 would take minutes).
TEST(ShippedSuites, ALimitBuildsOnlyItsScenariosAndAHugeSuiteIsRefusedUpFront) {
  const SuiteSpec all = LoadSuite("navmini"), first = LoadSuite("navmini", 12);
  ASSERT_EQ(first.scenarios.size(), 12u);
  for (size_t i = 0; i < first.scenarios.size(); ++i) {
    EXPECT_EQ(first.scenarios[i].name, all.scenarios[i].name);
    EXPECT_EQ(first.scenarios[i].seed, all.scenarios[i].seed);
    EXPECT_EQ(first.scenarios[i].tags, all.scenarios[i].tags);
  }
  const fs::path dir = fs::temp_directory_path() / ("wrft_scen_limit_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string family = ScenariosDir() + "/families/lane_follow_dense.yaml";
  std::ofstream(dir / "huge.suite.yaml")
      << "name: huge\nfamilies:\n  - {file: " << family << ", count: 100000}\n"
      << "  - {file: " << family << ", count: 100000, first_index: 100000}\n";
  try {
    LoadSuite((dir / "huge.suite.yaml").string(), 5);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("huge.suite.yaml: the suite lists 200000 scenarios in all; "
                                    "at most 100000"));
  }
  // A broken later entry is an error even when the limit stops before it.
  std::ofstream(dir / "broken.suite.yaml")
      << "name: broken\nfamilies:\n  - {file: " << family << ", count: 2}\n"
      << "  - {file: nowhere.yaml, count: 2}\n";
  try {
    LoadSuite((dir / "broken.suite.yaml").string(), 1);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("families[1].file"));
  }
  fs::remove_all(dir);
}

TEST(ShippedSuites, FindScenarioInSuiteNamesTheSuiteWhenTheNameIsAbsent) {
  const ScenarioSpec s = FindScenarioInSuite("navval", "rural_curves_3000");
  EXPECT_EQ(s.name, "rural_curves_3000");
  EXPECT_EQ(s.family, "rural_curves");
  EXPECT_THAT([] { FindScenarioInSuite("navmini", "rural_curves_3000"); },
              ::testing::ThrowsMessage<ScenarioError>(
                  HasSubstr("no scenario 'rural_curves_3000' in suite 'navmini' (see: wrft "
                            "scenarios list --suite navmini)")));
}

TEST(ShippedSuites, LoadWithTheirSizes) {
  EXPECT_EQ(LoadSuite("smoke").scenarios.size(), 5u);
  EXPECT_EQ(LoadSuite("navmini").scenarios.size(), 100u);
  EXPECT_EQ(LoadSuite("hard").scenarios.size(), 100u);
  EXPECT_EQ(LoadSuite("navtest").scenarios.size(), 600u);
  EXPECT_EQ(LoadSuite("probe_stopped_bend").scenarios.size(), 48u);
  try {
    LoadSuite("nosuch");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown suite 'nosuch'; shipped suites:"));
  }
}

}  // namespace
}  // namespace wrft::scenarios
