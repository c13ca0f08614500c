// The `wrft` command line: one subcommand per job (see DESIGN.md, "CLI").
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>

#include "harness/doctor.h"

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

  CLI11_PARSE(app, argc, argv);
  return doctor_failures == 0 ? 0 : 1;
}
