// The imitation and geometry trainers. Batches are drawn by a generator seeded with (seed, step),
// so a resumed run draws exactly what the uninterrupted run would have.
#include "harness/train/imitation.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "harness/eval/rig_layout.h"
#include "harness/train/curves.h"
#include "harness/train/data_parallel.h"
#include "harness/train/tensor_dataset.h"
#include "model/camera_layout.h"
#include "model/checkpoint.h"
#include "model/config.h"
#include "model/grpo.h"
#include "model/losses.h"
#include "model/networks.h"

namespace wrft::train {

namespace fs = std::filesystem;

namespace {

// Batch ids for a step: a fixed function of (seed, step).
torch::Tensor DrawBatch(const std::vector<int64_t>& pool, int batch, uint64_t seed, int64_t step) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(step));
  std::uniform_int_distribution<size_t> u(0, pool.size() - 1);
  std::vector<int64_t> ids(batch);
  for (int64_t& id : ids) id = pool[u(rng)];
  return torch::tensor(ids, torch::kLong);
}

double LearningRate(double base, int64_t step, int warmup, int total) {
  if (step < warmup) return base * (step + 1) / warmup;
  const double progress = static_cast<double>(step - warmup) / std::max(1, total - warmup);
  return base * 0.5 * (1.0 + std::cos(M_PI * std::min(1.0, progress)));
}

std::string Eta(double s) {
  std::ostringstream os;
  if (s >= 3600) os << static_cast<int>(s / 3600) << "h";
  if (s >= 60) os << static_cast<int>(std::fmod(s, 3600) / 60) << "m";
  os << static_cast<int>(std::fmod(s, 60)) << "s";
  return os.str();
}

void LoadGeometry(const std::string& path, model::GeometryEncoder& g) {
  if (!fs::is_regular_file(path))
    throw std::invalid_argument(path + ": geometry encoder file does not exist");
  torch::serialize::InputArchive a;
  try {
    a.load_from(path);
  } catch (const c10::Error& e) {
    throw std::invalid_argument(path + ": not a readable geometry encoder: " +
                                e.what_without_backtrace());
  }
  torch::NoGradGuard no_grad;
  for (auto& p : g->named_parameters()) {
    torch::Tensor t;
    if (!a.try_read(p.key(), t) || !t.sizes().equals(p.value().sizes()))
      throw std::invalid_argument(path + ": geometry parameter " + p.key() +
                                  " missing or of another shape (geometry_dim differs?)");
    p.value().copy_(t);
  }
}

// Freezes every parameter that `spec` (TrainOptions::trainable) does not name. An unknown name is
// refused with the names there are.
void KeepOnlyTrainable(const std::string& spec, model::WorldRft& net) {
  if (spec == "all") return;
  std::set<std::string> names;
  std::stringstream ss(spec);
  for (std::string part; std::getline(ss, part, ',');)
    if (!part.empty()) names.insert(part);
  std::set<const void*> encoder;
  for (const torch::Tensor& p : net->EncoderParameters()) encoder.insert(p.unsafeGetTensorImpl());
  std::set<std::string> known{"encoder"};
  for (const auto& m : net->named_children()) known.insert(m.key());
  for (const auto& p : net->named_parameters(false)) known.insert(p.key());
  for (const std::string& n : names) {
    if (known.count(n)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("wrft train: --trainable names '" + n +
                                "', which is not a part of this config's network (one of: all, " +
                                list + ")");
  }
  if (names.empty()) throw std::invalid_argument("wrft train: --trainable is empty");
  for (auto& p : net->named_parameters()) {
    const std::string top = p.key().substr(0, p.key().find('.'));
    const bool in_encoder = encoder.count(p.value().unsafeGetTensorImpl()) > 0;
    const bool keep = names.count(top) > 0 || (names.count("encoder") > 0 && in_encoder);
    if (!keep) p.value().set_requires_grad(false);
  }
}

}  // namespace

