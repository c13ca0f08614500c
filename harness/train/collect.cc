// `wrft collect`: an EpisodeObserver turns every planning tick into a dataset sample; one shard
// per episode, written when the episode ends, so an interrupted collection resumes by episode.
#include "harness/train/collect.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <random>
#include <stdexcept>

#include "harness/eval/version.h"
#include "harness/eval/episode.h"
#include "harness/eval/policy.h"
#include "harness/eval/shard.h"
#include "harness/train/dataset.h"
#include "harness/train/tick_sample.h"
#include "model/config.h"
#include "render/rig.h"
#include "scenarios/scenario_loader.h"

namespace wrft::train {

namespace fs = std::filesystem;
using harness::EpisodeObserver;
using harness::Observation;
using harness::Policy;
using harness::PolicyPlan;
using harness::TickView;

namespace {

// DAgger's mixture: at each tick the expert drives with probability beta, else the learner. The
// coin is seeded per scenario, so a collection is reproducible.
class MixedPolicy final : public Policy {
 public:
  MixedPolicy(std::unique_ptr<Policy> learner, Policy* expert, double beta, uint64_t seed)
      : learner_(std::move(learner)), expert_(expert), beta_(beta), rng_(seed) {}
  std::string Name() const override { return "mix:" + learner_->Name(); }
  bool NeedsImages() const override { return learner_->NeedsImages(); }
  bool Privileged() const override { return true; }
  const render::RigSpec* Rig() const override { return learner_->Rig(); }
  PolicyPlan Plan(const Observation& o) override {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const bool expert_drives = u(rng_) < beta_;
    // The learner sees every tick even when the expert drives it, so a learner with a frame
    // history (previous_frame_input) has the previous tick's frame, as when it drives alone.
    Observation unprivileged = o;
    if (!learner_->Privileged()) unprivileged.scene = nullptr;
    PolicyPlan learner_plan = learner_->Plan(unprivileged);
    return expert_drives ? expert_->Plan(o) : learner_plan;
  }
  void Reseed(uint64_t seed) { rng_.seed(seed); }

 private:
  std::unique_ptr<Policy> learner_;
  Policy* expert_;
  double beta_;
  std::mt19937_64 rng_;
};

uint8_t CommandIndex(DrivingCommand c) {
  return c == DrivingCommand::kLeft ? 0 : c == DrivingCommand::kRight ? 2 : 1;
}

// The frame of the model's input views: the stitched view, or each camera (padding included).
std::vector<const render::CameraFrame*> ModelViews(const render::Frames& f, bool stitched) {
  std::vector<const render::CameraFrame*> v;
  if (stitched) {
    v.push_back(&f.stitched);
  } else {
    for (const auto& c : f.cameras) v.push_back(&c);
  }
  return v;
}

// Records samples of one episode; the spatial paths are filled in at the episode's end.
class Recorder final : public EpisodeObserver {
 public:
  Recorder(const render::RigSpec& rig, const DatasetShape& shape, double traj_interval_s,
           Policy* label, int scenario_index)
      : rig_(rig),
        shape_(shape),
        traj_interval_s_(traj_interval_s),
        label_(label),
        scenario_index_(scenario_index) {}
  const render::RigSpec* Rig() const override { return &rig_; }

