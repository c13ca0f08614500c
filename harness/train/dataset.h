// harness/train/: data collection, imitation training, geometry pretraining and GRPO fine-tuning
// in the simulator. This header is the demonstration dataset that `wrft collect` writes and the
// trainers read (docs/dataset.md): one shard file per episode plus an index.json, each shard with
// an FNV-1a checksum that the index repeats. No torch here: the trainers turn samples into tensors.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/fnv1a.h"

namespace wrft::train {

inline constexpr int kDatasetFormatVersion = 1;
inline constexpr int kFutureSteps = 41;  // agent futures at 0.1 s over 0 .. 4 s

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The shapes every sample of a dataset shares.
struct DatasetShape {
  int views = 1;           // V: model input views (navsim: 1 stitched view)
  int height_px = 64;      // H of a view
  int width_px = 256;      // W of a view
  int traj_points = 8;     // T poses at 0.5 s
  int path_points = 50;    // N points at path_spacing_m
  double path_spacing_m = 2.0;
  int QuarterHeight() const { return (height_px + 3) / 4; }
  int QuarterWidth() const { return (width_px + 3) / 4; }
  bool operator==(const DatasetShape& o) const;
};

// One agent's future in the ego frame at the tick: box centre x, y (m) and yaw (rad).
struct AgentFuture {
  uint8_t cls = 0;  // core AgentClass
  float length_m = 0, width_m = 0;
  std::vector<uint8_t> present;  // [kFutureSteps] 1 where the agent exists at that step
  std::vector<float> pose;       // [kFutureSteps, 3] ego frame at the tick
};

// One planning tick.
struct Sample {
  int32_t scenario_index = 0;  // index of the scenario in the suite
  int32_t step = 0;            // 0.1 s steps since the episode start
  float time_s = 0;
  int32_t next = -1;  // index (in this shard) of the next tick's sample, -1 at the episode's end
  uint8_t command = 1;  // 0 left, 1 straight, 2 right
  float speed_mps = 0, accel_mps2 = 0;
  std::vector<float> plan;          // [T, 3] the label: expert plan, ego frame (x, y m, yaw rad)
  std::vector<float> path;          // [N, 2] spatial path ground truth, ego frame, m
  std::vector<uint8_t> path_mask;   // [N] 1 where the path exists
  std::vector<uint8_t> rgb;         // [V, H, W, 3] the rendered views, rows top first
  std::vector<uint8_t> semantic_q;  // [V, H/4, W/4] class id of each 4 x 4 block's centre pixel
  std::vector<float> log_depth_q;   // [V, H/4, W/4] mean log depth (m) per 4 x 4 block, NaN where
                                    // under half of its pixels have a surface
  std::vector<AgentFuture> agents;  // the RFT reward's futures (the non-reactive recording)
};

// Checks a sample against the shape; throws DatasetError naming `where` and the field.
void ValidateSample(const Sample& s, const DatasetShape& shape, const std::string& where);

// One episode's samples in a file: written to path.tmp and renamed. Returns the FNV-1a 64 checksum
// of the file's payload (also stored in its trailer).
uint64_t WriteShard(const std::string& path, const DatasetShape& shape,
                    const std::vector<Sample>& samples);
// Reads and checks (magic, version, shape, checksum, every sample's sizes and values).
std::vector<Sample> ReadShard(const std::string& path, const DatasetShape& shape,
                              uint64_t* checksum = nullptr);

struct ShardEntry {
  std::string file;  // relative to the dataset folder
  int scenario_index = 0;
  std::string scenario;
  int samples = 0;
  uint64_t checksum = 0;
};

struct DatasetIndex {
  int format_version = kDatasetFormatVersion;
  DatasetShape shape;
  std::string suite, policy, label, rig, git_revision;
  double rig_scale = 0;
  double mixing = 1.0;  // probability that the labelling expert drove a tick (DAgger's beta)
  std::vector<uint64_t> seeds;
  std::vector<ShardEntry> shards;
  int TotalSamples() const;
};

void WriteIndex(const std::string& dir, const DatasetIndex& index);
// Throws DatasetError naming the file and the field.
DatasetIndex ReadIndex(const std::string& dir);

// FNV-1a 64 of a byte range, continuing from `hash` (core/fnv1a.h).
using ::wrft::Fnv1a64;

}  // namespace wrft::train
