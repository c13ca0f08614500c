// Loads scene + plans, runs PDM-Closed for the EP reference, scores, prints.
#include "harness/cli/score_command.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "harness/eval/score_json.h"
#include "scoring/epdms.h"
#include "scoring/pdm_closed.h"
#include "scoring/trajectory_sim.h"
#include "scoring/pdm_scorer.h"
#include "scoring/scene_json.h"

namespace wrft::harness {

namespace {

std::string ReadFile(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open " + what);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

nlohmann::json ScoreJson(const scoring::ProposalScore& s) {
  nlohmann::json j = SubScoresJson(s);
  j["progress_m"] = s.progress_m;
  j["collision_step"] = s.collision_step;
  j["collision_agent"] = s.collision_agent_id;
  j["ttc_violation_step"] = s.ttc_violation_step;
  j["off_road_step"] = s.off_road_step;
  if (!s.valid) j["invalid_reason"] = s.invalid_reason;
  nlohmann::json comfort = nlohmann::json::array();
  for (const scoring::ComfortCheck& c : s.comfort_detail.checks) {
    if (c.name.empty()) continue;
    comfort.push_back({{"check", c.name},
                       {"min", c.min_value},
                       {"max", c.max_value},
                       {"lower_bound", c.lower_bound},
                       {"upper_bound", c.upper_bound},
                       {"passed", c.passed}});
  }
  j["comfort_checks"] = comfort;
  nlohmann::json states = nlohmann::json::array();
  for (const scoring::SimState& st : s.states) {
    nlohmann::json row;
    const auto fields = scoring::SimStateFields(st);
    for (size_t f = 0; f < fields.size(); ++f) row[scoring::kSimStateFieldNames[f]] = fields[f];
    states.push_back(row);
  }
  j["states"] = states;
  return j;
}

void PrintEpdms(const scoring::ProposalScore& s, std::ostream& out) {
  if (!s.valid) return;
  const scoring::ExtendedScores& v = s.v2;
  out << std::left << std::setw(12) << "  v2.2" << std::fixed << std::setprecision(4) << "NC "
      << v.nc << "  DAC " << v.dac << "  DDC " << v.ddc << "  TLC " << v.tlc << "  EP " << v.ep
      << "  TTC " << v.ttc << "  LK " << v.lk << "  HC " << v.hc << "  EC ";
  if (std::isnan(v.ec)) {
    out << "-";
  } else {
    out << v.ec;
  }
  out << "  EPDMS " << v.epdms << "\n";
}

void PrintScore(const std::string& label, const scoring::ProposalScore& s, std::ostream& out) {
  out << std::left << std::setw(12) << label << std::fixed << std::setprecision(4);
  if (!s.valid) {
    out << "invalid: " << s.invalid_reason << "  PDMS 0\n";
    return;
  }
  out << "NC " << s.nc << "  DAC " << s.dac << "  DDC " << s.ddc << "  TTC " << s.ttc << "  C "
      << s.comfort << "  EP " << s.ep << "  PDMS " << s.pdms << "\n";
}

}  // namespace

int RunScoreCommand(const ScoreCommandOptions& options, std::ostream& out) {
  const scoring::ScoringScene scene = scoring::LoadSceneFile(options.scene_path);
  std::vector<Trajectory> plans;
  if (!options.trajectory_path.empty()) {
    plans.push_back(scoring::ParseTrajectoryJson(
        ReadFile(options.trajectory_path, "trajectory file"), options.trajectory_path));
  }
  if (!options.trajectories_path.empty()) {
    for (Trajectory& t : scoring::ParseTrajectoryJsonLines(
             ReadFile(options.trajectories_path, "trajectories file"), options.trajectories_path)) {
      plans.push_back(std::move(t));
    }
  }
  if (plans.empty()) throw std::runtime_error("wrft score: give --trajectory or --trajectories");

  scoring::ScorerConfig config;
  config.lqr.velocity_fit = scoring::ParseVelocityFit(options.lqr_velocity_fit, "--lqr-velocity-fit");
  const scoring::PdmScorer scorer(scene, config);
  const scoring::PdmClosedPlan reference = scoring::PlanPdmClosed(scorer);
  std::vector<scoring::ProposalScore> scores =
      scorer.ScorePlans(reference.reference, plans, &reference.reference_v2);
  if (options.previous_scene_path.empty() != options.previous_trajectory_path.empty()) {
    throw std::invalid_argument(
        "wrft score: --previous-scene and --previous-trajectory go together (EPDMS's EC)");
  }
  if (!options.previous_scene_path.empty()) {
    const scoring::ScoringScene previous = scoring::LoadSceneFile(options.previous_scene_path);
    const Trajectory previous_plan = scoring::ParseTrajectoryJson(
        ReadFile(options.previous_trajectory_path, "previous trajectory file"),
        options.previous_trajectory_path);
    const double gap_s = scene.ego.time_s - previous.ego.time_s;
    if (!(gap_s > 0.0 && gap_s < config.ec_max_frame_gap_s)) {
      throw std::invalid_argument(options.previous_scene_path + ": ego.time " +
                                  std::to_string(previous.ego.time_s) + " must be 0 .. " +
                                  std::to_string(config.ec_max_frame_gap_s) + " s before " +
                                  options.scene_path + "'s ego.time " +
                                  std::to_string(scene.ego.time_s));
    }
    const std::vector<scoring::SimState> previous_states =
        scoring::SimulatePlan(previous.ego, previous_plan, config.num_states, config.dt_s,
                              config.vehicle, config.lqr);
    for (scoring::ProposalScore& s : scores) {
      if (!s.valid) continue;
      s.v2.ec = scoring::TwoFrameExtendedComfort(s.states, previous_states, gap_s, config);
      s.v2.epdms = scorer.CombineEpdms(s);
    }
  }

  if (options.json) {
    nlohmann::json doc;
    doc["token"] = scene.token;
    doc["pdm_closed"] = ScoreJson(reference.reference);
    doc["pdm_closed_v2"] = SubScoresJson(reference.reference_v2);
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& s : scores) arr.push_back(ScoreJson(s));
    doc["proposals"] = arr;
    out << doc.dump(1) << "\n";
    return 0;
  }
  out << "scene " << (scene.token.empty() ? options.scene_path : scene.token) << ", "
      << scene.agents.size() << " agents, " << scene.map.lanes.size() << " lanes\n";
  PrintScore("pdm-closed", reference.reference, out);
  if (options.epdms) PrintEpdms(reference.reference_v2, out);
  for (size_t i = 0; i < scores.size(); ++i) {
    PrintScore("plan " + std::to_string(i), scores[i], out);
    if (options.epdms) PrintEpdms(scores[i], out);
  }
  return 0;
}

}  // namespace wrft::harness
