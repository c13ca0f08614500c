// `wrft scenarios list|check|show`: what suites and scenarios exist, whether their files are
// valid (and, with --run, whether SUMO runs them), and a scenario's resolved parameters.
#pragma once

#include <iosfwd>
#include <string>

namespace wrft::harness {

// suite: a shipped suite name or a suite file; empty lists the shipped suites.
int RunScenariosList(const std::string& suite, std::ostream& out);
// Validates the given suite (or every shipped suite); with run_s > 0 also opens each scenario in
// SUMO and steps it run_s seconds. Prints one line per problem; returns the number of problems.
int RunScenariosCheck(const std::string& suite, double run_s, std::ostream& out);
int RunScenariosShow(const std::string& suite, const std::string& scenario, std::ostream& out);

}  // namespace wrft::harness
