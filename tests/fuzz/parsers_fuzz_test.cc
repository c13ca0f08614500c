// Deterministic mutation fuzzing of every input parser (docs/hostile-input.md): the shipped
// fixtures are the seed corpus; each target runs the corpus and then a fixed-seed run of
// mutations (bit flips, byte edits, spliced ranges, hostile tokens such as 1e308, 1e400, .nan,
// -5, deep nesting). Every input must end in success or in the project's own error type naming the
// file, within a per-input time limit; a crash fails the whole test binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "render/rig.h"
#include "scenarios/scenario_loader.h"
#include "scoring/scene_json.h"

namespace wrft {
namespace {

namespace fs = std::filesystem;

// Mutations per target: WRFT_FUZZ_MUTATIONS overrides (CI uses the default).
int Mutations() {
  const char* env = std::getenv("WRFT_FUZZ_MUTATIONS");
  return env ? std::max(1, std::atoi(env)) : 10000;
}

constexpr double kPerInputLimitS = 5.0;  // a hang guard, far above any real parse

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* const kTokens[] = {"1e308", "-1.797e308", "1e400", "nan", ".nan", ".inf", "-.inf",
                               "-5", "0", "-0", "1e-320", "null", "~", "[]", "{}", "\"\"", ":",
                               ",", "\n", "- ", "[[[[[[[[", "]]]]", "}}}", "99999999999999999999",
                               "\"\\u0000\"", "&a", "*a", "!!binary", "'", "#", "\t"};

std::string Mutate(const std::string& seed, std::mt19937_64& rng) {
  std::string s = seed;
  const int ops = 1 + static_cast<int>(rng() % 4);
  for (int o = 0; o < ops; ++o) {
    const size_t n = s.size();
    const size_t at = n ? rng() % n : 0;
    switch (rng() % 6) {
      case 0:  // flip a bit
        if (n) s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;
      case 1:  // a random byte
        if (n) s[at] = static_cast<char>(rng() % 256);
        break;
      case 2:  // delete a range
        if (n) s.erase(at, 1 + rng() % std::min<size_t>(n - at, 32));
        break;
      case 3: {  // duplicate a range elsewhere
        if (!n) break;
        const size_t len = 1 + rng() % std::min<size_t>(n - at, 64);
        s.insert(rng() % (s.size() + 1), s.substr(at, len));
        break;
      }
      case 4:  // insert a hostile token
        s.insert(n ? at : 0, kTokens[rng() % std::size(kTokens)]);
        break;
      default: {  // replace a number with a hostile token
        const size_t d = s.find_first_of("0123456789", at);
        if (d == std::string::npos) break;
        const size_t e = s.find_first_not_of("0123456789.e-", d);
        s.replace(d, (e == std::string::npos ? s.size() : e) - d,
                  kTokens[rng() % std::size(kTokens)]);
      }
    }
  }
  return s;
}

// Runs the corpus and `Mutations()` mutants through `parse`; `parse` throws only its own error
// type (checked by `is_clear`) or succeeds.
struct Outcome {
  int ok = 0, errors = 0;
};

Outcome Fuzz(const std::string& name, const std::vector<std::string>& corpus, uint64_t seed,
             const std::function<void(const std::string&)>& parse,
             const std::function<bool(const std::exception&)>& is_clear) {
  std::mt19937_64 rng(seed);
  Outcome out;
  const int total = static_cast<int>(corpus.size()) + Mutations();
  for (int i = 0; i < total; ++i) {
    const std::string input = i < static_cast<int>(corpus.size())
                                  ? corpus[i]
                                  : Mutate(corpus[rng() % corpus.size()], rng);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      parse(input);
      ++out.ok;
    } catch (const std::exception& e) {
      ++out.errors;
      if (!is_clear(e)) {
        ADD_FAILURE() << name << " input " << i << ": unclear error: " << e.what()
                      << "\n--- input ---\n"
                      << input.substr(0, 400);
        return out;
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > kPerInputLimitS) {
      ADD_FAILURE() << name << " input " << i << " took " << s << " s\n" << input.substr(0, 400);
      return out;
    }
  }
  std::cerr << name << ": " << total << " inputs, " << out.ok << " accepted, " << out.errors
            << " rejected with a clear error\n";
  return out;
}

template <typename E>
std::function<bool(const std::exception&)> ClearErrorNaming(const std::string& file) {
  return [file](const std::exception& e) {
    return dynamic_cast<const E*>(&e) != nullptr &&
           std::string(e.what()).find(file) != std::string::npos;
  };
}

class ParsersFuzz : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wrft_fuzz_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes `text` to a file of this test's folder and returns its path.
  std::string Put(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

const fs::path kFixtures = WRFT_SOURCE_DIR "/tests/fixtures/scoring";
const fs::path kScenarios = WRFT_SOURCE_DIR "/scenarios";

TEST_F(ParsersFuzz, SceneJson) {
  const std::vector<std::string> corpus = {ReadFile(kFixtures / "two_lane_parked_car.scene.json"),
                                           ReadFile(kFixtures / "two_lane_parked_car_previous.scene.json")};
  const Outcome o = Fuzz(
      "scene json", corpus, 11,
      [](const std::string& text) { scoring::ParseSceneJson(text, "fuzz.scene.json"); },
      ClearErrorNaming<scoring::SceneFormatError>("fuzz.scene.json"));
  EXPECT_GT(o.ok, 0);
  EXPECT_GT(o.errors, 0);
}

TEST_F(ParsersFuzz, PlanJson) {
  std::vector<std::string> corpus = {ReadFile(kFixtures / "straight_10mps.plan.json")};
  std::istringstream lines(ReadFile(kFixtures / "batch.plans.jsonl"));
  for (std::string l; std::getline(lines, l);) corpus.push_back(l);
  const Outcome o = Fuzz(
      "plan json", corpus, 12,
      [](const std::string& text) { scoring::ParseTrajectoryJson(text, "fuzz.plan.json"); },
      ClearErrorNaming<scoring::SceneFormatError>("fuzz.plan.json"));
  EXPECT_GT(o.ok, 0);
  EXPECT_GT(o.errors, 0);
}

TEST_F(ParsersFuzz, ScenarioAndFamilyYaml) {
  // The family files with their network made absolute, so a mutant's file can live here.
  std::vector<std::string> corpus;
  for (const char* family : {"cut_in", "red_light", "pedestrian_crossing", "stopped_vehicle"}) {
    std::string text = ReadFile(kScenarios / "families" / (std::string(family) + ".yaml"));
    const size_t at = text.find("../nets/");
    if (at != std::string::npos) text.replace(at, 3, (kScenarios / "").string());
    corpus.push_back(text);
  }
  const std::string path = (dir_ / "fuzz_family.yaml").string();
  const Outcome o = Fuzz(
      "family yaml", corpus, 13,
      [&](const std::string& text) {
        Put("fuzz_family.yaml", text);
        scenarios::LoadFamilyFile(path, 2);
      },
      ClearErrorNaming<scenarios::ScenarioError>("fuzz_family.yaml"));
  EXPECT_GT(o.ok, 0);
  EXPECT_GT(o.errors, 0);
}

TEST_F(ParsersFuzz, SuiteYaml) {
  const std::string fam = (kScenarios / "families" / "cut_in.yaml").string();
  const std::vector<std::string> corpus = {
      "name: s\nfamilies:\n  - {file: " + fam + ", count: 2, first_index: 5, tags: [x]}\n",
      "name: s\nmode: closed-loop-reactive\nfamilies:\n  - {file: " + fam + "}\n"};
  const std::string path = (dir_ / "fuzz_suite.yaml").string();
  const Outcome o = Fuzz(
      "suite yaml", corpus, 14,
      [&](const std::string& text) {
        Put("fuzz_suite.yaml", text);
        scenarios::LoadSuite(path);
      },
      ClearErrorNaming<scenarios::ScenarioError>("fuzz_suite.yaml"));
  EXPECT_GT(o.ok, 0);
  EXPECT_GT(o.errors, 0);
}

TEST_F(ParsersFuzz, RigYaml) {
  std::vector<std::string> corpus;
  for (const char* rig : {"navsim", "nuscenes", "bev"})
    corpus.push_back(ReadFile(fs::path(WRFT_SOURCE_DIR) / "render/rigs" / (std::string(rig) + ".yaml")));
  const std::string path = (dir_ / "fuzz_rig.yaml").string();
  const Outcome o = Fuzz(
      "rig yaml", corpus, 15,
      [&](const std::string& text) {
        Put("fuzz_rig.yaml", text);
        render::LoadRig(path);
      },
      ClearErrorNaming<render::RigError>("fuzz_rig.yaml"));
  EXPECT_GT(o.ok, 0);
  EXPECT_GT(o.errors, 0);
}

}  // namespace
}  // namespace wrft
