// Reading and writing scoring scenes and plans as JSON (format: docs/scene-format.md). Errors name
// the file, the JSON path and what was expected, e.g.
//   "scene.json: map.lanes[2].width: expected a number, got string".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "scoring/scene.h"

namespace wrft::scoring {

class SceneFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses scene JSON text; `source` names the file in errors. Fills missing lane polygons from
// centerline + width, missing road-segment polygons from their lanes, and indexes lanes.
ScoringScene ParseSceneJson(const std::string& text, const std::string& source);
ScoringScene LoadSceneFile(const std::string& path);
std::string SceneToJson(const ScoringScene& scene);

// A plan: {"poses": [[x, y, yaw], ...], "interval": 0.5} (ego frame, t = (i + 1) * interval) or
// {"points": [[t, x, y, yaw], ...]}. The plan is not validated here: the scorer marks an invalid
// plan invalid with its reason.
Trajectory ParseTrajectoryJson(const std::string& text, const std::string& source);
// One plan per non-empty line (JSON lines).
std::vector<Trajectory> ParseTrajectoryJsonLines(const std::string& text,
                                                 const std::string& source);

}  // namespace wrft::scoring
