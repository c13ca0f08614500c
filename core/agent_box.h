// A traffic participant or static object as an oriented box in the world frame.
#pragma once

#include <array>
#include <string>

#include "core/pose2.h"

namespace wrft {

enum class AgentClass { kCar, kTruck, kBus, kBicycle, kPedestrian, kStaticObject };

// "car", "truck", ... as used in files; throws std::invalid_argument naming the valid choices.
AgentClass AgentClassFromString(const std::string& name);
const char* AgentClassName(AgentClass cls);
// NAVSIM scores a collision with a static object 0.5 instead of 0.
inline bool IsStaticClass(AgentClass cls) { return cls == AgentClass::kStaticObject; }

struct AgentBox {
  std::string id;
  AgentClass cls = AgentClass::kCar;
  Pose2 X_W_center;  // box center pose in world
  double length_m = 4.5;
  double width_m = 1.8;
  double height_m = 1.5;
  Point2 velocity_world_mps;  // (vx, vy) world frame

  double SpeedMps() const;
  // Corners in world, order front-left, rear-left, rear-right, front-right.
  std::array<Point2, 4> CornersWorld() const;
};

}  // namespace wrft
