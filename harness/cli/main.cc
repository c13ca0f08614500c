// The `wrft` command line: one subcommand per job (see DESIGN.md, "CLI").
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>

#include "core/heap_tuning.h"
#include "harness/cli/collect_command.h"
#include "harness/cli/doctor.h"
#include "harness/eval/compare.h"
#include "harness/cli/render_command.h"
#include "harness/cli/merge_command.h"
#include "harness/cli/regress_command.h"
#include "harness/cli/run_command.h"
#include "harness/cli/import_osm_command.h"
#include "harness/cli/scenarios_command.h"
#include "harness/cli/score_command.h"
#include "harness/cli/train_command.h"
#ifdef WRFT_HAVE_PYTHON
#include "python/python_policy.h"
#endif

int main(int argc, char** argv) {
  wrft::KeepFreedMemoryInProcess();
#ifdef WRFT_HAVE_PYTHON
  wrft::python::RegisterPythonPolicies();  // --policy python:FILE.py:CLASS
#endif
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
      "score", "Score plans against a scene file: NAVSIM v1.1 PDMS, and v2.2 EPDMS with --epdms");
  score->add_option("--scene", score_options.scene_path, "Scene JSON")->required();
  score->add_option("--trajectory", score_options.trajectory_path, "One plan (JSON)");
  score->add_flag("--epdms", score_options.epdms,
                  "Also print NAVSIM v2.2's EPDMS columns (NC DAC DDC TLC EP TTC LK HC EC)");
  score->add_option("--previous-scene", score_options.previous_scene_path,
                    "EPDMS's two-frame comfort: the scene 0.5 s earlier (with --previous-trajectory)");
  score->add_option("--previous-trajectory", score_options.previous_trajectory_path,
                    "The plan made at --previous-scene");
  score->add_option("--lqr-velocity-fit", score_options.lqr_velocity_fit,
                    "navsim (NAVSIM's own regulariser, default) or intended (docs/scoring.md)");
  score->add_option("--trajectories", score_options.trajectories_path,
                    "Many plans, one JSON per line, scored in one batch");
  score->add_flag("--json", score_options.json,
                  "Print JSON with the 41 simulated states and each comfort check's values");

  CLI::App* scen = app.add_subcommand("scenarios", "List, check and show scenario suites");
  scen->require_subcommand(1);
  std::string scen_suite, scen_name;
  double scen_run_s = 0.0;
  CLI::App* scen_list = scen->add_subcommand("list", "Shipped suites, or a suite's scenarios");
  scen_list->add_option("--suite", scen_suite, "Suite name or file");
  CLI::App* scen_check =
      scen->add_subcommand("check", "Validate suite files; --run also runs them");
  scen_check->add_option("--suite", scen_suite,
                         "Suite name or file (default: every shipped suite)");
  scen_check->add_option("--run", scen_run_s, "Open each scenario in SUMO and step this many s");
  wrft::harness::ImportOsmOptions osm_options;
  CLI::App* scen_osm = scen->add_subcommand(
      "import-osm", "OpenStreetMap file (or a SUMO .net.xml) -> SUMO network + random-route suite, then check --run");
  scen_osm->add_option("osm", osm_options.osm_path,
                       "The OpenStreetMap extract (.osm, .osm.gz, .osm.bz2, .osm.pbf), or a SUMO network (*.net.xml, *.net.xml.gz) used as it is")->required();
  scen_osm->add_option("--out", osm_options.out_dir, "Folder for the network and suite")->required();
  scen_osm->add_option("--count", osm_options.count, "Scenarios (random routes), default 10");
  scen_osm->add_option("--seed", osm_options.seed, "Route sampling seed, default 1");
  std::vector<std::string> rank_runs;
  int rank_hard = 100;
  std::string rank_tagged, rank_hard_out;
  CLI::App* scen_rank = scen->add_subcommand(
      "rank", "Rank a suite's scenarios by the measured PDMS of reference runs; write suites");
  scen_rank->add_option("--suite", scen_suite, "The suite the runs ran")->required();
  scen_rank->add_option("--runs", rank_runs, "Run folders of reference policies")->required();
  scen_rank->add_option("--hard", rank_hard, "How many of the hardest go to --out-hard");
  scen_rank->add_option("--out-tagged", rank_tagged, "Every scenario, tagged by difficulty");
  scen_rank->add_option("--out-hard", rank_hard_out, "The hardest scenarios");
  CLI::App* scen_show = scen->add_subcommand(
      "show", "Print one scenario of a suite as a scenario file (it loads back unchanged)");
  scen_show->add_option("--suite", scen_suite, "Suite name or file")->required();
  scen_show->add_option("scenario", scen_name, "Scenario name")->required();

  wrft::harness::RenderCommandOptions render_options;
  CLI::App* render = app.add_subcommand("render", "Debug frames of a scenario at a time");
  render
      ->add_option("--scenario", render_options.scenario,
                   "Scenario file, or a name in --suite (default: navmini, hard, smoke)")
      ->required();
  render->add_option("--suite", render_options.suite,
                     "Find --scenario by name in this suite (name or file; default: navmini, "
                     "hard, smoke)");
  render->add_option("--time", render_options.time_s, "Seconds after the start");
  render->add_option("--rig", render_options.rig, "navsim, nuscenes, bev or a rig YAML file");
  render->add_option("--scale", render_options.scale, "Override the rig's scale (0.0625: tiny)");
  render->add_option("--out", render_options.out_dir, "Output folder")->required();
  render->add_flag("--bev", render_options.bev, "Also a top-down view");
  render->add_flag("--randomize-lighting", render_options.randomize_lighting,
                   "Sun, sky and colours drawn from the scenario seed");

  wrft::harness::RunOptions run_options;
  CLI::App* run =
      app.add_subcommand("run", "Run a scenario suite in closed loop and score it (PDMS)");
  run->add_option("--suite", run_options.suite,
                  "smoke, navmini, hard or a suite file (default navmini)");
  run->add_option("--policy", run_options.policy,
                  "constant-velocity, pdm-closed, pdm-closed-centerline, sumo-expert, worldrft, "
                  "worldrft-il, worldrft:CKPT, torchscript:FILE[@rig[:scale]], "
                  "blended:W[:time|:path[S]]:POLICY, ensemble:W[:gateS]:[GUIDE]:POLICY, "
                  "tracked:N[:across]:POLICY, forward:POLICY, leadstop:P[:belowV]:POLICY, "
                  "leadkeep:P[:trackK]:POLICY or python:FILE.py:CLASS (default pdm-closed)");
  run->add_option("--out", run_options.out_dir, "Results folder (e.g. results/navmini-pdm)")
      ->required();
  run->add_option("--jobs", run_options.jobs, "Worker processes (libsumo and GL are per process)");
  run->add_option("--shard", run_options.shard,
                  "i/n: run every n-th scenario from i, or auto: from Slurm / Kubernetes / "
                  "WRFT_SHARD (docs/scale-out.md); join the shards with wrft merge");
  run->add_flag("--resume", run_options.resume, "Continue an interrupted run in --out");
  run->add_flag("--allow-failures", run_options.allow_failures,
                "Exit 0 even when a scenario failed (default: exit 3 after writing all results)");
  run->add_option("--mode", run_options.mode,
                  "Override: closed-loop-nonreactive or closed-loop-reactive");
  run->add_option("--limit", run_options.limit, "Only the first N scenarios");
  run->add_option("--metric", run_options.metric,
                  "Headline of the report: pdms (NAVSIM v1.1, default) or epdms (v2.2); both "
                  "are always computed");
  run->add_option("--lqr-velocity-fit", run_options.lqr_velocity_fit,
                  "navsim (NAVSIM's own speed-fit regulariser, default) or intended "
                  "(docs/scoring.md); drives scoring, PDM-Closed and execution");
  run->add_flag("--video", run_options.video,
                "An MP4 per episode (BEV and cameras) in <out>/videos");
  run->add_flag("--sumo-gui", run_options.sumo_gui,
                "Watch each episode in sumo-gui as it runs (needs a display; scores unchanged)");
  run->add_option("--sumo-gui-delay", run_options.sumo_gui_delay_ms,
                  "With --sumo-gui: ms of wall time per shown 0.1 s step (default 100: real time)")
      ->check(CLI::Range(0, 10000));
  run->add_option("--sumo-gui-screenshots", run_options.sumo_gui_screenshots,
                  "With --sumo-gui: save the view at every plan as PNG in this folder");

  wrft::harness::CompareOptions compare_options;
  CLI::App* compare = app.add_subcommand(
      "compare", "Runs side by side: overall, per family and tag, episode figures, what changed");
  compare->add_option("runs", compare_options.run_dirs, "Run folders (the first is the reference)")
      ->required();
  compare
      ->add_option("--out", compare_options.out_dir,
                   "Folder for compare.md and pictures (its changed/ is emptied first)")
      ->required();
  compare->add_option("--top", compare_options.top_changed, "Changed scenarios shown with BEVs");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge = app.add_subcommand("merge", "Join shard runs into one run");
  merge->add_option("dirs", merge_dirs, "Shard run folders")->required();
  merge->add_option("--out", merge_out, "Merged run folder")->required();

  wrft::harness::RegressOptions regress_options;
  CLI::App* regress =
      app.add_subcommand("regress", "Compare a run with a baseline; non-zero exit on regression");
  regress->add_option("--baseline", regress_options.baseline,
                      "results/baselines/<suite>-<policy>.json");
  regress->add_option("--run", regress_options.run_dir, "Run folder")->required();
  regress->add_option("--write-baseline", regress_options.write_baseline,
                      "Write a baseline from the run instead");
  regress->add_option("--metric", regress_options.metric,
                      "pdms (NAVSIM v1.1, default) or epdms (v2.2): the score compared");

  std::string self_exe = "/proc/self/exe";
  {
    char buf[4096];
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
    if (n > 0) self_exe.assign(buf, n);
  }
  std::vector<std::function<int()>> verbs;
  verbs.push_back(wrft::harness::AddCollectCommand(app, self_exe));
  verbs.push_back(wrft::harness::AddTrainCommand(app));
  verbs.push_back(wrft::harness::AddTrainGeometryCommand(app));
  verbs.push_back(wrft::harness::AddTrainVarianceCommand(app));
  verbs.push_back(wrft::harness::AddTrainLeadCommand(app));
  verbs.push_back(wrft::harness::AddRftCommand(app));
  verbs.push_back(wrft::harness::AddAverageCommand(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& verb : verbs) {
      const int rc = verb();
      if (rc >= 0) return rc;
    }
    if (*score) return wrft::harness::RunScoreCommand(score_options, std::cout);
    if (*run) {
      run_options.self_exe = self_exe;
      return wrft::harness::RunSuiteCommand(run_options, std::cout);
    }
    if (*compare) {
      wrft::harness::CompareRuns(compare_options, std::cout);
      return 0;
    }
    if (*merge) return wrft::harness::MergeCommand(merge_dirs, merge_out, std::cout);
    if (*regress) return wrft::harness::RegressCommand(regress_options, std::cout);
    if (*render) return wrft::harness::RunRenderCommand(render_options, std::cout);
    if (*scen_list) return wrft::harness::RunScenariosList(scen_suite, std::cout);
    if (*scen_check) {
      return wrft::harness::RunScenariosCheck(scen_suite, scen_run_s, std::cout) == 0 ? 0 : 1;
    }
    if (*scen_rank) {
      return wrft::harness::RunScenariosRank(scen_suite, rank_runs, rank_hard, rank_tagged,
                                             rank_hard_out, std::cout);
    }
    if (*scen_osm) return wrft::harness::RunImportOsm(osm_options, std::cout) == 0 ? 0 : 1;
    if (*scen_show) return wrft::harness::RunScenariosShow(scen_suite, scen_name, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "wrft: " << e.what() << "\n";
    return 2;
  }
  return doctor_failures == 0 ? 0 : 1;
}
