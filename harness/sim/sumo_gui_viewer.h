// `--sumo-gui`: shows an episode in sumo-gui while it runs. The viewer is a second World on the
// same scenario, seed and options, driven through libtraci against a sumo-gui it starts, that
// replays the episode World's ego inputs step for step. The episode itself stays on embedded
// libsumo, so watching changes no score, and forks (the what-ifs of reactive futures)
// happen only there: the GUI shows what really happens, never a fork's what-if. The simulation is
// deterministic, so the GUI shows exactly the episode's traffic (tests: a World over libtraci
// equals the embedded one bit for bit).
// One sumo-gui window serves a whole suite: each episode's viewer reloads it with its scenario
// (WorldOptions::keep_sumo_process).
// Drawn on top: the ego's box where it is not a SUMO vehicle (non-reactive mode: it must not
// influence traffic), and the current plan as a line. The view shows the ego's start and its route
// ahead, set per episode through sumo-gui's settings file: no TraCI call moves the view, since
// sumo-gui 1.15 runs those on its simulation thread, racing its GUI thread (a hang, seen here).
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "core/pose2.h"
#include "core/trajectory.h"
#include "harness/sim/world.h"

namespace wrft::harness {

struct SumoGuiOptions {
  std::string binary = "sumo-gui";  // "sumo" runs the same viewer without a window (tests)
  int delay_ms = 100;               // wall time per shown 0.1 s step at least: 100 = real time
  std::string screenshot_dir;       // when set: <dir>/<scenario>_<window>.png at every plan
};

class SumoGuiViewer {
 public:
  // Starts the GUI on the scenario, with the same seed and options as the episode's World. Throws
  // std::runtime_error when there is no display (DISPLAY unset) or no such program.
  static std::unique_ptr<SumoGuiViewer> Open(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                             const WorldOptions& world_options,
                                             const SumoGuiOptions& gui);
  // For the episode loop: nullptr once a viewer was lost in this process, or when this one cannot
  // open (one line on stderr says why); the episode then runs without a GUI.
  static std::unique_ptr<SumoGuiViewer> OpenUnlessLost(const scenarios::ScenarioSpec& scenario,
                                                       uint64_t seed,
                                                       const WorldOptions& world_options,
                                                       const SumoGuiOptions& gui);
  // The checks Open makes before starting anything: the program runs and, for sumo-gui, there is
  // a display. Throws std::runtime_error saying what to do.
  static void CheckCanRun(const SumoGuiOptions& gui);

  // Steps the GUI's simulation through the ego inputs `episode` took since the last call.
  void CatchUp(const World& episode);
  // Draws the plan (ego frame at X_W_ego) and, with a screenshot_dir, saves the view.
  void ShowPlan(const Pose2& X_W_ego, const Trajectory& plan_ego);
  // Once the GUI is gone (its window closed, the process ended), CatchUp and ShowPlan print one
  // line and then do nothing: the episode goes on without it, and so does the rest of the run
  // (a closed window means the person stopped watching: OpenUnlessLost opens no other).
  bool lost() const { return lost_; }

  // Closes the viewer's World (its SUMO process is kept for the next episode's viewer).
  ~SumoGuiViewer();

  const World& world() const { return *world_; }

 private:
  SumoGuiViewer(std::unique_ptr<World> world, SumoGuiOptions gui);
  void DrawEgo();
  void Lose(const std::exception& e);

  std::unique_ptr<World> world_;
  SumoGuiOptions gui_;
  int plans_shown_ = 0;
  std::chrono::steady_clock::time_point next_step_;  // earliest wall time of the next shown step
  bool lost_ = false;
  static bool any_lost_;
};

}  // namespace wrft::harness
