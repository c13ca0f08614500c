// `wrft regress`: compare a run's summary with a committed baseline; non-zero exit on regression.
#include "harness/cli/regress_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <vector>

namespace wrft::harness {

namespace fs = std::filesystem;
using nlohmann::json;

int RegressCommand(const RegressOptions& o, std::ostream& out) {
  if (o.metric != "pdms" && o.metric != "epdms") {
    throw std::invalid_argument("wrft regress --metric: '" + o.metric +
                                "' is not a metric (pdms | epdms)");
  }
  const bool epdms = o.metric == "epdms";
  const char* per_scenario_key = epdms ? "per_scenario_mean_epdms" : "per_scenario_mean_pdms";
  std::ifstream run_in(fs::path(o.run_dir) / "summary.json");
  if (!run_in)
    throw std::invalid_argument(o.run_dir + ": no summary.json (is it a wrft run folder?)");
  const json run = json::parse(run_in);
  if (!o.write_baseline.empty()) {
    json b = {{"suite", run["suite"]},
              {"policy", run["policy"]},
              {"mode", run["mode"]},
              {"mean_tolerance", o.mean_tolerance},
              {"scenario_tolerance", o.scenario_tolerance},
              {"mean", run["mean"]},
              {"per_scenario_mean_pdms", run["per_scenario_mean_pdms"]},
              {"per_scenario_mean_epdms", run.value("per_scenario_mean_epdms", json::object())},
              {"source_git_revision", run["git_revision"]}};
    fs::create_directories(fs::path(o.write_baseline).parent_path());
    std::ofstream(o.write_baseline) << b.dump(1) << "\n";
    out << "wrote baseline " << o.write_baseline << "\n";
    return 0;
  }
  std::ifstream base_in(o.baseline);
  if (!base_in) throw std::invalid_argument(o.baseline + ": cannot open baseline file");
  const json base = json::parse(base_in);
  const double mean_tol = base.value("mean_tolerance", o.mean_tolerance);
  const double scen_tol = base.value("scenario_tolerance", o.scenario_tolerance);
  int regressions = 0;
  out << std::left << std::setw(36) << "metric" << std::setw(12) << "baseline" << std::setw(12)
      << "run"
      << "status\n";
  auto row = [&](const std::string& name, double b, double r, double tol) {
    const bool bad = r < b - tol;
    regressions += bad;
    if (bad || std::abs(r - b) > 1e-9) {
      out << std::setw(36) << name << std::setw(12) << std::fixed << std::setprecision(4) << b
          << std::setw(12) << r << (bad ? "REGRESSED" : (r > b ? "improved" : "within tolerance"))
          << "\n";
    }
  };
  const std::vector<const char*> keys =
      epdms ? std::vector<const char*>{"epdms", "v2_no_at_fault_collisions",
                                       "v2_drivable_area_compliance",
                                       "v2_driving_direction_compliance",
                                       "traffic_light_compliance", "v2_ego_progress",
                                       "v2_time_to_collision_within_bound", "lane_keeping",
                                       "history_comfort", "two_frame_extended_comfort"}
            : std::vector<const char*>{"score", "no_at_fault_collisions",
                                       "drivable_area_compliance", "ego_progress",
                                       "time_to_collision_within_bound", "comfort"};
  if (epdms && (!base.contains(per_scenario_key) || !base["mean"].contains("epdms"))) {
    throw std::invalid_argument(o.baseline +
                                ": the baseline has no EPDMS (written before wrft computed it); "
                                "write a new one with --write-baseline");
  }
  for (const char* key : keys) {
    row(std::string("mean ") + key, base["mean"].value(key, 0.0), run["mean"].value(key, 0.0),
        mean_tol);
  }
  for (const auto& [name, b] : base[per_scenario_key].items()) {
    if (!run[per_scenario_key].contains(name)) {
      out << std::setw(36) << name << "missing or failed in the run: REGRESSED\n";
      ++regressions;
      continue;
    }
    row(name, b.get<double>(), run[per_scenario_key][name].get<double>(), scen_tol);
  }
  out << (regressions ? std::to_string(regressions) + " regression(s)"
                      : std::string("no regression"))
      << " against " << o.baseline << " (tolerances: mean " << mean_tol << ", scenario " << scen_tol
      << ")\n";
  return regressions ? 1 : 0;
}

}  // namespace wrft::harness
