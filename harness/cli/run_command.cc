// `wrft run`: a suite in closed loop with worker processes, shards and resume.
#include "harness/cli/run_command.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <ostream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/fnv1a.h"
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

// Progress of worker shards from their episode files: files are parsed once each.
class ShardProgress {
 public:
  explicit ShardProgress(std::vector<std::string> dirs) : dirs_(std::move(dirs)) {}
  void Poll() {
    for (const std::string& d : dirs_) {
      const fs::path ep = fs::path(d) / "episodes";
      std::error_code ec;
      if (!fs::exists(ep, ec)) continue;
      for (const auto& f : fs::directory_iterator(ep, ec)) {
        if (f.path().extension() != ".json" || seen_.count(f.path().string())) continue;
        try {
          const json e = json::parse(std::ifstream(f.path()));
          seen_.insert(f.path().string());
          ++done_;
          if (!e.value("ok", false)) {
            ++failed_;
            continue;
          }
          for (const json& w : e["windows"]) {
            sum_ += w["score"].get<double>();
            ++windows_;
          }
        } catch (const std::exception&) {
          // being written (renamed into place only when complete; a partial read retries)
        }
      }
    }
  }
  int done() const { return done_; }
  int failed() const { return failed_; }
  double mean() const { return windows_ ? sum_ / windows_ : 0.0; }

 private:
  std::vector<std::string> dirs_;
  std::set<std::string> seen_;
  int done_ = 0, failed_ = 0, windows_ = 0;
  double sum_ = 0.0;
};

// Runs `jobs` copies of this binary on shards k/jobs into out/shards/k, then merges. Workers
// write their own lines to out/shards/k/worker.log; this process prints one progress line for
// the suite.
int RunWorkers(const RunOptions& o, int total, std::ostream& out) {
  std::vector<pid_t> pids;
  std::vector<std::string> dirs;
  std::vector<std::vector<std::string>> worker_args;
  int restarts = 0;
  // Never oversubscribe: each worker's LibTorch gets cores / jobs intra-op threads.
  setenv("WRFT_TORCH_THREADS", std::to_string(ThreadsPerWorker(o.jobs)).c_str(), 1);
  for (int k = 0; k < o.jobs; ++k) {
    const std::string dir = (fs::path(o.out_dir) / "shards" / std::to_string(k)).string();
    dirs.push_back(dir);
    fs::create_directories(dir);
    std::vector<std::string> args = {o.self_exe, "run",
                                     "--suite",  o.suite,
                                     "--policy", o.policy,
                                     "--out",    dir,
                                     "--shard",  std::to_string(k) + "/" + std::to_string(o.jobs),
                                     "--allow-failures"};
    if (o.resume) args.push_back("--resume");
    if (!o.mode.empty()) args.insert(args.end(), {"--mode", o.mode});
    if (o.limit > 0) args.insert(args.end(), {"--limit", std::to_string(o.limit)});
    if (o.video) args.push_back("--video");
    args.insert(args.end(), {"--lqr-velocity-fit", o.lqr_velocity_fit, "--metric", o.metric});
    const std::string log = (fs::path(dir) / "worker.log").string();
    out.flush();
    const pid_t pid = SpawnProcess(o.self_exe, args, log);
    pids.push_back(pid);
    worker_args.push_back(args);
  }
  const bool tty = isatty(STDOUT_FILENO);
  ShardProgress progress(dirs);
  const auto t0 = std::chrono::steady_clock::now();
  int running = static_cast<int>(pids.size()), failed = 0, unwritten = 0, broken = 0, last_done = -1;
  std::vector<bool> alive(pids.size(), true);
  while (running > 0) {
    for (size_t i = 0; i < pids.size(); ++i) {
      if (!alive[i]) continue;
      int status = 0;
      if (waitpid(pids[i], &status, WNOHANG) == pids[i]) {
        alive[i] = false;
        --running;
        if (WIFEXITED(status) && WEXITSTATUS(status) == kExitResultsNotWritten) {
          ++unwritten;
        } else if (WIFEXITED(status) && WEXITSTATUS(status) == kExitPolicyBroken) {
          ++broken;
        } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
          // Crashed inside a scenario (crashed.json names it): restarted with --resume, which
          // records that scenario as failed and runs the rest of the shard. Each restart
          // finishes one scenario, so a shard restarts at most once per scenario.
          const fs::path crashed = fs::path(dirs[i]) / "crashed.json";
          if (fs::exists(crashed) && restarts < total) {
            ++restarts;
            std::vector<std::string> args = worker_args[i];
            if (std::find(args.begin(), args.end(), "--resume") == args.end())
              args.push_back("--resume");
            out << (tty ? "\n" : "") << "wrft run: worker " << i << " died ("
                << (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                        : "exit " + std::to_string(WEXITSTATUS(status)))
                << ") inside a scenario; restarting it, that scenario recorded as failed (see "
                << dirs[i] << "/worker.log)\n";
            out.flush();
            pids[i] = SpawnProcess(o.self_exe, args, (fs::path(dirs[i]) / "worker.log").string());
            alive[i] = true;
            ++running;
          } else {
            ++failed;
          }
        }
      }
    }
    progress.Poll();
    if (progress.done() != last_done || running == 0) {
      last_done = progress.done();
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::ostringstream line;
      line << "[" << progress.done() << "/" << total << "] mean PDMS so far " << std::fixed
           << std::setprecision(3) << progress.mean();
      if (progress.failed()) line << "  " << progress.failed() << " failed";
      if (progress.done() > 0)
        line << "  ETA " << Duration(elapsed / progress.done() * (total - progress.done()));
      out << (tty ? "\r" : "") << line.str() << (tty ? "" : "\n") << std::flush;
    }
    if (running > 0) usleep(200000);
  }
  if (tty) out << "\n";
  if (failed) out << failed << " worker process(es) exited with an error (see shards/*/worker.log); merging what finished\n";
  if (unwritten) {
    out << unwritten << " worker(s) could not write results (see shards/*/worker.log); merging "
        << "what they wrote\n";
  }
  RunTotals totals;
  try {
    totals = MergeRuns(dirs, o.out_dir);
  } catch (const std::runtime_error& write_error) {
    out << "wrft run: " << write_error.what() << "; the shards' episode files are intact\n";
    return kExitResultsNotWritten;
  }
  const RunInfo info = ReadRunInfo(o.out_dir);
  out << "merged " << o.jobs << " workers: " << totals.Describe() << " of " << info.suite << " ("
      << info.mode << ", " << info.policy << "); results in " << o.out_dir << "\n";
  if (broken) {
    out << "wrft run: stopped: the policy breaks its contract (its error is in summary.json "
        << "\"failures\" and shards/*/worker.log); fix it and --resume\n";
    return kExitPolicyBroken;
  }
  if (failed) return 1;
  if (unwritten) return kExitResultsNotWritten;
  return totals.failed > 0 && !o.allow_failures ? kExitScenariosFailed : 0;
}

