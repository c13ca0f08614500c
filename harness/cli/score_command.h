// `wrft score`: score plans against a scene file, NAVSIM v1.1 PDMS, optionally with the full
// simulation (41 states x 11 fields) and comfort values for auditing.
#pragma once

#include <iosfwd>
#include <string>

namespace wrft::harness {

struct ScoreCommandOptions {
  std::string scene_path;
  std::string trajectory_path;    // one plan (JSON)
  std::string trajectories_path;  // many plans (JSON lines), scored in one batch
  bool json = false;
  std::string lqr_velocity_fit = "navsim";  // scoring::VelocityFit
  bool epdms = false;                       // print NAVSIM v2.2's EPDMS columns too
  // EPDMS's two-frame comfort: the previous frame's scene and plan (its ego time must be 0 .. 0.55
  // s before this scene's).
  std::string previous_scene_path;
  std::string previous_trajectory_path;
};

// Returns the process exit code. Bad input throws (the CLI prints the message).
int RunScoreCommand(const ScoreCommandOptions& options, std::ostream& out);

}  // namespace wrft::harness
