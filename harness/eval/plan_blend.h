// Blending a new plan with the previous one (a temporal ensemble of a closed-loop planner's own
// outputs). Both plans are in the ego frame at their planning times; X_W_previous_ego and
// X_W_ego are the ego's poses then and now, dt_s = now - then (> 0).
#pragma once

#include <limits>

#include "core/pose2.h"
#include "core/trajectory.h"

namespace wrft::harness {

enum class PlanBlendMode {
  // Each new point moves by w towards the previous plan's pose at the same absolute time; a
  // point beyond the previous plan's horizon keeps its own pose.
  kTime,
  // Each new point moves by w towards its perpendicular foot on the previous plan's path (the
  // previous ego position, then its points, the last segment extended), its heading by w towards
  // the previous plan's heading there: the lateral part only, so how far along each point lies
  // (the new speed profile) stays the new plan's and braking is never delayed.
  kPath,
};

struct PlanBlendOptions {
  double weight_previous = 0.5;  // w in [0, 1]; 0 leaves the new plan as it is
  PlanBlendMode mode = PlanBlendMode::kPath;
  // kPath only: > 0 gates the weight by how far apart the paths lie. A point d across from the
  // previous path moves by w x exp(-(d / gate_scale_m)^2) of d: small disagreements (noise) are
  // blended, large ones (a turn the previous plan did not take) pass. 0: no gate.
  double gate_scale_m = 0.0;
};

// The blended plan (the new plan's times). A previous plan that is empty, not finite or older
// than its own horizon (dt_s past its last point), or a path with no segment of length, leaves
// new_plan as it is; so does an invalid new_plan (the caller brakes on it).
Trajectory BlendWithPreviousPlan(const Trajectory& new_plan_ego, const Trajectory& previous_plan,
                                 const Pose2& X_W_previous_ego, const Pose2& X_W_ego, double dt_s,
                                 const PlanBlendOptions& options);

// The plan a closed-loop planner executed last, as a plan made now blends with it: the plan (in
// its own ego frame), where the ego stood then and stands now, and the time between (s). An empty
// plan and dt_s = 0 (nothing to blend with) at an episode's first tick.
struct PreviousPlan {
  Trajectory plan;
  Pose2 X_W_previous_ego, X_W_ego;
  double dt_s = 0.0;
};

// BlendWithPreviousPlan with the previous plan's fields.
Trajectory BlendWithPreviousPlan(const Trajectory& new_plan_ego, const PreviousPlan& previous,
                                 const PlanBlendOptions& options);

// A closed-loop planner's blend: each plan blended with the one executed before it and kept as
// the one executed now. A plan at a time not after the last one's starts a new episode (it is
// not blended).
class PlanBlender {
 public:
  explicit PlanBlender(const PlanBlendOptions& options) : options_(options) {}
  // The plan made at time_s from X_W_ego, blended; *used (if given) is what it was blended with.
  Trajectory Blend(const Trajectory& new_plan_ego, const Pose2& X_W_ego, double time_s,
                   PreviousPlan* used = nullptr);

 private:
  PlanBlendOptions options_;
  Trajectory previous_plan_;
  Pose2 previous_X_W_ego_;
  double previous_time_s_ = std::numeric_limits<double>::infinity();
};

// The new plan moved across the path of a guide plan made at the same time and pose (another
// policy's plan of the same tick; an output ensemble): kPath's rule with the guide's path from
// the ego origin, whatever options.mode says; its weight_previous is the guide's weight. An
// empty, invalid or standing guide, or an invalid new_plan, leaves new_plan as it is.
Trajectory BlendWithGuidePlan(const Trajectory& new_plan_ego, const Trajectory& guide_plan_ego,
                              const PlanBlendOptions& options);

}  // namespace wrft::harness
