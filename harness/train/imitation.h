// `wrft train` (imitation: the paper's losses on a collected dataset) and `wrft train-geometry`
// (wrft's geometry encoder pretrained on the rendered depth, then frozen inside WorldRFT).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "harness/train/distributed_options.h"

namespace wrft::train {

struct TrainOptions {
  std::vector<std::string> data_dirs;  // one or more datasets (DAgger aggregates), same shape
  std::string config = "tiny";  // model/configs name or a YAML file
  std::string geometry_path;    // a train-geometry output (needed for geometry_encoder: builtin)
  std::string init_path;        // start from this checkpoint's weights (its geometry included)
  std::string out_path;         // the checkpoint; its .csv / .png beside it
  int steps = 2000;
  int batch = 16;
  // From scratch on CPU: lr 1e-3 (the paper's 5e-5 assumes pretrained backbones), backbone x 0.1
  // (LAW), AdamW weight decay 0.01, gradient clip 35, linear warm-up then cosine to 0.
  double lr = 1e-3;
  double backbone_lr_multiplier = 0.1;
  double weight_decay = 0.01;
  int warmup_steps = 100;
  double grad_clip = 35.0;
  // > 0: the trajectory term weighs each sample 1 + this * min(1, |v T - x_T| / 10 m), so frames
  // where the expert brakes or sets off count more (model::SpeedChangeWeights); 0: the paper's
  // unweighted loss.
  double speed_change_weight = 0.0;
  // > 0: also + this * min(1, |y_T| / 5 m), so frames where the expert turns or follows a curve
  // count more (model::TurnWeights; the two extras add up); 0: none.
  double turn_weight = 0.0;
  // > 0: the trajectory and path terms add this x their mean cross-track error
  // (model::PlanTargets::cross_track_extra); 0: the paper's L1.
  double cross_track_weight = 0.0;
  // Which parameters train: "all" (the default), or a comma-separated list of "encoder" (the
  // perception half, WorldRftImpl::EncoderParameters) and top-level module names (e.g.
  // "encoder,lead_head"); every other parameter keeps --init's value bit for bit. The geometry
  // prior never trains.
  std::string trainable = "all";
  uint64_t seed = 0;
  int threads = 0;  // torch intra-op threads (0: every core)
  int checkpoint_every = 250;
  int log_every = 10;
  int val_every_scenario = 20;  // every 20th scenario is held out
  bool resume = false;
  int stop_after = 0;  // > 0: stop after this step (the schedule still spans `steps`)
  // Data parallel (docs/scale-out.md): `batch` is the global batch, split into world_size x
  // micro_batches equal slices; rank r runs slices r * micro_batches .. (r + 1) * micro_batches - 1
  // (one forward / backward each) and the gradients are averaged over all slices. BatchNorm
  // statistics are per slice (PyTorch DDP without SyncBatchNorm), so one process with
  // micro_batches = W trains as W ranks with 1 do.
  int micro_batches = 1;
  DistributedOptions distributed;
};

int RunTrain(const TrainOptions& options, std::ostream& out);

struct GeometryTrainOptions {
  std::string data_dir;
  std::string config = "tiny";
  std::string out_path;
  int steps = 1000;
  int batch = 16;
  double lr = 1e-3;
  uint64_t seed = 0;
  int threads = 0;
  bool resume = false;
};

int RunTrainGeometry(const GeometryTrainOptions& options, std::ostream& out);

// `wrft train-variance`: fits the variance head of an imitation checkpoint (which imitation's
// losses never train) by the Gaussian NLL of the expert's plan (x, y per point) under the
// model's own mean, detached. Every other parameter and buffer stays the checkpoint's bit for
// bit, so the mean plan (what the policy drives) does not change; GRPO then samples with the
// spread the imitation error has instead of the head's untrained midpoint.
struct VarianceFitOptions {
  std::vector<std::string> data_dirs;
  std::string init_path;  // the imitation checkpoint
  std::string out_path;
  int steps = 500;
  int batch = 32;
  double lr = 1e-3;
  uint64_t seed = 0;
  int threads = 0;
};

int RunTrainVariance(const VarianceFitOptions& options, std::ostream& out);

// `wrft train-lead`: fits the lead head of a checkpoint with one (config.lead_head) by its loss
// (model/losses.h, LeadLoss) on the dataset's lead labels, every other parameter and buffer the
// checkpoint's bit for bit: the plans do not read the head, so the policy drives as before, while
// `leadstop:` reads a head fitted to this checkpoint's own features (GRPO rounds and checkpoint
// averages move the features an imitation run fitted the head on, and never train the head).
// The same options as train-variance.
int RunTrainLead(const VarianceFitOptions& options, std::ostream& out);

}  // namespace wrft::train