// A fatal signal inside a scenario (an abort in libsumo, a segfault in a policy) writes
// crashed.json naming the scenario and the signal before the process dies; a process killed from
// outside (SIGKILL, SIGTERM) writes nothing, so --resume runs its scenario again, as before.
// The handler uses only open/write/close/signal/raise, which are async-signal-safe.
char g_crash_path[4096];
char g_crash_text[2048];
size_t g_crash_len = 0;

void OnFatalSignal(int sig) {
  if (g_crash_len > 0) {
    const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      char digits[16];
      int n = 0;
      for (int v = sig; v > 0 && n < 15; v /= 10) digits[n++] = static_cast<char>('0' + v % 10);
      ssize_t ignored = ::write(fd, g_crash_text, g_crash_len);
      for (int j = n - 1; j >= 0; --j) ignored = ::write(fd, &digits[j], 1);
      ignored = ::write(fd, "}", 1);
      (void)ignored;
      ::close(fd);
    }
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void ArmCrashRecord(const fs::path& crashed, const std::string& scenario) {
  static const bool installed = [] {
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, OnFatalSignal);
    return true;
  }();
  (void)installed;
  const std::string path = crashed.string();
  const std::string text = "{\"scenario\": " + json(scenario).dump() + ", \"signal\": ";
  g_crash_len = 0;  // not armed while the buffers change
  if (path.size() >= sizeof(g_crash_path) || text.size() >= sizeof(g_crash_text)) return;
  std::memcpy(g_crash_path, path.c_str(), path.size() + 1);
  std::memcpy(g_crash_text, text.data(), text.size());
  g_crash_len = text.size();
}

void DisarmCrashRecord() { g_crash_len = 0; }

