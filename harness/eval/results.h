// Run results on disk. Each finished scenario is one JSON file, written atomically as soon as it
// finishes (episodes/<index>_<scenario>.json): an interrupted run resumes by skipping those, and
// shards merge by copying them. scores.csv (NAVSIM's columns, per window), episodes.csv,
// summary.json, report.md and report.html are derived from the episode files by Finalize, so a
// merged run equals a single-process run.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "harness/eval/episode.h"

namespace wrft::harness {

struct RunInfo {
  std::string suite;
  std::string policy;
  std::string mode;
  uint64_t seed = 0;
  int scenarios = 0;
  std::string git_revision;
  std::map<std::string, std::string> versions;
  std::string lqr_velocity_fit = "navsim";  // the scorer config's scoring::VelocityFit
  std::string metric = "pdms";              // the headline of reports: pdms | epdms
  // The policy's weight files (Policy::WeightFiles), by file name -> FNV-1a 64 of their bytes
  // (the name only, as in `policy`: the same file reached by another path is the same run).
  std::map<std::string, std::string> policy_files;
};

// The first field in which two runs' infos differ such that their episodes must not be joined
// (suite, policy, its weight files' checksums, mode, scorer, metric), as "policy ('a' against
// 'b')"; "" when they agree. git revision and versions are not compared. A run that recorded no
// weight files (made before wrft recorded them) agrees with any, and so does an empty info (no
// run.json was written).
std::string ResultsMismatch(const RunInfo& recorded, const RunInfo& now);

// `index` is the scenario's position in the suite; bev_png is the scenario's BEV picture.
void WriteEpisode(const std::string& out_dir, int index, const EpisodeResult& episode,
                  const std::vector<uint8_t>& bev_png);
// Scenario names already finished in out_dir.
std::set<std::string> FinishedScenarios(const std::string& out_dir);
void WriteRunInfo(const std::string& out_dir, const RunInfo& info);
RunInfo ReadRunInfo(const std::string& out_dir);
struct RunTotals {
  double mean_pdms = 0.0;  // over valid windows of finished scenarios (0 when there are none)
  int windows = 0;
  int finished = 0;  // scenarios with a result file (ok or failed)
  int failed = 0;    // of those, failed
  // "mean PDMS 0.8240 over 100 scenarios (2 failed)" or "all 5 scenarios failed".
  std::string Describe() const;
};

// Rebuilds scores.csv, episodes.csv, summary.json, report.md and report.html.
RunTotals Finalize(const std::string& out_dir);
// Copies every shard's episode files into out_dir and finalizes it.
RunTotals MergeRuns(const std::vector<std::string>& shard_dirs, const std::string& out_dir);
// The mean PDMS and counts of the episode files in out_dir now (for progress lines; no writes).
RunTotals PeekEpisodes(const std::string& out_dir);

}  // namespace wrft::harness