  void OnTick(const TickView& t) override {
    if (route_world_.empty()) route_world_ = t.route_path->points();
    Sample s;
    s.scenario_index = scenario_index_;
    s.step = t.step;
    s.time_s = static_cast<float>(t.time_s);
    const EgoState& ego = t.observation->ego;
    s.command = CommandIndex(t.observation->command);
    s.speed_mps = static_cast<float>(ego.velocity_body_mps.x);
    s.accel_mps2 = static_cast<float>(ego.acceleration_body_mps2.x);
    // The label: the driver's own plan, or the labelling expert's from the privileged scene.
    Trajectory plan = t.plan->traj_ego;
    if (label_) {
      Observation o = *t.observation;
      o.scene = t.scene;
      plan = label_->Plan(o).traj_ego;
    }
    // The label at the model's poses, t = (i + 1) x interval (PDM-Closed plans at 0.1 s).
    for (int i = 0; i < shape_.traj_points; ++i) {
      const TrajectoryPoint p = PlanPoseAtTime(plan, (i + 1) * traj_interval_s_);
      s.plan.insert(s.plan.end(), {static_cast<float>(p.x_m), static_cast<float>(p.y_m),
                                   static_cast<float>(p.yaw_rad)});
    }
    // Views, semantic labels and depth at a quarter of the resolution.
    const int H = shape_.height_px, W = shape_.width_px, qh = shape_.QuarterHeight(),
              qw = shape_.QuarterWidth();
    AppendViewsRgb(*t.frames, rig_.stitched, H, W, &s.rgb);
    for (const render::CameraFrame* v : ModelViews(*t.frames, rig_.stitched)) {
      for (int qy = 0; qy < qh; ++qy) {
        for (int qx = 0; qx < qw; ++qx) {
          const int cy = std::min(H - 1, 4 * qy + 2), cx = std::min(W - 1, 4 * qx + 2);
          s.semantic_q.push_back(v->semantic.empty() ? 255 : v->semantic[cy * W + cx]);
          double sum = 0.0;
          int n = 0, total = 0;
          for (int y = 4 * qy; y < std::min(H, 4 * qy + 4); ++y) {
            for (int x = 4 * qx; x < std::min(W, 4 * qx + 4); ++x) {
              ++total;
              const float d = v->depth_m.empty() ? 0.0f : v->depth_m[y * W + x];
              if (std::isfinite(d) && d > 0.0f) {
                sum += std::log(d);
                ++n;
              }
            }
          }
          s.log_depth_q.push_back(2 * n > total ? static_cast<float>(sum / n) : std::nanf(""));
        }
      }
    }
    // Agent futures over 0 .. 4 s in the ego frame at the tick.
    const Pose2& X_WE = ego.X_W_rear_axle;
    s.agents = FuturesInEgoFrame(*t.scene, X_WE);
    ego_world_.push_back(X_WE);
    samples_.push_back(std::move(s));
  }

  void OnEpisodeEnd(const harness::EpisodeResult& r) override {
    for (size_t i = 0; i < samples_.size(); ++i) {
      Sample& s = samples_[i];
      s.next = i + 1 < samples_.size() ? static_cast<int32_t>(i + 1) : -1;
      std::vector<Point2> future;
      for (size_t k = s.step; k < r.executed_world.size(); ++k)
        future.push_back({r.executed_world[k].x, r.executed_world[k].y});
      SpatialPathTarget(ego_world_[i], future, route_world_, shape_.path_points,
                        shape_.path_spacing_m, &s.path, &s.path_mask);
    }
    finished_ = true;
  }

  bool finished() const { return finished_; }
  std::vector<Sample>& samples() { return samples_; }

 private:
  const render::RigSpec& rig_;
  DatasetShape shape_;
  double traj_interval_s_;
  Policy* label_;
  int scenario_index_;
  std::vector<Point2> route_world_;
  std::vector<Pose2> ego_world_;
  std::vector<Sample> samples_;
  bool finished_ = false;
};

std::string ShardName(int index) {
  char name[64];
  std::snprintf(name, sizeof(name), "ep_%05d", index);
  return name;
}

// The episodes of a collect folder so far, from the side files the workers write when an
// episode is recorded (ep_N.json) or has failed (ep_N.failed). Each recorded side file is read
// once; a failed episode is looked at again (a resume may record it).
class CollectProgress {
 public:
  CollectProgress(std::string dir, int scenarios)
      : dir_(std::move(dir)), state_(static_cast<size_t>(scenarios), kNone) {}
  void Poll() {
    failed_ = 0;
    for (size_t i = 0; i < state_.size(); ++i) {
      if (state_[i] == kRecorded) continue;
      const std::string stem = (fs::path(dir_) / ShardName(static_cast<int>(i))).string();
      std::error_code ec;
      if (fs::exists(stem + ".json", ec)) {
        try {
          const nlohmann::json side = nlohmann::json::parse(std::ifstream(stem + ".json"));
          samples_ += side.at("samples").get<int64_t>();
          pdms_sum_ += side.at("mean_pdms").get<double>();
          ++recorded_;
          state_[i] = kRecorded;
          continue;
        } catch (const std::exception&) {
          // renamed into place only when complete: unreadable means another writer's problem,
          // reported when the index is built
        }
      }
      state_[i] = fs::exists(stem + ".failed", ec) ? kFailed : kNone;
      failed_ += state_[i] == kFailed;
    }
  }
  int recorded() const { return recorded_; }
  int failed() const { return failed_; }
  int done() const { return recorded_ + failed_; }
  int64_t samples() const { return samples_; }
  double mean_pdms() const { return recorded_ ? pdms_sum_ / recorded_ : 0.0; }