int RunTrain(const TrainOptions& o, std::ostream& root_out) {
  if (o.out_path.empty()) throw std::invalid_argument("wrft train: --out is required");
  if (o.steps < 1 || o.batch < 1) throw std::invalid_argument("wrft train: --steps and --batch must be >= 1");
  const ResolvedDistributed where = ResolveDistributed(o.distributed);
  if (o.micro_batches < 1) throw std::invalid_argument("wrft train: --micro-batches must be >= 1");
  const int slices = where.world_size * o.micro_batches;
  if (o.batch % slices != 0) {
    throw std::invalid_argument("wrft train: --batch " + std::to_string(o.batch) +
                                " must be a multiple of world size x --micro-batches (" +
                                std::to_string(slices) + ")");
  }
  const int slice_size = o.batch / slices;
  torch::set_num_threads(o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency()));
  torch::manual_seed(o.seed);
  const model::WorldRftConfig cfg = model::LoadConfig(o.config);
  const TensorDataset data = LoadTensorDatasets(o.data_dirs, o.val_every_scenario);
  CheckDatasetFitsConfig(data, cfg, o.data_dirs.front());
  model::WorldRft net(cfg, harness::LayoutForConfig(cfg));
  if (!o.init_path.empty()) {
    // The geometry prior comes with it; a checkpoint without previous_frame_input widens.
    model::InitFromCheckpoint(o.init_path, net);
  } else if (cfg.geometry_encoder == "builtin") {
    if (o.geometry_path.empty()) {
      throw std::invalid_argument(
          "wrft train: config geometry_encoder is builtin: give --geometry GEO from wrft "
          "train-geometry (or use geometry_encoder: none)");
    }
    LoadGeometry(o.geometry_path, net->geometry);
  }
  net->FreezeGeometry();
  KeepOnlyTrainable(o.trainable, net);
  DataParallel dp(where);
  std::ostream& out = dp.RootOnly(root_out);  // rank 0 alone logs and writes
  // The geometry prior stays frozen: no parameter of it may train.
  std::vector<torch::Tensor> backbone, rest;
  for (auto& p : net->named_parameters()) {
    if (!p.value().requires_grad()) continue;
    if (p.key().rfind("geometry.", 0) == 0)
      throw std::logic_error("wrft train: geometry parameter " + p.key() + " is trainable");
    (p.key().rfind("backbone.", 0) == 0 ? backbone : rest).push_back(p.value());
  }
  using torch::optim::AdamW;
  using torch::optim::AdamWOptions;
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(backbone, std::make_unique<AdamWOptions>(
                                    AdamWOptions(o.lr * o.backbone_lr_multiplier).weight_decay(o.weight_decay)));
  groups.emplace_back(rest, std::make_unique<AdamWOptions>(AdamWOptions(o.lr).weight_decay(o.weight_decay)));
  AdamW optimizer(std::move(groups), AdamWOptions(o.lr).weight_decay(o.weight_decay));

  int64_t step = 0;
  if (o.resume && fs::exists(o.out_path)) {
    model::LoadCheckpointInto(o.out_path, net);
    step = model::LoadOptimizerState(o.out_path, optimizer);
    net->FreezeGeometry();
    out << "resuming " << o.out_path << " at step " << step << "\n";
  } else if (fs::exists(o.out_path) && !o.resume) {
    throw std::invalid_argument("wrft train: '" + o.out_path +
                                "' exists; add --resume to continue it, or choose another --out");
  }
  dp.BroadcastModule(*net);  // every rank starts from rank 0's parameters and buffers
  if (!o.out_path.empty() && fs::path(o.out_path).has_parent_path())
    fs::create_directories(fs::path(o.out_path).parent_path());
  const std::string stem = fs::path(o.out_path).replace_extension("").string();
  std::optional<CurveLog> log;
  if (dp.is_root()) {
    std::vector<std::string> columns{"lr",       "total",          "trajectory",
                                     "path",     "target",         "semantic",
                                     "reconstruction", "val_trajectory", "samples_per_s"};
    if (cfg.lead_head) columns.push_back("lead");
    log.emplace(stem + ".train.csv", columns, o.resume, step);
  }
  out << "wrft train: " << data.train_ids.size() << " training and " << data.val_ids.size()
      << " validation samples, " << model::CountParameters(*net, true) << " trainable parameters, "
      << o.steps << " steps of batch " << o.batch;
  if (slices > 1) {
    out << " (" << where.world_size << " rank(s) x " << o.micro_batches << " micro-batch(es) of "
        << slice_size << ")";
  }
  out << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  const int64_t first = step;
  int64_t last_good = step;
  std::map<std::string, double> acc;
  int acc_n = 0;
  auto validate = [&]() {
    if (data.val_ids.empty()) return std::nan("");
    torch::NoGradGuard no_grad;
    net->eval();
    double sum = 0.0;
    int n = 0;
    const size_t count = std::min<size_t>(data.val_ids.size(), 256);
    for (size_t i = 0; i < count; i += 32) {
      std::vector<int64_t> v(data.val_ids.begin() + i,
                             data.val_ids.begin() + std::min(count, i + 32));
      const torch::Tensor ids = torch::tensor(v, torch::kLong);
      const model::PlanOutputs po = net->forward(
          BatchInputs(data, ids, cfg.previous_frame_input), model::kPlanOnly);
      const model::PlanTargets tg = BatchTargets(data, ids);
      sum += (po.traj - tg.traj).abs().mean().item<double>() * v.size();
      n += static_cast<int>(v.size());
    }
    net->train();
    net->FreezeGeometry();
    return sum / n;
  };
  net->train();
  net->FreezeGeometry();
  while (step < o.steps) {
    const double lr = LearningRate(o.lr, step, o.warmup_steps, o.steps);
    optimizer.param_groups()[0].options().set_lr(lr * o.backbone_lr_multiplier);
    optimizer.param_groups()[1].options().set_lr(lr);
    const torch::Tensor batch_ids = DrawBatch(data.train_ids, o.batch, o.seed, step);
    optimizer.zero_grad();
    std::map<std::string, double> losses;
    for (int m = 0; m < o.micro_batches; ++m) {
      const int slice = where.rank * o.micro_batches + m;
      const torch::Tensor ids = batch_ids.narrow(0, slice * slice_size, slice_size);
      model::PlanInputs in = BatchInputs(data, ids, cfg.previous_frame_input);
      model::PlanTargets tg = BatchTargets(data, ids);
      tg.cross_track_extra = o.cross_track_weight;
      if (o.speed_change_weight > 0.0 || o.turn_weight > 0.0) {
        torch::Tensor w = torch::ones({tg.traj.size(0)}, tg.traj.options());
        if (o.speed_change_weight > 0.0) {
          w = w + model::SpeedChangeWeights(in.ego_status, tg.traj,
                                            cfg.traj_points * cfg.traj_interval_s,
                                            o.speed_change_weight) -
              1.0;
        }
        if (o.turn_weight > 0.0) w = w + model::TurnWeights(tg.traj, o.turn_weight) - 1.0;
        tg.trajectory_weight = w;
      }
      if (cfg.use_world_model) {
        torch::NoGradGuard no_grad;
        tg.next_latent = net->EncodeLatent(
            BatchInputs(data, NextIds(data, ids), cfg.previous_frame_input).images);
      }
      const model::PlanOutputs po = net->forward(in);
      const auto terms = model::Losses(po, tg, cfg);
      const torch::Tensor total = terms.at("total");
      if (std::isfinite(total.item<double>())) {
        (o.micro_batches > 1 ? total / o.micro_batches : total).backward();
      }
      for (const auto& [k, v] : terms) losses[k] += v.item<double>() / o.micro_batches;
    }
    dp.Average(losses);  // every rank sees the same (mean) terms, so all stop together
    if (!std::isfinite(losses.at("total"))) {
      std::string terms;
      for (const auto& [k, v] : losses) terms += " " + k + "=" + std::to_string(v);
      throw std::runtime_error("wrft train: non-finite loss at step " + std::to_string(step) +
                               " (terms:" + terms + "; batch seed " + std::to_string(o.seed) +
                               "); the last good checkpoint is " + o.out_path + " at step " +
                               std::to_string(last_good));
    }
    dp.AverageGradients(net->parameters());
    torch::nn::utils::clip_grad_norm_(net->parameters(), o.grad_clip);
    optimizer.step();
    ++step;
    for (const auto& [k, v] : losses) acc[k] += v;
    ++acc_n;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool save = step % o.checkpoint_every == 0 || step == o.steps;
    if (step % o.log_every == 0 || save) {
      std::map<std::string, double> row;
      for (const auto& [k, v] : acc) row[k] = v / acc_n;
      row["lr"] = lr;
      row["samples_per_s"] = (step - first) * o.batch / std::max(1e-9, elapsed);
      if (save && dp.is_root()) row["val_trajectory"] = validate();
      if (log) log->Add(step, row);
      out << "step " << step << "/" << o.steps << "  loss " << std::fixed << std::setprecision(4)
          << row["total"] << "  traj " << row["trajectory"] << "  path " << row["path"] << "  sem "
          << row["semantic"] << "  rec " << row["reconstruction"];
      if (cfg.lead_head) out << "  lead " << row["lead"];
      if (save && std::isfinite(row["val_trajectory"])) out << "  val traj " << row["val_trajectory"];
      out << "  " << std::setprecision(1) << row["samples_per_s"] << " samples/s  ETA "
          << Eta(elapsed / (step - first) * (o.steps - step)) << "\n"
          << std::flush;
      acc.clear();
      acc_n = 0;
    }
    if (save) {
      if (dp.is_root()) {
        model::SaveCheckpoint(o.out_path, net, &optimizer, step);
        log->Plot(stem + ".train.png", "wrft train " + fs::path(o.out_path).filename().string());
      }
      last_good = step;
    }
    if (o.stop_after > 0 && step >= o.stop_after) {
      if (!save && dp.is_root()) model::SaveCheckpoint(o.out_path, net, &optimizer, step);
      out << "stopped after step " << step << " (--stop-after); --resume continues\n";
      return 0;
    }
  }
  if (where.world_size > 1 && step > first) {
    out << "gradient all-reduce: " << std::setprecision(2)
        << 1000.0 * dp.allreduce_s() / static_cast<double>(step - first) << " ms per step (rank 0)\n";
  }
  out << "wrote " << o.out_path << "\n";
  return 0;
}

