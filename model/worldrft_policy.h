// The trained WorldRFT as a planner: camera images + ego status -> an 8 x 0.5 s plan in the ego
// frame (core Trajectory), plus the target region and the spatial path for reports. Pure C++
// inference (no Python, no TorchScript). torch stays behind this header.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "core/route.h"
#include "core/trajectory.h"
#include "model/camera_layout.h"
#include "model/config.h"

namespace wrft::model {

struct EgoStatusInput {
  DrivingCommand command = DrivingCommand::kStraight;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
};

// What the lead head (config.lead_head) reads off the images: the chance that an object stands or
// drives in the ego's path within 60 m, its gap along the path from the rear axle to its rear
// (m) and its ground speed (m/s). Plans do not read it; a wrapper may (harness/eval/plan_lead.h).
struct LeadEstimate {
  double probability = 0.0;
  double gap_m = 0.0;
  double speed_mps = 0.0;
};

struct WorldRftPlan {
  Trajectory traj_ego;           // traj_points poses at traj_interval_s
  Point2 target_mu_m;            // Laplace target region centre, ego frame
  Point2 target_b_m;             // its scale per axis
  std::vector<Point2> path_ego;  // path_points at path_spacing_m
  bool has_lead = false;         // config.lead_head
  LeadEstimate lead;
};

// The config stored in a checkpoint (throws model::CheckpointError-derived std::runtime_error).
WorldRftConfig CheckpointConfig(const std::string& checkpoint_path);

class WorldRftPolicy {
 public:
  // Loads a checkpoint (model/checkpoint.h); num_threads > 0 sets torch's intra-op threads.
  static std::unique_ptr<WorldRftPolicy> Load(const std::string& checkpoint_path,
                                              const CameraLayout& layout, int num_threads = 0);
  ~WorldRftPolicy();

  // views_rgb: one image per layout view, view_height_px x view_width_px x 3 uint8, rows top
  // first. Throws std::invalid_argument when the count does not match the layout.
  // A checkpoint with previous_frame_input also reads the views of the previous Plan() since
  // BeginEpisode() (none at an episode's first plan).
  WorldRftPlan Plan(const std::vector<const uint8_t*>& views_rgb, const EgoStatusInput& ego);
  // Forgets the previous frame: the next Plan() is an episode's first.
  void BeginEpisode();
  const WorldRftConfig& config() const;

 private:
  struct Impl;
  explicit WorldRftPolicy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wrft::model