// After a process died inside a scenario (running.json names it): if it crashed there
// (crashed.json names it too), records that scenario as failed and adds it to `done`, unless its
// result exists (it is in `done`);
// either way the markers are removed, so a scenario killed from outside simply runs again.
void RecordCrashedScenario(const std::string& out_dir, const fs::path& marker,
                           const scenarios::SuiteSpec& suite, const Policy& policy,
                           std::set<std::string>& done, std::ostream& out) {
  const fs::path crashed = fs::path(out_dir) / "crashed.json";
  std::string name;
  int signal_number = 0;
  try {
    name = json::parse(std::ifstream(marker)).at("scenario").get<std::string>();
    const json c = json::parse(std::ifstream(crashed));
    if (c.at("scenario").get<std::string>() != name) name.clear();
    signal_number = c.at("signal").get<int>();
  } catch (const std::exception&) {
    name.clear();  // no crash record (killed from outside) or unreadable: the scenario runs again
  }
  std::error_code ignored;
  if (!name.empty() && !done.count(name)) {
    for (size_t i = 0; i < suite.scenarios.size(); ++i) {
      const scenarios::ScenarioSpec& s = suite.scenarios[i];
      if (s.name != name) continue;
      EpisodeResult e = EpisodeResultFor(s, policy);
      e.ok = false;
      e.error = "the process running this scenario crashed (signal " +
                std::to_string(signal_number) + " (" + strsignal(signal_number) +
                "), inside SUMO, the policy or a library; its log is the run's or "
                "shards/*/worker.log); recorded as failed on --resume";
      WriteEpisode(out_dir, static_cast<int>(i), e, {});
      done.insert(s.name);
      out << s.name << ": " << e.error << "\n";
      break;
    }
  }
  fs::remove(marker, ignored);
  fs::remove(crashed, ignored);
}

// The suite's mode, or "mixed: a, b" when its scenarios (e.g. of included suites) differ.
std::string SuiteModeLabel(const scenarios::SuiteSpec& suite) {
  std::set<std::string> modes;
  for (const scenarios::ScenarioSpec& s : suite.scenarios) modes.insert(scenarios::EvalModeName(s.mode));
  if (modes.size() == 1) return *modes.begin();
  std::string label = "mixed:";
  for (const std::string& m : modes) label += (label.size() > 6 ? ", " : " ") + m;
  return label;
}

}  // namespace

