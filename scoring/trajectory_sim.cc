// Reference upsampling and proposal simulation.
#include "scoring/trajectory_sim.h"

#include <cmath>

namespace wrft::scoring {

SimState InitialSimState(const EgoState& ego) {
  SimState s;
  s.x_m = ego.X_W_rear_axle.x;
  s.y_m = ego.X_W_rear_axle.y;
  s.heading_rad = ego.X_W_rear_axle.yaw_rad;
  s.vx_mps = ego.velocity_body_mps.x;
  s.vy_mps = ego.velocity_body_mps.y;
  s.ax_mps2 = ego.acceleration_body_mps2.x;
  s.ay_mps2 = ego.acceleration_body_mps2.y;
  s.steering_angle_rad = ego.steering_angle_rad;
  s.yaw_rate_radps = ego.yaw_rate_radps;
  s.yaw_accel_radps2 = ego.yaw_accel_radps2;
  return s;  // steering rate 0: NAVSIM's ego state has none
}

std::vector<Pose2> BuildReferencePoses(const EgoState& ego, const Trajectory& traj_ego,
                                       int num_states, double dt_s) {
  // Knots: t = 0 at the ego, then the plan's poses in world with unwrapped headings.
  std::vector<double> t{0.0};
  std::vector<Pose2> knots{ego.X_W_rear_axle};
  for (const TrajectoryPoint& p : traj_ego.points()) {
    Pose2 X_W = EgoToWorld(ego.X_W_rear_axle, Pose2{p.x_m, p.y_m, p.yaw_rad});
    X_W.yaw_rad = knots.back().yaw_rad + WrapAngle(X_W.yaw_rad - knots.back().yaw_rad);
    t.push_back(p.t_s);
    knots.push_back(X_W);
  }
  std::vector<Pose2> out;
  out.reserve(num_states);
  size_t seg = 0;
  for (int i = 0; i < num_states; ++i) {
    const double ti = i * dt_s;
    while (seg + 2 < t.size() && t[seg + 1] < ti) ++seg;
    if (ti >= t.back()) {
      out.push_back(Pose2{knots.back().x, knots.back().y, WrapAngle(knots.back().yaw_rad)});
      continue;
    }
    const double w = (ti - t[seg]) / (t[seg + 1] - t[seg]);
    const Pose2& a = knots[seg];
    const Pose2& b = knots[seg + 1];
    out.push_back(Pose2{a.x + w * (b.x - a.x), a.y + w * (b.y - a.y),
                        WrapAngle(a.yaw_rad + w * (b.yaw_rad - a.yaw_rad))});
  }
  return out;
}

std::vector<SimState> SimulatePlan(const EgoState& ego, const Trajectory& traj_ego, int num_states,
                                   double dt_s, const VehicleParams& vehicle,
                                   const LqrParams& params) {
  return TrackReference(InitialSimState(ego), BuildReferencePoses(ego, traj_ego, num_states, dt_s),
                        dt_s, vehicle, params);
}

}  // namespace wrft::scoring
