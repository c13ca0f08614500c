// Suite runner with worker processes, shards and resume; merge; regression check.
#include "harness/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "harness/doctor.h"
#include "harness/policy.h"
#include "harness/report.h"
#include "harness/results.h"
#include "harness/sumo_client.h"
#include "harness/sumo_gui_viewer.h"
#include "harness/sumo_map.h"
#include "harness/version.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::pair<int, int> ParseShard(const std::string& shard) {
  if (shard.empty()) return {0, 1};
  const size_t slash = shard.find('/');
  int i = -1, n = 0;
  try {
    i = std::stoi(shard.substr(0, slash));
    n = std::stoi(shard.substr(slash + 1));
  } catch (...) {
  }
  if (slash == std::string::npos || n < 1 || i < 0 || i >= n) {
    throw std::invalid_argument("--shard '" + shard + "': expected i/n with 0 <= i < n");
  }
  return {i, n};
}

std::string Duration(double s) {
  std::ostringstream os;
  if (s >= 60) os << static_cast<int>(s / 60) << "m";
  os << static_cast<int>(std::fmod(s, 60.0)) << "s";
  return os.str();
}

// Runs `jobs` copies of this binary on shards k/jobs into out/shards/k, then merges.
int RunWorkers(const RunOptions& o, std::ostream& out) {
  std::vector<pid_t> pids;
  std::vector<std::string> dirs;
  for (int k = 0; k < o.jobs; ++k) {
    const std::string dir = (fs::path(o.out_dir) / "shards" / std::to_string(k)).string();
    dirs.push_back(dir);
    std::vector<std::string> args = {o.self_exe, "run",
                                     "--suite",  o.suite,
                                     "--policy", o.policy,
                                     "--out",    dir,
                                     "--shard",  std::to_string(k) + "/" + std::to_string(o.jobs)};
    if (o.resume) args.push_back("--resume");
    if (!o.mode.empty()) args.insert(args.end(), {"--mode", o.mode});
    if (o.limit > 0) args.insert(args.end(), {"--limit", std::to_string(o.limit)});
    if (o.video) args.push_back("--video");
    const pid_t pid = fork();
    if (pid == 0) {
      std::vector<char*> cargs;
      for (std::string& a : args) cargs.push_back(a.data());
      cargs.push_back(nullptr);
      execv(o.self_exe.c_str(), cargs.data());
      _exit(127);
    }
    pids.push_back(pid);
  }
  int failed = 0;
  for (pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
  }
  if (failed) out << failed << " worker process(es) exited with an error; merging what finished\n";
  const double mean = MergeRuns(dirs, o.out_dir);
  const RunInfo info = ReadRunInfo(o.out_dir);
  out << "merged " << o.jobs << " workers: mean PDMS " << std::fixed << std::setprecision(4) << mean
      << " over " << info.suite << " (" << info.mode << ", " << info.policy << "); results in "
      << o.out_dir << "\n";
  return failed ? 1 : 0;
}

}  // namespace

