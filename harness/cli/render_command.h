// `wrft render`: debug frames of a scenario at a time: RGB, colour-mapped depth, palette
// semantics per camera, a labelled mosaic, optionally a top-down view.
#pragma once

#include <iosfwd>
#include <string>

namespace wrft::harness {

struct RenderCommandOptions {
  std::string scenario;  // a scenario file, or a scenario's name in `suite`
  std::string suite;     // a suite name or file; empty: navmini, hard and smoke are searched
  double time_s = 3.0;
  std::string rig = "navsim";
  double scale = 0.0;  // overrides the rig's scale when > 0
  std::string out_dir;
  bool bev = false;
  bool randomize_lighting = false;
};

int RunRenderCommand(const RenderCommandOptions& options, std::ostream& out);

}  // namespace wrft::harness
