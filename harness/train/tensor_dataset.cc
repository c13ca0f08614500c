#include "harness/train/tensor_dataset.h"

#include <cmath>
#include <filesystem>

#include "harness/train/lead_label.h"

namespace wrft::train {

namespace fs = std::filesystem;

TensorDataset LoadTensorDatasets(const std::vector<std::string>& dirs, int val_every) {
  if (dirs.empty()) throw DatasetError("no dataset folder given");
  std::vector<TensorDataset> parts;
  for (const std::string& d : dirs) {
    parts.push_back(LoadTensorDataset(d, val_every));
    const DatasetIndex& a = parts.front().index;
    const DatasetIndex& b = parts.back().index;
    if (!(a.shape == b.shape) || a.rig != b.rig || a.rig_scale != b.rig_scale)
      throw DatasetError(d + ": shape or rig differs from " + dirs.front() + "'s");
  }
  if (parts.size() == 1) return std::move(parts.front());
  TensorDataset d;
  d.index = parts.front().index;
  std::vector<torch::Tensor> rgb, sem, depth, ego, plan, path, mask, lead, next;
  int64_t offset = 0;
  for (TensorDataset& p : parts) {
    rgb.push_back(p.rgb);
    sem.push_back(p.semantic_q);
    depth.push_back(p.log_depth_q);
    ego.push_back(p.ego_status);
    plan.push_back(p.plan);
    path.push_back(p.path);
    mask.push_back(p.path_mask);
    lead.push_back(p.lead);
    next.push_back(torch::where(p.next >= 0, p.next + offset, p.next));
    d.scenario.insert(d.scenario.end(), p.scenario.begin(), p.scenario.end());
    for (int64_t id : p.train_ids) d.train_ids.push_back(id + offset);
    for (int64_t id : p.val_ids) d.val_ids.push_back(id + offset);
    offset += p.size();
  }
  d.rgb = torch::cat(rgb);
  d.semantic_q = torch::cat(sem);
  d.log_depth_q = torch::cat(depth);
  d.ego_status = torch::cat(ego);
  d.plan = torch::cat(plan);
  d.path = torch::cat(path);
  d.path_mask = torch::cat(mask);
  d.lead = torch::cat(lead);
  d.next = torch::cat(next);
  return d;
}

TensorDataset LoadTensorDataset(const std::string& dir, int val_every) {
  TensorDataset d;
  d.index = ReadIndex(dir);
  const DatasetShape& sh = d.index.shape;
  const int64_t S = d.index.TotalSamples();
  if (S == 0) throw DatasetError(dir + ": the dataset holds no samples");
  const int64_t V = sh.views, H = sh.height_px, W = sh.width_px, qh = sh.QuarterHeight(),
                qw = sh.QuarterWidth(), T = sh.traj_points, N = sh.path_points;
  d.rgb = torch::empty({S, V, H, W, 3}, torch::kUInt8);
  d.semantic_q = torch::empty({S, V, qh, qw}, torch::kUInt8);
  d.log_depth_q = torch::empty({S, V, qh, qw}, torch::kFloat);
  d.ego_status = torch::zeros({S, 5}, torch::kFloat);
  d.plan = torch::empty({S, T, 3}, torch::kFloat);
  d.path = torch::empty({S, N, 2}, torch::kFloat);
  d.path_mask = torch::empty({S, N}, torch::kFloat);
  d.lead = torch::zeros({S, 4}, torch::kFloat);
  d.next = torch::empty({S}, torch::kLong);
  int64_t at = 0;
  for (const ShardEntry& e : d.index.shards) {
    const std::string path = (fs::path(dir) / e.file).string();
    uint64_t checksum = 0;
    const std::vector<Sample> samples = ReadShard(path, sh, &checksum);
    if (checksum != e.checksum)
      throw DatasetError(path + ": checksum differs from index.json's (file replaced or corrupt)");
    if (static_cast<int>(samples.size()) != e.samples) {
      throw DatasetError(path + ": holds " + std::to_string(samples.size()) +
                         " samples, index.json says " + std::to_string(e.samples));
    }
    const int64_t base = at;
    for (const Sample& s : samples) {
      std::memcpy(d.rgb[at].data_ptr<uint8_t>(), s.rgb.data(), s.rgb.size());
      std::memcpy(d.semantic_q[at].data_ptr<uint8_t>(), s.semantic_q.data(), s.semantic_q.size());
      std::memcpy(d.log_depth_q[at].data_ptr<float>(), s.log_depth_q.data(),
                  s.log_depth_q.size() * sizeof(float));
      std::memcpy(d.plan[at].data_ptr<float>(), s.plan.data(), s.plan.size() * sizeof(float));
      std::memcpy(d.path[at].data_ptr<float>(), s.path.data(), s.path.size() * sizeof(float));
      for (int64_t i = 0; i < N; ++i) d.path_mask[at][i] = static_cast<float>(s.path_mask[i]);
      const LeadLabel lead = LeadOf(s);
      float* lead_row = d.lead[at].data_ptr<float>();
      lead_row[0] = lead.present ? 1.0f : 0.0f;
      lead_row[1] = lead.gap_m;
      lead_row[2] = lead.speed_mps;
      lead_row[3] = lead.speed_known ? 1.0f : 0.0f;
      d.ego_status[at][s.command] = 1.0;
      d.ego_status[at][3] = s.speed_mps;
      d.ego_status[at][4] = s.accel_mps2;
      d.next[at] = s.next < 0 ? -1 : base + s.next;
      d.scenario.push_back(e.scenario_index);
      const bool val = val_every > 0 && e.scenario_index % val_every == val_every - 1;
      (val ? d.val_ids : d.train_ids).push_back(at);
      ++at;
    }
  }
  if (d.train_ids.empty()) throw DatasetError(dir + ": no training samples outside the validation split");
  return d;
}

namespace {
torch::Tensor ImagesOf(const TensorDataset& d, const torch::Tensor& ids) {
  return d.rgb.index_select(0, ids).permute({0, 1, 4, 2, 3}).to(torch::kFloat).div_(255.0);
}
}  // namespace

model::PlanInputs BatchInputs(const TensorDataset& d, const torch::Tensor& ids,
                              bool previous_frame) {
  model::PlanInputs in;
  in.images = ImagesOf(d, ids);
  if (previous_frame) {
    // At an episode's first tick PreviousIds gives the sample itself: a zero difference, as
    // when driving.
    in.images = model::StackPreviousFrame(in.images, ImagesOf(d, PreviousIds(d, ids)));
  }
  in.ego_status = d.ego_status.index_select(0, ids);
  return in;
}

torch::Tensor PreviousIds(const TensorDataset& d, const torch::Tensor& ids) {
  // The inverse of `next`: the sample whose next tick is this one.
  const torch::Tensor has_next = d.next >= 0;
  const torch::Tensor from = torch::arange(d.size(), torch::kLong).masked_select(has_next);
  torch::Tensor previous = torch::full({d.size()}, -1, torch::kLong);
  previous.index_put_({d.next.masked_select(has_next)}, from);
  const torch::Tensor p = previous.index_select(0, ids);
  return torch::where(p >= 0, p, ids);
}

model::PlanTargets BatchTargets(const TensorDataset& d, const torch::Tensor& ids) {
  model::PlanTargets t;
  t.traj = d.plan.index_select(0, ids);
  t.path = d.path.index_select(0, ids);
  t.path_mask = d.path_mask.index_select(0, ids);
  t.lead = d.lead.index_select(0, ids);
  t.semantic = d.semantic_q.index_select(0, ids).flatten(0, 1).to(torch::kLong);
  return t;
}

torch::Tensor NextIds(const TensorDataset& d, const torch::Tensor& ids) {
  const torch::Tensor next = d.next.index_select(0, ids);
  return torch::where(next >= 0, next, ids);
}

void CheckDatasetFitsConfig(const TensorDataset& d, const model::WorldRftConfig& c,
                            const std::string& dir) {
  if (d.index.rig != c.rig || std::abs(d.index.rig_scale - c.rig_scale) > 1e-12 ||
      d.index.shape.traj_points != c.traj_points || d.index.shape.path_points != c.path_points ||
      d.index.shape.path_spacing_m != c.path_spacing_m) {
    throw DatasetError(dir + ": recorded with rig " + d.index.rig + " at scale " +
                       std::to_string(d.index.rig_scale) + ", " +
                       std::to_string(d.index.shape.traj_points) + " poses and " +
                       std::to_string(d.index.shape.path_points) +
                       " path points; the model config wants rig " + c.rig + " at scale " +
                       std::to_string(c.rig_scale) + ", " + std::to_string(c.traj_points) +
                       " poses and " + std::to_string(c.path_points) +
                       " path points (collect again with --config)");
  }
}

}  // namespace wrft::train
