// `wrft run`: a suite in closed loop, per-window PDMS, reports.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace wrft::harness {

// `wrft run` exit codes: 0 all scenarios ran; 1 a worker process died; 2 bad input or usage
// (nothing ran, one message says why); 3 every result is written but some scenario failed (its
// error is in summary.json "failures" and episodes.csv); --allow-failures turns 3 into 0; 4 some
// result file could not be written (e.g. "disk full at PATH": the results written before are
// intact, and --resume reruns what is missing); 5 the policy broke its contract (e.g. a TorchScript
// model returning the wrong shape): the run stopped after recording that scenario as failed
// (--allow-failures does not change this; fix the model and --resume).
inline constexpr int kExitScenariosFailed = 3;
inline constexpr int kExitResultsNotWritten = 4;
inline constexpr int kExitPolicyBroken = 5;

struct RunOptions {
  std::string suite = "navmini";
  std::string policy = "pdm-closed";
  std::string out_dir;
  int jobs = 1;
  std::string shard;  // "i/n": this process runs scenarios with index % n == i
  bool resume = false;
  bool allow_failures = false;       // exit 0 even when a scenario failed
  std::string mode;                  // overrides every scenario's mode when set
  int limit = 0;                     // run only the first `limit` scenarios (0: all)
  std::string lqr_velocity_fit = "navsim";  // scoring::VelocityFit of scorer and tracker
  std::string metric = "pdms";              // the report's headline: pdms | epdms
  bool video = false;                // an MP4 per episode under <out>/videos/
  bool sumo_gui = false;             // show each episode in sumo-gui (one at a time)
  int sumo_gui_delay_ms = 100;       // wall ms per shown 0.1 s step, at least (100: real time)
  std::string sumo_gui_screenshots;  // with sumo_gui: a PNG of the view at every plan here
  std::string self_exe;              // the wrft binary, for worker processes
  std::vector<std::string> argv;     // the original command line, for worker processes
};

int RunSuiteCommand(const RunOptions& options, std::ostream& out);
}  // namespace wrft::harness
