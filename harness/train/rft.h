// `wrft rft`: GRPO fine-tuning of WorldRFT inside the simulator (docs/worldrft.md). Each iteration
// drives closed-loop episodes of the current policy in SUMO to gather states; per state a group of
// G trajectories is sampled from the Gaussian head and rewarded -1 per point in collision with the
// agent futures (the non-reactive recording; with `reactive`, a SUMO fork per sample with the ego
// on it, drawn while the episode runs in reactive traffic); group-relative rewards, reverse cumulative
// advantages, the clipped objective, KL to the frozen imitation policy, the reference loss and the
// entropy bonus with the paper's coefficients.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "harness/train/distributed_options.h"
#include "harness/train/reverse_reward.h"

namespace wrft::train {

struct RftOptions {
  std::string init_path;  // the imitation checkpoint (also the frozen reference policy)
  std::string suite = "navtrain";
  std::string out_path;
  int iterations = 100;
  int states_per_iteration = 64;  // closed-loop states gathered per update
  // States kept per episode, evenly spaced over its windows (repeated when it has fewer), so an
  // iteration drives states_per_iteration / states_per_episode episodes (with
  // informative_states, the iteration's states are chosen among all of their windows).
  int states_per_episode = 16;
  int epochs = 2;                 // GRPO passes over one iteration's groups (ratio != 1 after 1)
  double lr = 3e-6;               // the paper's
  double grad_clip = 35.0;
  uint64_t seed = 0;
  int threads = 0;
  int checkpoint_every = 10;
  int limit = 0;  // only the first N scenarios of the suite
  bool resume = false;
  // Data parallel (docs/scale-out.md): the job draws one sequence of episodes per iteration and
  // rank r drives episodes r, r + W, ...; each state's group noise is seeded by its index in the
  // job, so W ranks update as one process does on the same states (tested); the GRPO gradients
  // are averaged over the ranks.
  DistributedOptions distributed;
  bool rank_checkpoints = false;  // ranks > 0 also write <out>.rank<r>.ckpt (replica checks)
  // Episodes in reactive traffic, and each sample rewarded against its own fork of it (the
  // episode's PlanForker, harness/eval/what_if.h): G + 1 forks per state (the mean plan too).
  bool reactive = false;
  // GRPO updates the planning half only (task queries, heads, refinement, variance head): the
  // perception half stays the imitation checkpoint's, so the policy, the reference and every
  // epoch share one encoder pass per state. true: every trainable parameter moves.
  bool tune_encoder = false;
  // The reward counts only the overlaps NAVSIM's at-fault rules would blame the ego for, as far as
  // they need no map (CollisionRule::kAtFault, collision_reward.h); false: every overlap, as the
  // paper and the spec say.
  bool at_fault_reward = false;
  // A sample also costs -1 from the first point where a corner of the ego box leaves the drivable
  // area (OffRoadRewards, offroad_reward.h; not the paper's): the collision reward alone rewards
  // any escape from traffic, the road's edge included. Non-reactive reward only.
  bool offroad_reward = false;
  // With offroad_reward: a point off the drivable area costs -this instead of -1. The terms are
  // combined by their minimum, so below 1 a sample that leaves the road to avoid a collision
  // scores better than one that collides, and one that stays on it better still.
  double offroad_weight = 1.0;
  // How a group's samples are drawn from the Gaussian head. false (the paper's): each point is
  // its own Gaussian around the mean plan. true: the head's spread is that of each step between
  // consecutive points, and a sample is the mean plan plus the running sum of its steps' noise:
  // temporally correlated plans (one that starts slower stays behind), whose densities, ratios and
  // KL are taken over the steps (model::StepsFromPoints; docs/worldrft.md).
  bool step_noise = false;
  // Exploration in speed: each sample is also the mean plan's path driven at 1 + z times its
  // speed, to first order (model::PlanSpeedDirection), z ~ N(0, speed_spread^2) per sample
  // (z = -1: stand still), so a group holds plans that brake or hurry along the mean's path,
  // which a spread of decimetres per point never finds. The ratios, the KL
  // and the entropy are those of that wider sampling distribution (model::ScaledPlanLogProb,
  // model::GrpoLoss); the executed plan is still the mean. 0 (default): the paper's samples.
  double speed_spread = 0.0;
  // GRPO's ratios from each point's marginal along the plan (model::AlongPlanLogProb): the
  // clipped objective moves the mean plan only along itself, in speed, while the KL and the
  // reference term hold it across. Exploration across the plan still draws the samples and
  // decides their rewards; only its noisy credit no longer steers. Not with step_noise.
  bool along_plan_ratio = false;
  // The speed samples exactly re-timed: point j at arc length (1 + z) s_j along the mean plan's
  // own polyline (model::PosesAlongPath), instead of moved by z s_j along its tangent, which on a
  // bend puts both a braking and a hurrying sample outside it. The samples' offsets across the
  // plan are then not Gaussian, so this needs along_plan_ratio (whose marginal along the plan the
  // re-timing keeps to first order) and speed_spread > 0.
  bool exact_retime = false;
  // The reference term also holds the plan's headings (the poses' third channel, which the
  // executed plan uses and no other GRPO term reads: the Gaussian is over x, y) to the reference
  // policy's: + reference_coef * mean squared heading difference (rad^2). Without it a GRPO step
  // large enough to change the speeds may turn the headings freely (model/weights/README.md,
  // stage G).
  bool reference_heading = false;
  // A progress term (not the paper's): + progress_reward * EP_g on each sample's last point, EP_g
  // its progress along the mean plan's path over the best of the group's samples that neither
  // collide nor leave the road (AddProgressRewards, progress_reward.h). 0: collisions only.
  double progress_reward = 0.0;
  // GroupRelativeRewards' floor on the group's std (model::GrpoCoefficients::std_floor): with a
  // progress term, a group where nothing collides would otherwise see its small progress
  // differences scaled to unit advantages, as large as a collision's. 0: the paper's.
  double std_floor = 0.0;
  // + reference_across * the mean squared offset of the executed plan from the reference plan
  // across the reference's path (model::AcrossPlanL2, m^2; not the paper's): the along-plan
  // ratios move the plan in speed only, but shared weights still carry it sideways; this holds
  // the path to the imitation policy's harder than the reference term (0.12 on every direction).
  double reference_across = 0.0;
  // Exploration across the plan (not the paper's): each sample also shifted w metres sideways,
  // reached over the first 2 s (model::PlanLateralDirection), w ~ N(0, lateral_spread^2) per
  // sample, so that with the off-road reward a group holds plans nearer to and further from the
  // road's edge. Needs along_plan_ratio (the ratios then add the marginal across the plan).
  double lateral_spread = 0.0;
  // A time-to-collision term (not the paper's): a sample also costs -ttc_reward from the first
  // point where NAVSIM's TTC test fails (TimeToCollisionRewards, collision_reward.h), the rewards
  // combined by their minimum, so a collision still costs -1. Non-reactive reward only.
  double ttc_reward = 0.0;
  // A no-reversing term (not the paper's): a sample also costs -reverse_reward from its first
  // point behind the plan's start (ReverseRewards, reverse_reward.h), combined by the minimum
  // like the TTC term. Non-reactive reward only. 0: off.
  double reverse_reward = 0.0;
  // How far behind the start a point may lie before it counts as reversing (m; kReverseToleranceM).
  double reverse_tolerance_m = kReverseToleranceM;
  // Where the mean plan stands (the chord between a point's neighbours shorter than this, m), the
  // direction the along-plan ratios move it along (and the speed spread's density) leans to
  // straight ahead (model::PlanSpeedDirection's standing_chord_m; not the paper's). It moves the
  // speed-spread samples too only without exact_retime, which places them along the mean's own
  // path. 0: the chord's own tangent.
  double standing_forward_m = 0.0;
  // + behind_start_penalty * the mean squared distance (m^2) by which the executed (mean) plan's
  // points lie behind its start (model::BehindStartL2; not the paper's): the reversing term prices
  // samples, and a group whose samples all back up gives it no advantage; this holds the mean
  // itself. 0: off.
  double behind_start_penalty = 0.0;
  // An expert anchor (not the paper's): + expert_anchor * the mean squared distance (m^2) of the
  // executed plan from PDM-Closed's plan from the same state, each recorded state labelled by the
  // privileged expert as DAgger labels the learner's states. The KL and the reference term hold
  // the policy to the imitation policy it started from, mistakes included; this holds it to the
  // expert on the states GRPO's own driving reaches. Non-reactive only. 0: off.
  double expert_anchor = 0.0;
  // The benchmark's score as a reward (not the paper's; SamplePdms, pdms_reward.h): + pdms_reward
  // x each sample's NAVSIM v1.1 PDMS, scored against the recorded window as the closed loop scores
  // its plan (LQR-tracked, PDM-Closed's progress reference), on its last point. Non-reactive only.
  // 0: off.
  double pdms_reward = 0.0;
  // With pdms_reward: the PDMS term alone (the per-point collision reward, and any TTC, off-road
  // or reversing term, are not added); the collision log columns are still counted.
  bool pdms_reward_only = false;
  // Informative states first (not the paper's; DAPO's dynamic sampling, by state): every tick of
  // the iteration's episodes is a candidate, its group drawn from the plan the policy made there
  // (with the seed the update uses) and rewarded; the states kept are first those whose group's
  // rewards differ (by the collision, TTC and off-road terms), evenly spaced among them, then
  // evenly spaced among the rest. A group whose samples all score the same has no advantage and
  // only dilutes the objective against the KL and reference terms. Non-reactive only. With W
  // ranks each picks states_per_iteration / W among its own episodes' windows, so unlike the
  // default W ranks do not update exactly as one process. false: the states_per_episode evenly
  // spaced windows of each episode.
  bool informative_states = false;
  // The shipped inference in the loop (not the paper's): > 0 drives the episodes with each mean
  // plan blended across the path of the plan executed before, by this weight (stage AC's
  // `blended:W:path:`, harness/eval/plan_blend.h), so the states are those the deployed policy
  // reaches; and each sample is rewarded as it would be executed, blended the same way (the
  // blend is part of the environment: the densities and ratios stay the network's own samples').
  // Non-reactive only. 0: the plain plans, as the paper's.
  double plan_blend = 0.0;
  // The shipped tracker shaping in the loop (not the paper's): > 0 drives the episodes with each
  // (blended) mean plan shaped across its path for the LQR tracker in this many steps
  // (`tracked:N:`, harness/eval/tracker_inverse.h), and the PDMS term scores each sample shaped the
  // same way. The per-point terms judge the sample's points unshaped: the shaped plan's tracked
  // motion follows those. Non-reactive only. 0: off.
  int plan_shape = 0;
};

int RunRft(const RftOptions& options, std::ostream& out);

}  // namespace wrft::train