namespace {

// One head's fit on a frozen checkpoint (train-variance, train-lead): every parameter but the
// head's and every buffer stay the checkpoint's bit for bit. `loss` gives a batch's scalar loss
// and the figures logged beside it (named by `figures`); the log's first columns are "loss" and
// "val_loss".
struct HeadFit {
  std::string verb;  // "train-variance"
  std::string what;  // "the variance head"
  std::string csv_suffix;  // ".variance"
  std::vector<std::string> figures;
  std::function<torch::nn::Module&(model::WorldRft&)> head;
  // Refuses a checkpoint whose config lacks the head (throws); none: every config has it.
  std::function<void(const model::WorldRftConfig&)> check_config;
  std::function<std::pair<torch::Tensor, std::map<std::string, double>>(
      model::WorldRft&, const TensorDataset&, const model::WorldRftConfig&, const torch::Tensor&)>
      loss;
};

int RunHeadFit(const HeadFit& fit, const VarianceFitOptions& o, std::ostream& out) {
  const std::string verb = "wrft " + fit.verb;
  if (o.init_path.empty() || o.out_path.empty())
    throw std::invalid_argument(verb + ": --init and --out are required");
  if (o.steps < 1 || o.batch < 1)
    throw std::invalid_argument(verb + ": --steps and --batch must be >= 1");
  if (fs::exists(o.out_path)) {
    throw std::invalid_argument(verb + ": '" + o.out_path + "' exists; choose another --out");
  }
  torch::set_num_threads(o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency()));
  torch::manual_seed(o.seed);
  const model::WorldRftConfig cfg = model::ReadCheckpointConfig(o.init_path);
  if (fit.check_config) fit.check_config(cfg);
  const TensorDataset data = LoadTensorDatasets(o.data_dirs, 20);
  CheckDatasetFitsConfig(data, cfg, o.data_dirs.front());
  model::WorldRft net = model::LoadCheckpoint(o.init_path, harness::LayoutForConfig(cfg));
  net->eval();  // BatchNorm statistics stay the checkpoint's
  for (auto& p : net->parameters()) p.set_requires_grad(false);
  torch::nn::Module& head = fit.head(net);
  for (auto& p : head.parameters()) p.set_requires_grad(true);
  torch::optim::AdamW optimizer(head.parameters(),
                                torch::optim::AdamWOptions(o.lr).weight_decay(0.0));
  fs::create_directories(fs::absolute(o.out_path).parent_path());
  const std::string stem = fs::path(o.out_path).replace_extension("").string();
  std::vector<std::string> columns{"loss", "val_loss"};
  columns.insert(columns.end(), fit.figures.begin(), fit.figures.end());
  CurveLog log(stem + fit.csv_suffix + ".csv", columns, false, 0);
  out << verb << ": " << data.train_ids.size() << " training and " << data.val_ids.size()
      << " validation samples, " << o.steps << " steps of batch " << o.batch << "; only "
      << fit.what << " trains\n";
  const auto t0 = std::chrono::steady_clock::now();
  double acc = 0.0;
  int acc_n = 0;
  for (int64_t step = 0; step < o.steps;) {
    auto [loss, figures] = fit.loss(net, data, cfg, DrawBatch(data.train_ids, o.batch, o.seed, step));
    const double value = loss.item<double>();
    if (!std::isfinite(value)) {
      throw std::runtime_error(verb + ": non-finite loss at step " + std::to_string(step) +
                               " (batch seed " + std::to_string(o.seed) + ")");
    }
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    ++step;
    acc += value;
    ++acc_n;
    if (step % 50 == 0 || step == o.steps) {
      std::map<std::string, double> row{{"loss", acc / acc_n}};
      if (!data.val_ids.empty()) {
        torch::NoGradGuard no_grad;
        std::vector<int64_t> v(data.val_ids.begin(),
                               data.val_ids.begin() + std::min<size_t>(256, data.val_ids.size()));
        auto [val_loss, val_figures] = fit.loss(net, data, cfg, torch::tensor(v, torch::kLong));
        row["val_loss"] = val_loss.item<double>();
        figures = val_figures;
      }
      for (const auto& [name, x] : figures) row[name] = x;
      log.Add(step, row);
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out << "step " << step << "/" << o.steps << "  loss " << std::fixed << std::setprecision(4)
          << row["loss"] << "  val loss " << row["val_loss"];
      for (const std::string& name : fit.figures) out << "  " << name << " " << row[name];
      out << "  ETA " << Eta(elapsed / step * (o.steps - step)) << "\n" << std::flush;
      acc = 0.0;
      acc_n = 0;
    }
  }
  model::SaveCheckpoint(o.out_path, net);
  log.Plot(stem + fit.csv_suffix + ".png", verb + " " + fs::path(o.out_path).filename().string());
  out << "wrote " << o.out_path << "\n";
  return 0;
}

}  // namespace

