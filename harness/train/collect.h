// `wrft collect`: closed-loop demonstrations. A driver policy (the privileged expert, or the
// learner for DAgger) drives every scenario of a suite; at every planning tick the views are
// rendered at the model's resolution and recorded with the labelling expert's plan, the spatial
// path ground truth, the ego status, the command and the agent futures (docs/dataset.md).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "core/pose2.h"

namespace wrft::train {

struct CollectOptions {
  std::string suite = "navtrain";
  std::string policy = "pdm-closed";  // who drives
  std::string label;                  // who labels ("" = the driver itself)
  double mixing = 0.5;   // DAgger beta: probability that the label expert drives a tick
  std::string config = "tiny";  // the model config whose rig and resolution are recorded
  std::string out_dir;
  int jobs = 1;
  std::string shard;  // "i/n"
  bool resume = false;
  int limit = 0;
  uint64_t seed = 0;  // the mixing coin's seed
  std::string self_exe;
};

// Returns the process exit code (0: every scenario recorded).
int RunCollect(const CollectOptions& options, std::ostream& out);

// Spatial-path ground truth (docs/worldrft.md): the ego's future path (world poses from the
// tick on), extended along the route centreline where it is shorter than N x spacing, resampled
// at arc length (i + 1) x spacing in the ego frame at the tick. mask[i] = 0 where neither exists.
// future_world: the ego's positions from the tick on (10 Hz); route_world: the route centreline.
void SpatialPathTarget(const Pose2& X_W_ego, const std::vector<Point2>& future_world,
                       const std::vector<Point2>& route_world, int n, double spacing_m,
                       std::vector<float>* path_ego, std::vector<uint8_t>* mask);

}  // namespace wrft::train