int RunSuiteCommand(const RunOptions& o, std::ostream& out) {
  if (o.out_dir.empty()) throw std::invalid_argument("wrft run: --out is required");
  scenarios::SuiteSpec suite = scenarios::LoadSuite(o.suite, o.limit);  // builds only the limit
  if (!o.mode.empty()) {
    const scenarios::EvalMode mode = scenarios::EvalModeFromString(o.mode);
    for (auto& s : suite.scenarios) s.mode = mode;
  }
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
  scoring::ScorerConfig scorer_config;
  scorer_config.lqr.velocity_fit =
      scoring::ParseVelocityFit(o.lqr_velocity_fit, "wrft run --lqr-velocity-fit");
  // Check the policy before any work (a bad checkpoint fails here, once).
  std::unique_ptr<Policy> policy = MakePolicy(o.policy);
  RunInfo info;
  info.suite = suite.name;
  info.policy = policy->Name();
  info.mode = o.mode.empty() ? SuiteModeLabel(suite) : o.mode;
  info.git_revision = GitRevision();
  info.lqr_velocity_fit = scoring::VelocityFitName(scorer_config.lqr.velocity_fit);
  if (o.metric != "pdms" && o.metric != "epdms") {
    throw std::invalid_argument("wrft run --metric: '" + o.metric +
                                "' is not a metric (pdms | epdms)");
  }
  info.metric = o.metric;
  // NAVSIM v2.2's PDM-Closed chooses its proposal by EPDMS: so does ours when EPDMS is the headline.
  scorer_config.pdm_closed_drives_by_epdms = o.metric == "epdms";
  for (const ComponentVersion& v : CollectVersions()) info.versions[v.name] = v.version;
  const auto [shard_i, shard_n] = ParseShard(o.shard);
  int mine = 0;
  for (size_t i = 0; i < suite.scenarios.size(); ++i)
    mine += static_cast<int>(i % shard_n) == shard_i;
  info.scenarios = mine;
  for (const std::string& file : policy->WeightFiles())
    info.policy_files[fs::path(file).filename().string()] = FileFnv1a64Hex(file);
  // A resumed run must be the run it continues: episodes of two checkpoints, suites or modes
  // in one folder would make one mean of two experiments.
  if (o.resume && fs::exists(fs::path(o.out_dir) / "run.json")) {
    if (const std::string m = ResultsMismatch(ReadRunInfo(o.out_dir), info); !m.empty()) {
      throw std::invalid_argument("wrft run --resume: '" + o.out_dir +
                                  "/run.json' was written by another run: it differs in " + m +
                                  "; resume with the same settings, or choose another --out");
    }
  }
  WriteRunInfo(o.out_dir, info);
  if (o.sumo_gui && o.jobs > 1) {
    out << "wrft run: --sumo-gui shows one episode at a time; running in this process only (--jobs "
        << o.jobs << " ignored)\n";
  }
  if (o.jobs > 1 && o.shard.empty() && !o.sumo_gui) {
    policy.reset();
    return RunWorkers(o, static_cast<int>(suite.scenarios.size()), out);
  }

  // A process that died inside a scenario (an abort in SUMO, a policy's segfault) leaves
  // running.json naming it: --resume records that scenario as failed and goes on, so one crash
  // cannot stop the suite forever.
  const fs::path marker = fs::path(o.out_dir) / "running.json";
  const fs::path crash_record = fs::path(o.out_dir) / "crashed.json";
  std::set<std::string> done = FinishedScenarios(o.out_dir);
  if (o.resume && fs::exists(marker))
    RecordCrashedScenario(o.out_dir, marker, suite, *policy, done, out);
  const bool tty = isatty(STDOUT_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  int ran = 0, k = 0, write_failures = 0;
  bool policy_broken = false;
  for (size_t i = 0; i < suite.scenarios.size(); ++i) {
    if (static_cast<int>(i % shard_n) != shard_i) continue;
    ++k;
    const scenarios::ScenarioSpec& s = suite.scenarios[i];
    if (done.count(s.name)) continue;
    EpisodeOptions eo;
    eo.planning_period_s = s.planning_period_s;
    eo.sumo_gui = gui;
    eo.scorer = scorer_config;
    if (o.video) {
      fs::create_directories(fs::path(o.out_dir) / "videos");
      eo.video_path = (fs::path(o.out_dir) / "videos" / (s.name + ".mp4")).string();
    }
    try {
      WriteFileAtomically(marker.string(), json{{"scenario", s.name}, {"index", i}}.dump());
      ArmCrashRecord(crash_record, s.name);
    } catch (const std::runtime_error&) {
      // Best effort: without the marker a crash here is only not named on --resume.
    }
    const EpisodeResult e = RunEpisode(s, *policy, eo);
    DisarmCrashRecord();
    std::vector<uint8_t> bev;
    const Map* map = e.ok ? CachedSumoMap(s.network_path) : nullptr;
    if (map) bev = BevPng(*map, e);
    try {
      WriteEpisode(o.out_dir, static_cast<int>(i), e, bev);
    } catch (const std::runtime_error& write_error) {
      // Nothing of this scenario is kept; what was written before is intact.
      out << "[" << k << "/" << mine << "] " << s.name << " FAILED: " << write_error.what() << "\n"
          << std::flush;
      ++write_failures;
      ++ran;
      continue;
    }
    ++ran;
    std::error_code ignored;
    fs::remove(marker, ignored);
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
    if (e.policy_broken) {
      policy_broken = true;
      break;
    }
  }
  if (gui) CloseParkedRemoteSumoClient();  // the suite's sumo-gui window
  RunTotals totals;
  try {
    totals = Finalize(o.out_dir);
  } catch (const std::runtime_error& write_error) {
    out << "wrft run: " << write_error.what() << "; the episode files written so far are intact\n";
    return kExitResultsNotWritten;
  }
  if (write_failures > 0) {
    out << "wrft run: " << write_failures
        << " result file(s) could not be written; run again with --resume to redo them\n";
    return kExitResultsNotWritten;
  }
  if (policy_broken) {
    out << "wrft run: stopped: the policy breaks its contract, so every scenario would fail alike; "
        << "fix it and run again with --resume\n";
    return kExitPolicyBroken;
  }
  out << totals.Describe() << " of " << suite.name << " (" << info.mode << ", " << info.policy
      << "); results in " << o.out_dir << "\n";
  // Every result is written; a failed scenario still makes the run's exit code say so.
  return totals.failed > 0 && !o.allow_failures ? kExitScenariosFailed : 0;
}

}  // namespace wrft::harness
