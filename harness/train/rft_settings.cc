#include "harness/train/rft_settings.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace wrft::train {
namespace {

// Flag -> value, as the command line names them.
nlohmann::json Settings(const RftOptions& o) {
  return {{"--init", std::filesystem::weakly_canonical(o.init_path).string()},
          {"--suite", o.suite},
          {"--limit", o.limit},
          {"--states", o.states_per_iteration},
          {"--states-per-episode", o.states_per_episode},
          {"--epochs", o.epochs},
          {"--lr", o.lr},
          {"--seed", o.seed},
          {"--reactive", o.reactive},
          {"--tune-encoder", o.tune_encoder},
          {"--at-fault-reward", o.at_fault_reward},
          {"--offroad-reward", o.offroad_reward},
          {"--offroad-weight", o.offroad_weight},
          {"--exploration steps", o.step_noise},
          {"--speed-spread", o.speed_spread},
          {"--along-plan-ratio", o.along_plan_ratio},
          {"--exact-retime", o.exact_retime},
          {"--reference-heading", o.reference_heading},
          {"--progress-reward", o.progress_reward},
          {"--std-floor", o.std_floor},
          {"--reference-across", o.reference_across},
          {"--lateral-spread", o.lateral_spread},
          {"--ttc-reward", o.ttc_reward},
          {"--reverse-reward", o.reverse_reward},
          {"--reverse-tolerance", o.reverse_tolerance_m},
          {"--standing-forward", o.standing_forward_m},
          {"--behind-start-penalty", o.behind_start_penalty},
          {"--expert-anchor", o.expert_anchor},
          {"--pdms-reward", o.pdms_reward},
          {"--pdms-reward-only", o.pdms_reward_only},
          {"--informative-states", o.informative_states},
          {"--plan-blend", o.plan_blend},
          {"--plan-shape", o.plan_shape}};
}

}  // namespace

std::string RftSettingsPath(const std::string& out_path) {
  return std::filesystem::path(out_path).replace_extension("").string() + ".rft.json";
}

void WriteRftSettings(const RftOptions& o, const std::string& path) {
  WriteFileAtomically(path, Settings(o).dump(2) + "\n");
}

bool CheckRftSettings(const RftOptions& o, const std::string& path) {
  if (!std::filesystem::exists(path)) return false;
  nlohmann::json started;
  try {
    std::ifstream f(path);
    started = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("wrft rft: " + path + ": not the settings file of a run (" +
                                e.what() + "); remove it to resume without the check");
  }
  std::string diff;
  const nlohmann::json given = Settings(o);  // held: items() refers to it
  // A flag added after the run started was not recorded; the run had its default then (every
  // run records --init, which has none).
  const nlohmann::json defaults = Settings(RftOptions{});
  for (const auto& [flag, now] : given.items()) {
    const std::string was = started.contains(flag) ? started[flag].dump()
                            : flag == "--init"     ? "(not recorded)"
                                                   : defaults[flag].dump();
    if (was != now.dump()) diff += "\n  " + flag + ": " + was + " when it started, " + now.dump() + " now";
  }
  if (!diff.empty()) {
    throw std::invalid_argument("wrft rft: --resume with other settings than the run in " + path +
                                " started with:" + diff +
                                "\ngive the same flags, or choose another --out");
  }
  return true;
}

}  // namespace wrft::train
