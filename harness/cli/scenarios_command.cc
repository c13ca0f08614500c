// Scenario listing, checking and printing.
#include "harness/cli/scenarios_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/sim/world.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scenario_writer.h"

namespace wrft::harness {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> ShippedSuites() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(scenarios::ScenariosDir()) / "suites")) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

}  // namespace

int RunScenariosList(const std::string& suite, std::ostream& out) {
  // Columns as wide as their longest entry (plus two spaces), so long names stay aligned.
  if (suite.empty()) {
    std::vector<std::pair<std::string, size_t>> rows;
    size_t w = 0;
    for (const std::string& name : ShippedSuites()) {
      rows.push_back({name, scenarios::LoadSuite(name).scenarios.size()});
      w = std::max(w, name.size());
    }
    for (const auto& [name, n] : rows)
      out << std::left << std::setw(static_cast<int>(w + 2)) << name << n << " scenarios\n";
    return 0;
  }
  const scenarios::SuiteSpec s = scenarios::LoadSuite(suite);
  size_t wn = 0, wf = 0;
  for (const scenarios::ScenarioSpec& sc : s.scenarios) {
    wn = std::max(wn, sc.name.size());
    wf = std::max(wf, sc.family.size());
  }
  for (const scenarios::ScenarioSpec& sc : s.scenarios) {
    out << std::left << std::setw(static_cast<int>(wn + 2)) << sc.name
        << std::setw(static_cast<int>(wf + 2)) << sc.family << Join(sc.tags) << "\n";
  }
  return 0;
}

int RunScenariosCheck(const std::string& suite, double run_s, std::ostream& out) {
  const std::vector<std::string> suites =
      suite.empty() ? ShippedSuites() : std::vector<std::string>{suite};
  int problems = 0, checked = 0, repeated = 0;
  // A scenario several suites hold (navtrain's are all in navtrain_stop) is run once.
  std::set<std::string> ran;
  for (const std::string& name : suites) {
    scenarios::SuiteSpec s;
    try {
      s = scenarios::LoadSuite(name);
    } catch (const std::exception& e) {
      out << "FAIL  " << e.what() << "\n";
      ++problems;
      continue;
    }
    for (const scenarios::ScenarioSpec& sc : s.scenarios) {
      ++checked;
      if (run_s <= 0.0) continue;
      if (!ran.insert(sc.source + "|" + sc.name + "|" + std::to_string(sc.seed)).second) {
        ++repeated;
        continue;
      }
      try {
        std::unique_ptr<World> world = World::Open(sc, sc.seed);
        const int steps = static_cast<int>(std::lround(run_s / 0.1));
        for (int i = 0; i < steps; ++i) world->Step();
      } catch (const std::exception& e) {
        out << "FAIL  " << name << "/" << sc.name << ": " << e.what() << "\n";
        ++problems;
      }
    }
  }
  out << checked << " scenarios checked" << (run_s > 0.0 ? " and run" : "") << ", " << problems
      << " problems";
  if (repeated > 0) out << " (" << repeated << " held by an earlier suite too, run once)";
  out << "\n";
  return problems;
}

int RunScenariosRank(const std::string& suite_name, const std::vector<std::string>& run_dirs,
                     int hard_count, const std::string& tagged_out, const std::string& hard_out,
                     std::ostream& out) {
  const scenarios::SuiteSpec suite = scenarios::LoadSuite(suite_name);
  if (run_dirs.empty()) throw std::invalid_argument("wrft scenarios rank: give --runs");
  std::vector<std::string> policies;
  std::vector<nlohmann::json> per_run;
  for (const std::string& dir : run_dirs) {
    std::ifstream in(std::filesystem::path(dir) / "summary.json");
    if (!in) throw std::invalid_argument(dir + ": no summary.json (is it a wrft run folder?)");
    const nlohmann::json s = nlohmann::json::parse(in);
    policies.push_back(s.value("policy", dir) + " " + s.value("mode", ""));
    per_run.push_back(s.value("per_scenario_mean_pdms", nlohmann::json::object()));
  }
  struct Ranked {
    const scenarios::ScenarioSpec* s;
    double difficulty;
    std::vector<double> pdms;
  };
  std::vector<Ranked> ranked;
  for (const scenarios::ScenarioSpec& s : suite.scenarios) {
    if (s.family_index < 0) {
      throw std::invalid_argument(suite_name + ": scenario '" + s.name +
                                  "' is not from a family; rank ranks family instances only");
    }
    Ranked r{&s, 0.0, {}};
    double sum = 0.0;
    for (const nlohmann::json& m : per_run) {
      const double v = m.contains(s.name) ? m[s.name].get<double>() : 0.0;
      r.pdms.push_back(v);
      sum += v;
    }
    r.difficulty = 1.0 - sum / per_run.size();
    ranked.push_back(std::move(r));
  }
  std::vector<const Ranked*> order;
  for (const Ranked& r : ranked) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(),
                   [](const Ranked* a, const Ranked* b) { return a->difficulty > b->difficulty; });
  const size_t n = order.size();
  std::map<const Ranked*, std::string> tier;
  for (size_t i = 0; i < n; ++i) {
    tier[order[i]] = i < n / 3 ? "difficulty_hard" : i < 2 * n / 3 ? "difficulty_medium"
                                                                  : "difficulty_easy";
  }
  auto entry = [&](const Ranked& r, const std::string& suite_path) {
    std::ostringstream e;
    const std::string file =
        std::filesystem::relative(r.s->source, std::filesystem::absolute(suite_path).parent_path())
            .string();
    e << "  - {file: " << file << ", count: 1, first_index: " << r.s->family_index
      << ", tags: [" << tier.at(&r) << "]}  # " << r.s->name << ": difficulty " << std::fixed
      << std::setprecision(3) << r.difficulty << " (PDMS";
    for (double v : r.pdms) e << " " << v;
    e << ")\n";
    return e.str();
  };
  auto header = [&](const std::string& name, const std::string& what) {
    std::ostringstream h;
    h << "# " << what << "\n# Difficulty = 1 - mean PDMS of: ";
    for (size_t i = 0; i < policies.size(); ++i) h << (i ? ", " : "") << policies[i];
    h << " (written by wrft scenarios rank from " << suite.name << ").\nname: " << name
      << "\nfamilies:\n";
    return h.str();
  };
  if (!tagged_out.empty()) {
    std::ofstream f(tagged_out);
    f << header(suite.name, "Every scenario of " + suite.name +
                                " tagged with its measured difficulty tercile.");
    for (const Ranked& r : ranked) f << entry(r, tagged_out);
    if (!f) throw std::runtime_error(tagged_out + ": cannot write");
    out << "wrote " << tagged_out << " (" << n << " scenarios)\n";
  }
  if (!hard_out.empty()) {
    std::ofstream f(hard_out);
    f << header("hard", "The " + std::to_string(std::min<size_t>(hard_count, n)) +
                            " hardest scenarios of " + suite.name + ", hardest first.");
    for (size_t i = 0; i < n && static_cast<int>(i) < hard_count; ++i) f << entry(*order[i], hard_out);
    if (!f) throw std::runtime_error(hard_out + ": cannot write");
    out << "wrote " << hard_out << "\n";
  }
  return 0;
}

int RunScenariosShow(const std::string& suite, const std::string& name, std::ostream& out) {
  out << scenarios::ScenarioToYaml(scenarios::FindScenarioInSuite(suite, name));
  return 0;
}

}  // namespace wrft::harness
