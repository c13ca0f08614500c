// Semantic classes of the renderer's label image, with the palette used to colour it. The model's
// semantic head predicts these same ids.
#pragma once

#include <array>
#include <cstdint>

namespace wrft::render {

enum class SemanticClass : uint8_t {
  kRoad = 0,
  kLaneMarking = 1,
  kSidewalk = 2,
  kTerrain = 3,
  kVehicle = 4,
  kPedestrian = 5,
  kCyclist = 6,
  kTrafficLight = 7,
  kBuilding = 8,
  kVegetation = 9,
  kPole = 10,
  kSky = 11,
};
inline constexpr int kNumSemanticClasses = 12;

inline constexpr std::array<const char*, kNumSemanticClasses> kSemanticNames = {
    "road",    "lane_marking",  "sidewalk", "terrain",    "vehicle", "pedestrian",
    "cyclist", "traffic_light", "building", "vegetation", "pole",    "sky"};

// RGB per class (Cityscapes-like colours).
inline constexpr std::array<std::array<uint8_t, 3>, kNumSemanticClasses> kSemanticPalette = {{
    {128, 64, 128},
    {255, 255, 255},
    {244, 35, 232},
    {152, 251, 152},
    {0, 0, 142},
    {220, 20, 60},
    {119, 11, 32},
    {250, 170, 30},
    {70, 70, 70},
    {107, 142, 35},
    {153, 153, 153},
    {70, 130, 180},
}};

}  // namespace wrft::render
