// AgentBox helpers: class names and box corners.
#include "core/agent_box.h"

#include <cmath>
#include <stdexcept>

namespace wrft {

namespace {
constexpr std::array<std::pair<AgentClass, const char*>, 6> kClassNames = {{
    {AgentClass::kCar, "car"},
    {AgentClass::kTruck, "truck"},
    {AgentClass::kBus, "bus"},
    {AgentClass::kBicycle, "bicycle"},
    {AgentClass::kPedestrian, "pedestrian"},
    {AgentClass::kStaticObject, "static_object"},
}};
}  // namespace

AgentClass AgentClassFromString(const std::string& name) {
  for (const auto& [cls, n] : kClassNames) {
    if (name == n) return cls;
  }
  throw std::invalid_argument("unknown agent class '" + name +
                              "'; expected one of car, truck, bus, bicycle, pedestrian, "
                              "static_object");
}

const char* AgentClassName(AgentClass cls) {
  for (const auto& [c, n] : kClassNames) {
    if (c == cls) return n;
  }
  return "unknown";
}

double AgentBox::SpeedMps() const { return std::hypot(velocity_world_mps.x, velocity_world_mps.y); }

std::array<Point2, 4> AgentBox::CornersWorld() const {
  const double hl = 0.5 * length_m, hw = 0.5 * width_m;
  return {X_W_center * Point2{hl, hw}, X_W_center * Point2{-hl, hw}, X_W_center * Point2{-hl, -hw},
          X_W_center * Point2{hl, -hw}};
}

}  // namespace wrft
