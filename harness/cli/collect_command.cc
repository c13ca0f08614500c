// `wrft collect`: expert demonstrations (or DAgger data) to a dataset (harness/train/collect.h).
#include "harness/cli/collect_command.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "harness/train/collect.h"

namespace wrft::harness {

std::function<int()> AddCollectCommand(CLI::App& app, const std::string& self_exe) {
  auto o = std::make_shared<train::CollectOptions>();
  o->self_exe = self_exe;
  CLI::App* c = app.add_subcommand(
      "collect", "Record closed-loop demonstrations (views, labels, paths, futures) to a dataset");
  c->add_option("--suite", o->suite, "Suite name or file (default navtrain)");
  c->add_option("--policy", o->policy, "Who drives: pdm-closed (default), pdm-closed-centerline or worldrft[:CKPT]");
  c->add_option("--label", o->label,
                "Who labels each state (DAgger: --policy worldrft:CKPT --label pdm-closed or "
                "pdm-closed-centerline)");
  c->add_option("--mixing", o->mixing,
                "With --label: probability that the expert drives a tick (DAgger's beta, 0.5)");
  c->add_option("--config", o->config, "Model config whose rig and resolution are recorded (tiny)");
  c->add_option("--out", o->out_dir, "Dataset folder")->required();
  c->add_option("--jobs", o->jobs, "Worker processes");
  c->add_option("--shard", o->shard, "i/n: every n-th scenario from i, or auto (docs/scale-out.md)");
  c->add_flag("--resume", o->resume, "Continue an interrupted collection in --out");
  c->add_option("--limit", o->limit, "Only the first N scenarios");
  c->add_option("--seed", o->seed, "Seed of the DAgger mixing coin");
  return [c, o]() -> int { return *c ? train::RunCollect(*o, std::cout) : -1; };
}

}  // namespace wrft::harness
