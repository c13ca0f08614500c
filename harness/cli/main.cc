// The `wrft` command line: one subcommand per job (see DESIGN.md, "CLI").
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>

#include "harness/doctor.h"
#include "harness/score_command.h"

int main(int argc, char** argv) {
  CLI::App app{
      "wrft: closed-loop driving benchmark (SUMO traffic, OSMesa cameras, NAVSIM PDMS, "
      "WorldRFT)"};
  app.require_subcommand(1);

  CLI::App* version = app.add_subcommand("version", "Print wrft's version and its dependencies'");
  version->callback([] {
    for (const wrft::ComponentVersion& c : wrft::harness::CollectVersions()) {
      std::cout << std::left << std::setw(14) << c.name << c.version << "\n";
    }
  });

  int doctor_failures = 0;
  CLI::App* doctor = app.add_subcommand(
      "doctor", "Check that SUMO, OSMesa, LibTorch, FCL, GEOS and OpenCV work on this machine");
  doctor->callback([&] {
    doctor_failures = wrft::harness::PrintDoctorReport(wrft::harness::RunDoctorProbes(), std::cout);
  });

  wrft::harness::ScoreCommandOptions score_options;
  CLI::App* score = app.add_subcommand(
      "score", "Score plans against a scene file with NAVSIM v1.1 PDMS (docs/scene-format.md)");
  score->add_option("--scene", score_options.scene_path, "Scene JSON")->required();
  score->add_option("--trajectory", score_options.trajectory_path, "One plan (JSON)");
  score->add_option("--trajectories", score_options.trajectories_path,
                    "Many plans, one JSON per line, scored in one batch");
  score->add_flag("--json", score_options.json,
                  "Print JSON with the 41 simulated states and each comfort check's values");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*score) return wrft::harness::RunScoreCommand(score_options, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "wrft " << (*score ? "score" : "") << ": " << e.what() << "\n";
    return 2;
  }
  return doctor_failures == 0 ? 0 : 1;
}