int RunTrainVariance(const VarianceFitOptions& o, std::ostream& out) {
  HeadFit fit;
  fit.verb = "train-variance";
  fit.what = "the variance head";
  fit.csv_suffix = ".variance";
  fit.figures = {"std_first_m", "std_last_m"};  // the mean std of the first and last points
  fit.head = [](model::WorldRft& net) -> torch::nn::Module& { return *net->variance_head; };
  fit.loss = [](model::WorldRft& net, const TensorDataset& data, const model::WorldRftConfig& cfg,
                const torch::Tensor& ids) {
    const model::PlanOutputs po =
        net->forward(BatchInputs(data, ids, cfg.previous_frame_input), model::kPlanOnly);
    const torch::Tensor expert_xy = BatchTargets(data, ids).traj.narrow(-1, 0, 2);
    const torch::Tensor mu = po.traj.narrow(-1, 0, 2).detach();
    const torch::Tensor std_m = po.traj_log_std.detach().exp().mean(std::vector<int64_t>{0, 2});
    return std::make_pair(-model::GaussianLogProb(expert_xy, mu, po.traj_log_std).mean(),
                          std::map<std::string, double>{{"std_first_m", std_m[0].item<double>()},
                                                        {"std_last_m", std_m[-1].item<double>()}});
  };
  return RunHeadFit(fit, o, out);
}

