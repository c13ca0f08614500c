// Scenario listing, checking and printing.
#include "harness/cli/scenarios_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "harness/sim/world.h"
#include "scenarios/scenario_loader.h"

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
  int problems = 0, checked = 0;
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
      << " problems\n";
  return problems;
}

int RunScenariosShow(const std::string& suite, const std::string& name, std::ostream& out) {
  for (const scenarios::ScenarioSpec& s : scenarios::LoadSuite(suite).scenarios) {
    if (s.name != name) continue;
    out << "name: " << s.name << "\nsource: " << s.source << "\nfamily: " << s.family
        << "\nnetwork: " << s.network_path << "\nmode: " << scenarios::EvalModeName(s.mode)
        << "\nseed: " << s.seed << "\nduration_s: " << s.duration_s
        << "\nplanning_period_s: " << s.planning_period_s << "\ntags: [" << Join(s.tags)
        << "]\ntraffic:\n  warmup_s: " << s.warmup_s << "\n  flows:\n";
    for (const auto& f : s.flows) {
      out << "    - {from: " << f.from_edge << ", to: " << f.to_edge
          << ", vehicles_per_hour: " << f.vehicles_per_hour << ", type: " << f.vehicle_type
          << ", depart_lane: " << f.depart_lane << "}\n";
    }
    out << "  pedestrians:\n";
    for (const auto& p : s.pedestrian_flows) {
      out << "    - {from: " << p.from_edge << ", to: " << p.to_edge
          << ", persons_per_hour: " << p.persons_per_hour << "}\n";
    }
    out << "ego:\n  route: [" << Join(s.ego.route_edges)
        << "]\n  start: {lane: " << s.ego.start_lane_index
        << ", position_m: " << s.ego.start_position_m << ", speed_mps: " << s.ego.start_speed_mps
        << "}\nevents:\n";
    for (const auto& e : s.events) {
      out << "  - {type: " << e.type << ", time_s: " << e.time_s << "}\n";
    }
    return 0;
  }
  throw std::runtime_error("no scenario '" + name + "' in suite '" + suite +
                           "' (see: wrft scenarios list --suite " + suite + ")");
}

}  // namespace wrft::harness
