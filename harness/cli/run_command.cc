// `wrft run`: a suite in closed loop with worker processes, shards and resume.
#include "harness/cli/run_command.h"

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

#include "harness/cli/doctor.h"
#include "harness/eval/policy.h"
#include "harness/eval/report.h"
#include "harness/eval/results.h"
#include "harness/eval/shard.h"
#include "harness/sim/sumo_client.h"
#include "harness/sim/sumo_gui_viewer.h"
#include "harness/sim/sumo_map.h"
#include "harness/eval/version.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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
  // Never oversubscribe: each worker's LibTorch gets cores / jobs intra-op threads.
  setenv("WRFT_TORCH_THREADS", std::to_string(ThreadsPerWorker(o.jobs)).c_str(), 1);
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

}  // namespace wrft::harness
