// `wrft scenarios list|check|show`: what suites and scenarios exist, whether their files are
// valid (and, with --run, whether SUMO runs them), and one scenario as a file that loads back.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace wrft::harness {

// suite: a shipped suite name or a suite file; empty lists the shipped suites.
int RunScenariosList(const std::string& suite, std::ostream& out);
// Validates the given suite (or every shipped suite); with run_s > 0 also opens each scenario in
// SUMO and steps it run_s seconds. Prints one line per problem; returns the number of problems.
int RunScenariosCheck(const std::string& suite, double run_s, std::ostream& out);
// Ranks a suite's scenarios by measured difficulty: 1 - the mean over the runs (reference
// policies on that suite) of each scenario's mean PDMS, a failed or missing scenario counting 0.
// Writes `tagged_out` (every scenario as its own suite entry, tagged difficulty_easy / _medium /
// _hard by terciles) and `hard_out` (the `hard_count` hardest), each entry commented with its
// measured values. Returns 0.
int RunScenariosRank(const std::string& suite, const std::vector<std::string>& run_dirs,
                     int hard_count, const std::string& tagged_out, const std::string& hard_out,
                     std::ostream& out);
int RunScenariosShow(const std::string& suite, const std::string& scenario, std::ostream& out);

}  // namespace wrft::harness