 private:
  enum State : uint8_t { kNone, kFailed, kRecorded };
  std::string dir_;
  std::vector<State> state_;
  int recorded_ = 0, failed_ = 0;
  int64_t samples_ = 0;
  double pdms_sum_ = 0.0;
};

// Runs `jobs` copies of this binary on shards k/jobs into the same folder, their own lines in
// out/workers/collect-k.log, and prints one progress line for the whole suite.
int RunCollectWorkers(const CollectOptions& o, int scenarios, std::ostream& out) {
  setenv("WRFT_TORCH_THREADS", std::to_string(harness::ThreadsPerWorker(o.jobs)).c_str(), 1);
  fs::create_directories(fs::path(o.out_dir) / "workers");
  std::vector<pid_t> pids;
  for (int k = 0; k < o.jobs; ++k) {
    std::vector<std::string> args = {o.self_exe, "collect", "--suite", o.suite, "--policy",
                                     o.policy,   "--out",   o.out_dir, "--config", o.config,
                                     "--mixing", std::to_string(o.mixing), "--seed",
                                     std::to_string(o.seed), "--resume", "--shard",
                                     std::to_string(k) + "/" + std::to_string(o.jobs)};
    if (!o.label.empty()) args.insert(args.end(), {"--label", o.label});
    if (o.limit > 0) args.insert(args.end(), {"--limit", std::to_string(o.limit)});
    out.flush();
    pids.push_back(harness::SpawnProcess(
        o.self_exe, args,
        (fs::path(o.out_dir) / "workers" / ("collect-" + std::to_string(k) + ".log")).string()));
  }
  const auto t0 = std::chrono::steady_clock::now();
  CollectProgress progress(o.out_dir, scenarios);
  progress.Poll();
  const int before = progress.done();  // resumed episodes
  int failed = 0, running = static_cast<int>(pids.size()), last = -1;
  std::vector<bool> alive(pids.size(), true);
  while (running > 0) {
    for (size_t k = 0; k < pids.size(); ++k) {
      int status = 0;
      if (alive[k] && waitpid(pids[k], &status, WNOHANG) == pids[k]) {
        alive[k] = false;
        --running;
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
      }
    }
    progress.Poll();
    const int done = progress.done();
    if (done != last || running == 0) {
      last = done;
      const int fresh = done - before;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out << "[" << done << "/" << scenarios << "] " << progress.samples() << " samples  mean PDMS "
          << std::fixed << std::setprecision(3) << progress.mean_pdms();
      if (progress.failed()) out << "  " << progress.failed() << " failed";
      if (fresh > 0) {
        out << "  ETA " << std::setprecision(0) << elapsed / fresh * (scenarios - done) << " s";
      }
      out << "\n" << std::flush;
    }
    if (running > 0) usleep(500000);
  }
  if (failed) {
    out << failed << " collect worker(s) exited with an error (see " << o.out_dir
        << "/workers/collect-*.log)\n";
  }
  return failed ? 1 : 0;
}

}  // namespace

void SpatialPathTarget(const Pose2& X_W_ego, const std::vector<Point2>& future_world,
                       const std::vector<Point2>& route_world, int n, double spacing_m,
                       std::vector<float>* path_ego, std::vector<uint8_t>* mask) {
  // The polyline in the ego frame: the future positions, then the route beyond the last one.
  std::vector<Point2> line = {{0.0, 0.0}};
  for (const Point2& p : future_world) line.push_back(WorldToEgo(X_W_ego, p));
  const Point2 last_world = future_world.empty() ? Point2{X_W_ego.x, X_W_ego.y} : future_world.back();
  if (route_world.size() >= 2) {
    // The route segment nearest to the last position; continue from its projection there.
    size_t best = 0;
    double best_d2 = 1e300, best_t = 0.0;
    for (size_t i = 0; i + 1 < route_world.size(); ++i) {
      const Point2 a = route_world[i], b = route_world[i + 1];
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      const double u = len2 > 0 ? std::clamp(((last_world.x - a.x) * dx + (last_world.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
      const double px = a.x + u * dx - last_world.x, py = a.y + u * dy - last_world.y;
      if (px * px + py * py < best_d2) {
        best_d2 = px * px + py * py;
        best = i;
        best_t = u;
      }
    }
    if (best_d2 < 10.0 * 10.0) {  // only when the ego is still near its route
      const Point2 a = route_world[best], b = route_world[best + 1];
      line.push_back(WorldToEgo(X_W_ego, Point2{a.x + best_t * (b.x - a.x), a.y + best_t * (b.y - a.y)}));
      for (size_t i = best + 1; i < route_world.size(); ++i)
        line.push_back(WorldToEgo(X_W_ego, route_world[i]));
    }
  }
  path_ego->assign(2 * n, 0.0f);
  mask->assign(n, 0);
  double s0 = 0.0;  // arc length at line[seg]
  size_t seg = 0;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 1) * spacing_m;
    while (seg + 1 < line.size()) {
      const double len = std::hypot(line[seg + 1].x - line[seg].x, line[seg + 1].y - line[seg].y);
      if (s0 + len >= s && len > 0) {
        const double u = (s - s0) / len;
        (*path_ego)[2 * i] = static_cast<float>(line[seg].x + u * (line[seg + 1].x - line[seg].x));
        (*path_ego)[2 * i + 1] =
            static_cast<float>(line[seg].y + u * (line[seg + 1].y - line[seg].y));
        (*mask)[i] = 1;
        break;
      }
      s0 += len;
      ++seg;
    }
    if (!(*mask)[i]) break;  // past the end of both the drive and the route
  }
}

int RunCollect(const CollectOptions& o, std::ostream& out) {
  if (o.out_dir.empty()) throw std::invalid_argument("wrft collect: --out is required");
  if (!(o.mixing >= 0.0 && o.mixing <= 1.0))
    throw std::invalid_argument("wrft collect: --mixing must be in [0, 1]");
  const model::WorldRftConfig cfg = model::LoadConfig(o.config);
  const render::RigSpec rig = render::LoadRig(cfg.rig, cfg.rig_scale);
  DatasetShape shape;
  shape.views = rig.stitched ? 1 : static_cast<int>(rig.rig.cameras.size());
  shape.height_px = rig.stitched ? rig.StitchedHeight() : rig.rig.cameras[0].height_px +
                                                              rig.pad_top_px + rig.pad_bottom_px;
  shape.width_px = rig.stitched ? rig.StitchedWidth() : rig.rig.cameras[0].width_px;
  shape.traj_points = cfg.traj_points;
  shape.path_points = cfg.path_points;
  shape.path_spacing_m = cfg.path_spacing_m;

  scenarios::SuiteSpec suite = scenarios::LoadSuite(o.suite, o.limit);
  fs::create_directories(o.out_dir);
  if (!o.resume && fs::exists(fs::path(o.out_dir) / "index.json")) {
    throw std::invalid_argument("wrft collect: '" + o.out_dir +
                                "' already holds a dataset; add --resume to continue it");
  }
  // Check both policies once, before any work.
  std::unique_ptr<Policy> driver = harness::MakePolicy(o.policy);
  const std::string label_spec = o.label.empty() || o.label == o.policy ? "" : o.label;
  std::unique_ptr<Policy> label = label_spec.empty() ? nullptr : harness::MakePolicy(label_spec);
  if (driver->DrivenBySumo()) {
    throw std::invalid_argument("wrft collect: --policy sumo-expert has no closed-loop plans; use "
                                "pdm-closed (or worldrft with --label pdm-closed)");
  }
  if (!label && !driver->Privileged() && o.policy.rfind("worldrft", 0) == 0) {
    out << "wrft collect: the learner labels its own states (give --label pdm-closed for DAgger)\n";
  }
  std::unique_ptr<MixedPolicy> mixed;
  Policy* drive = driver.get();
  if (label && !label->Privileged()) {
    throw std::invalid_argument("wrft collect: --label must be a privileged expert (pdm-closed)");
  }
  if (label && o.mixing > 0.0) {
    mixed = std::make_unique<MixedPolicy>(std::move(driver), label.get(), o.mixing, o.seed);
    drive = mixed.get();
  }

  if (o.jobs > 1 && o.shard.empty()) {
    const int rc = RunCollectWorkers(o, static_cast<int>(suite.scenarios.size()), out);
    if (rc != 0) return rc;
  } else {
    const auto [shard_i, shard_n] = harness::ParseShard(o.shard);
    int mine = 0, k = 0, ran = 0, failed = 0;
    for (size_t i = 0; i < suite.scenarios.size(); ++i) mine += static_cast<int>(i % shard_n) == shard_i;
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < suite.scenarios.size(); ++i) {
      if (static_cast<int>(i % shard_n) != shard_i) continue;
      ++k;
      const std::string stem = (fs::path(o.out_dir) / ShardName(static_cast<int>(i))).string();
      if (fs::exists(stem + ".json")) continue;  // resume: this episode is recorded
      const scenarios::ScenarioSpec& s = suite.scenarios[i];
      if (mixed) mixed->Reseed(o.seed * 1000003ULL + s.seed);
      Recorder recorder(rig, shape, cfg.traj_interval_s, label.get(), static_cast<int>(i));
      harness::EpisodeOptions eo;
      eo.planning_period_s = s.planning_period_s;
      eo.keep_mosaic = false;
      eo.observer = &recorder;
      const harness::EpisodeResult e = harness::RunEpisode(s, *drive, eo);
      ++ran;
      if (!e.ok || !recorder.finished()) {
        ++failed;
        out << "[" << k << "/" << mine << "] " << s.name << " FAILED: " << e.error << "\n";
        std::ofstream(stem + ".failed") << s.name << ": " << e.error << "\n";  // for the progress
        continue;
      }
      fs::remove(stem + ".failed");
      const uint64_t checksum = WriteShard(stem + ".bin", shape, recorder.samples());
      nlohmann::json side = {{"file", ShardName(static_cast<int>(i)) + ".bin"},
                             {"scenario_index", i},
                             {"scenario", s.name},
                             {"seed", s.seed},
                             {"samples", recorder.samples().size()},
                             {"mean_pdms", e.mean_pdms}};
      std::ostringstream hex;
      hex << std::hex << checksum;
      side["fnv1a64"] = hex.str();
      std::ofstream(stem + ".json.tmp") << side.dump() << "\n";
      fs::rename(stem + ".json.tmp", stem + ".json");
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out << "[" << k << "/" << mine << "] " << std::left << std::setw(28) << s.name << " "
          << recorder.samples().size() << " samples  PDMS " << std::fixed << std::setprecision(3)
          << e.mean_pdms << "  ETA " << std::setprecision(0) << elapsed / ran * (mine - k)
          << " s\n"
          << std::flush;
    }
    if (!o.shard.empty()) return failed ? 1 : 0;
  }
  // The index, from every episode's side file (all shards of a --jobs run are in one folder).
  DatasetIndex index;
  index.shape = shape;
  index.suite = suite.name;
  index.policy = o.policy;
  index.label = label_spec.empty() ? o.policy : label_spec;
  index.mixing = label ? o.mixing : 1.0;
  index.rig = cfg.rig;
  index.rig_scale = cfg.rig_scale;
  index.git_revision = GitRevision();
  int missing = 0;
  for (size_t i = 0; i < suite.scenarios.size(); ++i) {
    const std::string stem = (fs::path(o.out_dir) / ShardName(static_cast<int>(i))).string();
    if (!fs::exists(stem + ".json")) {
      ++missing;
      continue;
    }
    const nlohmann::json side = nlohmann::json::parse(std::ifstream(stem + ".json"));
    ShardEntry e;
    e.file = side.at("file").get<std::string>();
    e.scenario_index = side.at("scenario_index").get<int>();
    e.scenario = side.at("scenario").get<std::string>();
    e.samples = side.at("samples").get<int>();
    e.checksum = std::stoull(side.at("fnv1a64").get<std::string>(), nullptr, 16);
    index.seeds.push_back(side.at("seed").get<uint64_t>());
    index.shards.push_back(e);
  }
  WriteIndex(o.out_dir, index);
  out << "dataset " << o.out_dir << ": " << index.TotalSamples() << " samples from "
      << index.shards.size() << " episodes of " << suite.name;
  if (missing) out << " (" << missing << " scenario(s) failed and are not in it)";
  out << "\n";
  return missing ? 1 : 0;
}

}  // namespace wrft::train