int RunSuiteCommand(const RunOptions& o, std::ostream& out) {
  if (o.out_dir.empty()) throw std::invalid_argument("wrft run: --out is required");
  scenarios::SuiteSpec suite = scenarios::LoadSuite(o.suite);
  if (!o.mode.empty()) {
    const scenarios::EvalMode mode = scenarios::EvalModeFromString(o.mode);
    for (auto& s : suite.scenarios) s.mode = mode;
  }
  if (o.limit > 0 && static_cast<int>(suite.scenarios.size()) > o.limit)
    suite.scenarios.resize(o.limit);
  if (fs::exists(fs::path(o.out_dir) / "episodes") && !o.resume &&
      !FinishedScenarios(o.out_dir).empty()) {
    throw std::invalid_argument(
        "wrft run: '" + o.out_dir +
        "' already holds results; add --resume to continue it, or choose another --out");
  }
  std::optional<SumoGuiOptions> gui;
  if (o.sumo_gui) {
    gui.emplace();
    gui->delay_ms = o.sumo_gui_delay_ms;
    gui->screenshot_dir = o.sumo_gui_screenshots;
    SumoGuiViewer::CheckCanRun(*gui);  // once, before any scenario
  } else if (!o.sumo_gui_screenshots.empty()) {
    throw std::invalid_argument("wrft run: --sumo-gui-screenshots needs --sumo-gui");
  }
  // Check the policy before any work (a bad checkpoint fails here, once).
  std::unique_ptr<Policy> policy = MakePolicy(o.policy);
  RunInfo info;
  info.suite = suite.name;
  info.policy = policy->Name();
  info.mode = o.mode.empty() ? scenarios::EvalModeName(suite.scenarios.front().mode) : o.mode;
  info.git_revision = GitRevision();
  for (const ComponentVersion& v : CollectVersions()) info.versions[v.name] = v.version;
  const auto [shard_i, shard_n] = ParseShard(o.shard);
  int mine = 0;
  for (size_t i = 0; i < suite.scenarios.size(); ++i)
    mine += static_cast<int>(i % shard_n) == shard_i;
  info.scenarios = mine;
  WriteRunInfo(o.out_dir, info);
  if (o.sumo_gui && o.jobs > 1) {
    out << "wrft run: --sumo-gui shows one episode at a time; running in this process only (--jobs "
        << o.jobs << " ignored)\n";
  }
  if (o.jobs > 1 && o.shard.empty() && !o.sumo_gui) {
    policy.reset();
    return RunWorkers(o, out);
  }

  const std::set<std::string> done = FinishedScenarios(o.out_dir);
  const bool tty = isatty(STDOUT_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  int ran = 0, k = 0;
  for (size_t i = 0; i < suite.scenarios.size(); ++i) {
    if (static_cast<int>(i % shard_n) != shard_i) continue;
    ++k;
    const scenarios::ScenarioSpec& s = suite.scenarios[i];
    if (done.count(s.name)) continue;
    EpisodeOptions eo;
    eo.planning_period_s = s.planning_period_s;
    eo.sumo_gui = gui;
    if (o.video) {
      fs::create_directories(fs::path(o.out_dir) / "videos");
      eo.video_path = (fs::path(o.out_dir) / "videos" / (s.name + ".mp4")).string();
    }
    const EpisodeResult e = RunEpisode(s, *policy, eo);
    std::vector<uint8_t> bev;
    const Map* map = e.ok ? CachedSumoMap(s.network_path) : nullptr;
    if (map) bev = BevPng(*map, e);
    WriteEpisode(o.out_dir, static_cast<int>(i), e, bev);
    ++ran;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int left = mine - k;
    std::ostringstream line;
    line << "[" << k << "/" << mine << "] " << std::left << std::setw(28) << s.name << " "
         << (e.ok ? "PDMS " : "FAILED ") << std::fixed << std::setprecision(3)
         << (e.ok ? e.mean_pdms : 0.0) << "  " << std::setprecision(1) << e.wall_s << " s  ETA "
         << Duration(elapsed / ran * left);
    if (!e.ok) line << "  (" << e.error << ")";
    out << (tty ? "\r" : "") << line.str() << "\n" << std::flush;
  }
  if (gui) CloseParkedRemoteSumoClient();  // the suite's sumo-gui window
  const double mean = Finalize(o.out_dir);
  out << "mean PDMS " << std::fixed << std::setprecision(4) << mean << " over " << suite.name
      << " (" << info.mode << ", " << info.policy << "); results in " << o.out_dir << "\n";
  return 0;
}

int MergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 std::ostream& out) {
  if (shard_dirs.empty() || out_dir.empty())
    throw std::invalid_argument("wrft merge: give run folders and --out");
  MergeRuns(shard_dirs, out_dir);
  out << "merged " << shard_dirs.size() << " runs into " << out_dir << "\n";
  return 0;
}

int RegressCommand(const RegressOptions& o, std::ostream& out) {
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
  for (const char* key : {"score", "no_at_fault_collisions", "drivable_area_compliance",
                          "ego_progress", "time_to_collision_within_bound", "comfort"}) {
    row(std::string("mean ") + key, base["mean"].value(key, 0.0), run["mean"].value(key, 0.0),
        mean_tol);
  }
  for (const auto& [name, b] : base["per_scenario_mean_pdms"].items()) {
    if (!run["per_scenario_mean_pdms"].contains(name)) {
      out << std::setw(36) << name << "missing or failed in the run: REGRESSED\n";
      ++regressions;
      continue;
    }
    row(name, b.get<double>(), run["per_scenario_mean_pdms"][name].get<double>(), scen_tol);
  }
  out << (regressions ? std::to_string(regressions) + " regression(s)"
                      : std::string("no regression"))
      << " against " << o.baseline << " (tolerances: mean " << mean_tol << ", scenario " << scen_tol
      << ")\n";
  return regressions ? 1 : 0;
}

}  // namespace wrft::harness
