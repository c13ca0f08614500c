// `wrft train` (imitation) and `wrft train-geometry` (the geometry prior on rendered depth).
#include "harness/cli/train_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "harness/train/average.h"
#include "harness/train/imitation.h"
#include "harness/train/rft.h"

namespace wrft::harness {

namespace {

// torchrun's conventions as flags (the environment is read when they are not given).
void AddDistributedFlags(CLI::App* c, train::DistributedOptions* d) {
  c->add_option("--rank", d->rank, "This process's rank (default: RANK, else 0)");
  c->add_option("--world-size", d->world_size, "Processes in the job (default: WORLD_SIZE, else 1)");
  c->add_option("--master", d->master,
                "Rank 0's ADDR:PORT (default: MASTER_ADDR:MASTER_PORT, else 127.0.0.1:29500)");
  c->add_option("--dist-timeout", d->timeout_s,
                "Seconds a rank waits for the others before failing (120)");
}

}  // namespace

std::function<int()> AddTrainCommand(CLI::App& app) {
  auto o = std::make_shared<train::TrainOptions>();
  CLI::App* c = app.add_subcommand("train", "Imitation training of WorldRFT on a collected dataset");
  c->add_option("--data", o->data_dirs, "Dataset folder(s) (wrft collect; several: aggregated)")
      ->required();
  c->add_option("--config", o->config, "tiny (default), paper or a config YAML");
  c->add_option("--init", o->init_path, "Start from this checkpoint's weights (e.g. a DAgger round)");
  c->add_option("--geometry", o->geometry_path, "Pretrained geometry encoder (wrft train-geometry)");
  c->add_option("--out", o->out_path, "Checkpoint to write (curves beside it)")->required();
  c->add_option("--steps", o->steps, "Optimizer steps (2000)");
  c->add_option("--batch", o->batch, "Batch size (16)");
  c->add_option("--lr", o->lr, "Peak learning rate (1e-3)");
  c->add_option("--warmup", o->warmup_steps, "Linear warm-up steps (100)");
  c->add_option("--backbone-lr-multiplier", o->backbone_lr_multiplier,
                "The image backbone's learning rate as a fraction of --lr (0.1, LAW's; 1: the "
                "same, e.g. for weights a new input adds to its stem)")
      ->check(CLI::Range(1e-6, 10.0));
  c->add_option("--seed", o->seed, "Seed of the initialisation and the batches");
  c->add_option("--speed-change-weight", o->speed_change_weight,
                "Weigh the trajectory term of frames where the expert brakes or sets off up to "
                "1 + this (0: the paper's loss; docs/worldrft.md)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--turn-weight", o->turn_weight,
                "Weigh the trajectory term of frames where the expert turns or follows a curve up "
                "to 1 + this more (0: none; adds to --speed-change-weight; docs/worldrft.md)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--cross-track-weight", o->cross_track_weight,
                "Add this x the plan's and path's mean cross-track error (the part across the "
                "expert's direction) to their L1 (0: the paper's loss; docs/worldrft.md)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--trainable", o->trainable,
                "Which parameters train: all (default), or a comma list of encoder and top-level "
                "module names, e.g. encoder,lead_head; the rest keep --init's values");
  c->add_option("--threads", o->threads, "Torch intra-op threads (0: every core)");
  c->add_option("--checkpoint-every", o->checkpoint_every, "Steps between checkpoints (250)");
  c->add_flag("--resume", o->resume, "Continue from --out's checkpoint (same result as uninterrupted)");
  c->add_option("--log-every", o->log_every, "Steps between progress lines and curve rows (10)");
  c->add_option("--stop-after", o->stop_after,
                "Stop after this step, the schedule still spanning --steps (resume later)");
  c->add_option("--micro-batches", o->micro_batches,
                "Forward / backward passes per rank per step, the batch split evenly (1)");
  AddDistributedFlags(c, &o->distributed);
  return [c, o]() -> int { return *c ? train::RunTrain(*o, std::cout) : -1; };
}

std::function<int()> AddTrainGeometryCommand(CLI::App& app) {
  auto o = std::make_shared<train::GeometryTrainOptions>();
  CLI::App* c = app.add_subcommand(
      "train-geometry", "Pretrain wrft's geometry encoder on the dataset's rendered depth");
  c->add_option("--data", o->data_dir, "Dataset folder (wrft collect)")->required();
  c->add_option("--config", o->config, "Model config (its geometry_dim, rig)");
  c->add_option("--out", o->out_path, "Geometry encoder file to write")->required();
  c->add_option("--steps", o->steps, "Optimizer steps (1000)");
  c->add_option("--batch", o->batch, "Batch size (16)");
  c->add_option("--lr", o->lr, "Learning rate (1e-3)");
  c->add_option("--seed", o->seed, "Seed");
  c->add_option("--threads", o->threads, "Torch intra-op threads (0: every core)");
  return [c, o]() -> int { return *c ? train::RunTrainGeometry(*o, std::cout) : -1; };
}

namespace {

// train-variance and train-lead: one head of a checkpoint fitted, everything else unchanged.
std::shared_ptr<train::VarianceFitOptions> AddHeadFitOptions(CLI::App* c) {
  auto o = std::make_shared<train::VarianceFitOptions>();
  c->add_option("--data", o->data_dirs, "Dataset folder(s) (wrft collect)")->required();
  c->add_option("--init", o->init_path, "The checkpoint whose head is fitted")->required();
  c->add_option("--out", o->out_path, "Checkpoint to write")->required();
  c->add_option("--steps", o->steps, "Optimizer steps (500)");
  c->add_option("--batch", o->batch, "Batch size (32)");
  c->add_option("--lr", o->lr, "Learning rate (1e-3)");
  c->add_option("--seed", o->seed, "Seed of the batches");
  c->add_option("--threads", o->threads, "Torch intra-op threads (0: every core)");
  return o;
}

}  // namespace

std::function<int()> AddTrainVarianceCommand(CLI::App& app) {
  CLI::App* c = app.add_subcommand(
      "train-variance",
      "Fit an imitation checkpoint's variance head (RFT's sampling spread); nothing else changes");
  auto o = AddHeadFitOptions(c);
  return [c, o]() -> int { return *c ? train::RunTrainVariance(*o, std::cout) : -1; };
}

std::function<int()> AddTrainLeadCommand(CLI::App& app) {
  CLI::App* c = app.add_subcommand(
      "train-lead",
      "Fit a checkpoint's lead head (what leadstop: reads) to its own features; nothing else "
      "changes, so it plans as before");
  auto o = AddHeadFitOptions(c);
  return [c, o]() -> int { return *c ? train::RunTrainLead(*o, std::cout) : -1; };
}

std::function<int()> AddRftCommand(CLI::App& app) {
  auto o = std::make_shared<train::RftOptions>();
  CLI::App* c = app.add_subcommand(
      "rft", "GRPO fine-tuning in the simulator (collision reward on closed-loop states)");
  c->add_option("--init", o->init_path, "Imitation checkpoint (also the KL reference)")->required();
  c->add_option("--suite", o->suite, "Suite whose scenarios give the states (navtrain)");
  c->add_option("--out", o->out_path, "Checkpoint to write (curves beside it)")->required();
  c->add_option("--iterations", o->iterations, "GRPO updates (100)");
  c->add_option("--states", o->states_per_iteration, "Closed-loop states per update (64)");
  c->add_flag("--reactive", o->reactive,
              "Reactive traffic; each sample rewarded against its own SUMO fork (G + 1 forks per state)");
  c->add_option("--states-per-episode", o->states_per_episode,
                "States kept per episode, evenly spaced over its windows (16)");
  c->add_option("--epochs", o->epochs, "Passes over each update's groups (2)");
  c->add_flag("--offroad-reward", o->offroad_reward,
              "A sample also costs -1 from the first point its box leaves the drivable area (not "
              "the paper's; non-reactive only; docs/worldrft.md)");
  c->add_option("--offroad-weight", o->offroad_weight,
                "With --offroad-reward: a point off the drivable area costs -this (1); combined "
                "with the collision reward by their minimum, so a collision still costs 1");
  c->add_option("--progress-reward", o->progress_reward,
                "Add this x each sample's ego progress (EP) among its group's samples that do not "
                "fail to its last point's reward (not the paper's; 0: collisions only)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--reference-across", o->reference_across,
                "Add this x the mean squared offset (m^2) of the plan from the reference plan across "
                "its path: GRPO moves the speed, the imitation policy keeps the path (0: off)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--ttc-reward", o->ttc_reward,
                "A sample also costs -this from the first point NAVSIM's time-to-collision test "
                "fails (not the paper's; non-reactive only)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--reverse-reward", o->reverse_reward,
                "A sample also costs -this from its first point more than --reverse-tolerance "
                "behind the plan's start: no backing up (not the paper's; non-reactive only)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--reverse-tolerance", o->reverse_tolerance_m,
                "With --reverse-reward: metres behind the start a point may lie (default 0.25)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--standing-forward", o->standing_forward_m,
                "Where the mean plan stands (neighbours closer than this, m), the ratios move it "
                "straight ahead, not along its jitter (not the paper's; 0: off)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--behind-start-penalty", o->behind_start_penalty,
                "Add this x the mean squared distance (m^2) by which the plan's points lie behind "
                "its start: the executed plan does not back up (not the paper's; 0: off)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--expert-anchor", o->expert_anchor,
                "Add this x the mean squared distance (m^2) of the plan from PDM-Closed's plan from "
                "the same state: the expert labels the states GRPO drives to (not the paper's; "
                "non-reactive only; 0: off)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--pdms-reward", o->pdms_reward,
                "Add this x each sample's PDMS, scored against the recorded window as the closed "
                "loop scores a plan (LQR-tracked), to its last point (not the paper's; "
                "non-reactive only; 0: off)")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--pdms-reward-only", o->pdms_reward_only,
              "With --pdms-reward: that term alone, without the per-point collision reward");
  c->add_flag("--informative-states", o->informative_states,
              "Keep first the states whose group's rewards differ, among every window of the "
              "iteration's episodes (DAPO's dynamic sampling; not the paper's; non-reactive only)");
  c->add_option("--plan-blend", o->plan_blend,
                "Drive the episodes with each plan blended across the path of the one before by "
                "this weight (what --policy worldrft runs: blended:W:path:), and reward each "
                "sample as it would be executed, blended alike (not the paper's; non-reactive "
                "only; 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  c->add_option("--plan-shape", o->plan_shape,
                "Drive the episodes with each plan shaped across its path for the LQR tracker in "
                "this many steps (what --policy worldrft runs: tracked:N:), and score each "
                "sample shaped alike in the PDMS term (not the paper's; non-reactive only; 0: off)")
      ->check(CLI::Range(0, 10));
  c->add_option("--lateral-spread", o->lateral_spread,
                "Also shift each sample sideways by N(0, this^2) m, reached over the first 2 s "
                "(with --offroad-reward: plans nearer to and further from the road's edge; needs "
                "--along-plan-ratio)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--std-floor", o->std_floor,
                "Floor on a group's reward std in the group-relative rewards (0: the paper's); "
                "with --progress-reward, keeps small progress differences small")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--at-fault-reward", o->at_fault_reward,
              "Reward only overlaps NAVSIM would blame the ego for (not while it stands, not from "
              "behind); default: every overlap, the paper's");
  c->add_option_function<std::string>(
       "--exploration",
       [o](const std::string& v) {
         if (v != "points" && v != "steps") {
           throw CLI::ValidationError("--exploration", "'" + v + "': expected points or steps");
         }
         o->step_noise = v == "steps";
       },
       "How samples are drawn: points (each point its own Gaussian, the paper's; default) or "
       "steps (Gaussian steps between points, summed: temporally correlated plans)");
  c->add_option("--speed-spread", o->speed_spread,
                 "Also drive each sample along the mean plan's path at 1 + N(0, this^2) times its "
                 "speed: samples that brake or hurry (0: the paper's samples; docs/worldrft.md)")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--along-plan-ratio", o->along_plan_ratio,
              "Ratios from each point's marginal along the plan: the objective moves the mean "
              "plan only in speed (not the paper's; docs/worldrft.md)");
  c->add_flag("--exact-retime", o->exact_retime,
              "Re-time the --speed-spread samples exactly along the mean plan's path (needs "
              "--along-plan-ratio; docs/worldrft.md)");
  c->add_flag("--reference-heading", o->reference_heading,
              "The reference term also holds the plan's headings to the reference policy's "
              "(the Gaussian covers x, y only; docs/worldrft.md)");
  c->add_flag("--tune-encoder", o->tune_encoder,
              "Fine-tune the perception encoder too (default: GRPO moves the planner only)");
  c->add_option("--lr", o->lr, "Learning rate (3e-6, the paper's)");
  c->add_option("--seed", o->seed, "Seed of the scenario draw and the samples");
  c->add_option("--threads", o->threads, "Torch intra-op threads (0: every core)");
  c->add_option("--checkpoint-every", o->checkpoint_every, "Iterations between checkpoints (10)");
  c->add_option("--limit", o->limit, "Only the first N scenarios of the suite");
  c->add_flag("--resume", o->resume, "Continue from --out's checkpoint");
  AddDistributedFlags(c, &o->distributed);
  c->add_flag("--rank-checkpoints", o->rank_checkpoints,
              "Ranks > 0 also write <out>.rank<r>.ckpt (to check that replicas agree)");
  return [c, o]() -> int { return *c ? train::RunRft(*o, std::cout) : -1; };
}

std::function<int()> AddAverageCommand(CLI::App& app) {
  auto o = std::make_shared<train::AverageOptions>();
  CLI::App* c = app.add_subcommand(
      "average", "Average checkpoints of one architecture (e.g. RFT seeds) into one");
  c->add_option("inputs", o->inputs, "Checkpoints to average (at least two)")->required();
  c->add_option("--out", o->out_path, "Checkpoint to write")->required();
  c->add_option("--best", o->best,
                "Average only the K inputs with the highest validation PDMS (needs --validation)");
  c->add_option("--validation", o->validation_runs,
                "One `wrft run` folder per input, in their order, of one suite (e.g. navval)");
  return [c, o]() -> int { return *c ? train::RunAverage(*o, std::cout) : -1; };
}

}  // namespace wrft::harness