int RunTrainLead(const VarianceFitOptions& o, std::ostream& out) {
  HeadFit fit;
  fit.verb = "train-lead";
  fit.what = "the lead head";
  fit.csv_suffix = ".lead";
  fit.check_config = [&o](const model::WorldRftConfig& cfg) {
    if (!cfg.lead_head) {
      throw std::invalid_argument("wrft train-lead: '" + o.init_path +
                                  "' has no lead head (its config's lead_head is false)");
    }
  };
  // Of the samples with a lead standing (label speed below 1 m/s) within 30 m: the share the
  // head calls there (p >= 0.5) and slower than 5 m/s, leadstop:'s reading.
  fit.figures = {"standing_called"};
  fit.head = [](model::WorldRft& net) -> torch::nn::Module& { return *net->lead_head; };
  fit.loss = [](model::WorldRft& net, const TensorDataset& data, const model::WorldRftConfig& c,
                const torch::Tensor& ids) {
    const model::PlanOutputs po =
        net->forward(BatchInputs(data, ids, c.previous_frame_input), model::kPlanOnly);
    const torch::Tensor label = BatchTargets(data, ids).lead;
    const torch::Tensor lead = po.lead.detach();
    const torch::Tensor standing = (label.select(1, 0) > 0.5) & (label.select(1, 3) > 0.5) &
                                   (label.select(1, 2) < 1.0) & (label.select(1, 1) < 30.0);
    const torch::Tensor called = (lead.select(1, 0) >= 0.0) &
                                 (lead.select(1, 2) * model::kLeadSpeedScaleMps < 5.0);
    const double n = standing.sum().item<double>();
    const double share = n > 0 ? (standing & called).sum().item<double>() / n : std::nan("");
    return std::make_pair(model::LeadLoss(po.lead, label),
                          std::map<std::string, double>{{"standing_called", share}});
  };
  return RunHeadFit(fit, o, out);
}

int RunTrainGeometry(const GeometryTrainOptions& o, std::ostream& out) {
  if (o.out_path.empty()) throw std::invalid_argument("wrft train-geometry: --out is required");
  torch::set_num_threads(o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency()));
  torch::manual_seed(o.seed);
  const model::WorldRftConfig cfg = model::LoadConfig(o.config);
  const TensorDataset data = LoadTensorDataset(o.data_dir, 20);
  CheckDatasetFitsConfig(data, cfg, o.data_dir);
  model::GeometryEncoder g(cfg.geometry_dim);
  torch::optim::AdamW optimizer(g->parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(0.01));
  const std::string stem = fs::path(o.out_path).replace_extension("").string();
  CurveLog log(stem + ".geometry.csv", {"depth_l1_log", "val_depth_l1_log"}, false, 0);
  auto depth_loss = [&](const torch::Tensor& ids) {
    const model::PlanInputs in = BatchInputs(data, ids);
    const torch::Tensor pred = g->PredictDepth(in.images.flatten(0, 1));  // [B*V, 1, h, w]
    const torch::Tensor target = data.log_depth_q.index_select(0, ids).flatten(0, 1).unsqueeze(1);
    const torch::Tensor valid = torch::isfinite(target);
    const torch::Tensor diff = (pred - torch::nan_to_num(target, 0.0)).abs() * valid;
    return diff.sum() / valid.sum().clamp_min(1);
  };
  const auto t0 = std::chrono::steady_clock::now();
  double acc = 0.0;
  int acc_n = 0;
  for (int64_t step = 0; step < o.steps;) {
    const torch::Tensor ids = DrawBatch(data.train_ids, o.batch, o.seed, step);
    const torch::Tensor loss = depth_loss(ids);
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    ++step;
    acc += loss.item<double>();
    ++acc_n;
    if (step % 50 == 0 || step == o.steps) {
      double val = std::nan("");
      if (!data.val_ids.empty()) {
        torch::NoGradGuard no_grad;
        std::vector<int64_t> v(data.val_ids.begin(),
                               data.val_ids.begin() + std::min<size_t>(64, data.val_ids.size()));
        val = depth_loss(torch::tensor(v, torch::kLong)).item<double>();
      }
      log.Add(step, {{"depth_l1_log", acc / acc_n}, {"val_depth_l1_log", val}});
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out << "step " << step << "/" << o.steps << "  depth L1 (log m) " << std::fixed
          << std::setprecision(4) << acc / acc_n << "  val " << val << "  ETA "
          << Eta(elapsed / step * (o.steps - step)) << "\n"
          << std::flush;
      acc = 0.0;
      acc_n = 0;
    }
  }
  torch::serialize::OutputArchive a;
  for (const auto& p : g->named_parameters()) a.write(p.key(), p.value().detach());
  a.save_to(o.out_path + ".tmp");
  fs::rename(o.out_path + ".tmp", o.out_path);
  log.Plot(stem + ".geometry.png", "wrft train-geometry");
  out << "wrote " << o.out_path << "\n";
  return 0;
}

}  // namespace wrft::train
