// Episode JSON files and the derived tables, summary and reports.
#include "harness/eval/results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "harness/eval/report.h"
#include "harness/eval/score_json.h"

namespace wrft::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// nuPlan's closed-loop score columns of an episode file's "cls".
const char* const kClsColumns[] = {"no_at_fault_collisions", "drivable_area_compliance",
                                   "making_progress",        "driving_direction_compliance",
                                   "progress_along_route",   "ttc_within_bound",
                                   "speed_limit_compliance", "comfortable"};

struct EventCounts {
  int all = 0, at_fault = 0, vehicle = 0, vru = 0, statics = 0;
};

EventCounts CountEvents(const json& episode) {
  EventCounts c;
  if (!episode.contains("collision_events")) return c;
  for (const json& ev : episode["collision_events"]) {
    ++c.all;
    if (!ev["at_fault"].get<bool>()) continue;
    ++c.at_fault;
    const std::string t = ev["target"];
    (t == "vehicle" ? c.vehicle : t == "vru" ? c.vru : c.statics)++;
  }
  return c;
}

// The window columns that summaries average: NAVSIM v1.1's, then kEpdmsColumns (score_json.h).
const char* const kPdmsMeanColumns[] = {"no_at_fault_collisions",
                                        "drivable_area_compliance",
                                        "ego_progress",
                                        "time_to_collision_within_bound",
                                        "comfort",
                                        "driving_direction_compliance",
                                        "score"};

std::string Base64(const std::vector<uint8_t>& data) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == data.size()) {
    const uint32_t v = data[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == data.size()) {
    const uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

void WriteAtomically(const fs::path& path, const std::string& text) {
  WriteFileAtomically(path.string(), text);
}

std::vector<json> LoadEpisodes(const std::string& out_dir) {
  std::vector<std::pair<int, json>> items;
  const fs::path dir = fs::path(out_dir) / "episodes";
  if (!fs::exists(dir)) return {};
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    // An unreadable file (a write cut short by a crash in older versions, or damaged by hand) is
    // reported and skipped, so --resume reruns that scenario instead of failing forever.
    try {
      std::ifstream in(e.path());
      json j = json::parse(in);
      const int index = j.at("index").get<int>();
      j.at("scenario").get<std::string>();
      items.push_back({index, std::move(j)});
    } catch (const std::exception& ex) {
      std::cerr << "wrft: skipping unreadable episode file " << e.path().string() << " ("
                << ex.what() << "); its scenario counts as not run\n";
    }
  }
  std::sort(items.begin(), items.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<json> out;
  for (auto& [i, j] : items) out.push_back(std::move(j));
  return out;
}

}  // namespace

void WriteEpisode(const std::string& out_dir, int index, const EpisodeResult& e,
                  const std::vector<uint8_t>& bev_png) {
  json j;
  j["index"] = index;
  j["scenario"] = e.scenario;
  j["family"] = e.family;
  j["tags"] = e.tags;
  j["mode"] = e.mode;
  j["policy"] = e.policy;
  j["ok"] = e.ok;
  j["error"] = e.error;
  j["at_fault_collisions"] = e.at_fault_collisions;
  j["executed_collisions"] = e.executed_collisions;
  j["off_road_s"] = e.off_road_s;
  j["reversing_s"] = e.reversing_s;
  j["route_completion"] = e.route_completion;
  j["comfort_violations"] = e.comfort_violations;
  j["min_ttc_s"] = e.min_ttc_s;
  j["mean_pdms"] = e.mean_pdms;
  j["mean_epdms"] = e.mean_epdms;
  json events = json::array();
  for (const CollisionEvent& c : e.collision_events) {
    events.push_back({{"step", c.step},
                      {"agent", c.agent_id},
                      {"target", c.target == CollisionTarget::kVehicle ? "vehicle"
                                 : c.target == CollisionTarget::kVru   ? "vru"
                                                                       : "static"},
                      {"at_fault", c.at_fault},
                      {"kind", c.kind}});
  }
  j["collision_events"] = events;
  if (!e.cls_name.empty()) {
    const ClosedLoopScore& c = e.cls;
    j["cls"] = {{"name", e.cls_name},
                {"score", c.score},
                {"no_at_fault_collisions", c.no_at_fault_collisions},
                {"drivable_area_compliance", c.drivable_area_compliance},
                {"making_progress", c.making_progress},
                {"driving_direction_compliance", c.driving_direction_compliance},
                {"progress_along_route", c.progress_along_route},
                {"ttc_within_bound", c.ttc_within_bound},
                {"speed_limit_compliance", c.speed_limit_compliance},
                {"comfortable", c.comfortable},
                {"ego_progress_m", c.ego_progress_m},
                {"expert_progress_m", c.expert_progress_m}};
  }
  j["teleports"] = e.teleports;
  j["wall_s"] = e.wall_s;
  j["timing_s"] = {{"sumo", e.sumo_s},
                   {"render", e.render_s},
                   {"policy", e.policy_s},
                   {"scoring", e.scoring_s},
                   {"simulated", e.simulated_s}};
  json windows = json::array();
  for (const WindowResult& w : e.windows) {
    const scoring::ProposalScore& s = w.score;
    json row = SubScoresJson(s);
    row["window"] = w.window;
    row["time_s"] = w.time_s;
    row["invalid_reason"] = s.invalid_reason;
    windows.push_back(std::move(row));
  }
  j["windows"] = windows;
  j["bev_png_base64"] = Base64(bev_png);
  j["mosaic_png_base64"] = Base64(e.worst_mosaic_png);
  const fs::path dir = fs::path(out_dir) / "episodes";
  fs::create_directories(dir);
  std::ostringstream name;
  name << std::setw(4) << std::setfill('0') << index << "_" << e.scenario << ".json";
  WriteAtomically(dir / name.str(), j.dump(1));
}

std::set<std::string> FinishedScenarios(const std::string& out_dir) {
  std::set<std::string> names;
  for (const json& j : LoadEpisodes(out_dir)) names.insert(j.at("scenario").get<std::string>());
  return names;
}

void WriteRunInfo(const std::string& out_dir, const RunInfo& info) {
  fs::create_directories(out_dir);
  json j = {{"suite", info.suite},         {"policy", info.policy},
            {"mode", info.mode},           {"seed", info.seed},
            {"scenarios", info.scenarios}, {"git_revision", info.git_revision},
            {"versions", info.versions},   {"scorer", {{"lqr_velocity_fit", info.lqr_velocity_fit}}},
            {"metric", info.metric},       {"policy_files", info.policy_files}};
  WriteAtomically(fs::path(out_dir) / "run.json", j.dump(1));
}

RunInfo ReadRunInfo(const std::string& out_dir) {
  RunInfo info;
  std::ifstream in(fs::path(out_dir) / "run.json");
  if (!in) return info;
  const json j = json::parse(in);
  info.suite = j.value("suite", "");
  info.policy = j.value("policy", "");
  info.mode = j.value("mode", "");
  info.seed = j.value("seed", 0ull);
  info.scenarios = j.value("scenarios", 0);
  info.git_revision = j.value("git_revision", "");
  info.versions = j.value("versions", std::map<std::string, std::string>{});
  if (j.contains("scorer")) info.lqr_velocity_fit = j["scorer"].value("lqr_velocity_fit", "navsim");
  info.metric = j.value("metric", "pdms");
  info.policy_files = j.value("policy_files", std::map<std::string, std::string>{});
  return info;
}

std::string ResultsMismatch(const RunInfo& recorded, const RunInfo& now) {
  // Nothing recorded (a worker that died before writing its run.json): nothing to disagree with.
  if (recorded.suite.empty() && recorded.policy.empty()) return "";
  const auto differ = [](const std::string& field, const std::string& a, const std::string& b) {
    return a == b ? std::string() : field + " ('" + a + "' against '" + b + "')";
  };
  const auto files = [](const std::map<std::string, std::string>& m) {
    std::string out;
    for (const auto& [file, sum] : m) out += (out.empty() ? "" : ", ") + file + " fnv1a64 " + sum;
    return out;
  };
  for (const std::string& d :
       {differ("suite", recorded.suite, now.suite), differ("policy", recorded.policy, now.policy),
        recorded.policy_files.empty() || now.policy_files.empty()
            ? std::string()
            : differ("policy_files", files(recorded.policy_files), files(now.policy_files)),
        differ("mode", recorded.mode, now.mode),
        differ("scorer.lqr_velocity_fit", recorded.lqr_velocity_fit, now.lqr_velocity_fit),
        differ("metric", recorded.metric, now.metric)}) {
    if (!d.empty()) return d;
  }
  return "";
}

std::string RunTotals::Describe() const {
  std::ostringstream os;
  if (finished > 0 && failed == finished) {
    os << "all " << finished << " scenario(s) failed: no mean PDMS";
    return os.str();
  }
  os << "mean PDMS " << std::fixed << std::setprecision(4) << mean_pdms << " over "
     << finished - failed << " scenario(s)";
  if (failed) os << " (" << failed << " failed)";
  return os.str();
}

RunTotals PeekEpisodes(const std::string& out_dir) {
  RunTotals t;
  double sum = 0.0;
  for (const json& e : LoadEpisodes(out_dir)) {
    ++t.finished;
    if (!e.value("ok", false)) {
      ++t.failed;
      continue;
    }
    for (const json& w : e["windows"]) {
      sum += w["score"].get<double>();
      ++t.windows;
    }
  }
  t.mean_pdms = t.windows ? sum / t.windows : 0.0;
  return t;
}

RunTotals Finalize(const std::string& out_dir) {
  const std::vector<json> episodes = LoadEpisodes(out_dir);
  const RunInfo info = ReadRunInfo(out_dir);
  std::ostringstream scores, eps;
  scores << "token,valid,no_at_fault_collisions,drivable_area_compliance,ego_progress,"
            "time_to_collision_within_bound,comfort,score,scenario,window,"
            "driving_direction_compliance";
  for (const char* c : kEpdmsColumns) scores << "," << c;
  scores << "\n";
  eps << "scenario,family,tags,ok,error,windows,mean_pdms,at_fault_collisions,executed_collisions,"
         "off_road_s,route_completion,comfort_violations,min_ttc_s,teleports,wall_s,mean_epdms,"
         "collision_overlap_s,collision_events,at_fault_collision_events,at_fault_vehicle_events,"
         "at_fault_vru_events,at_fault_static_events,not_at_fault_collision_events,cls_name,cls";
  for (const char* c : kClsColumns) eps << ",cls_" << c;
  eps << ",reversing_s\n";
  std::setprecision(6);
  // Column means over windows; a null (EC without a previous plan) or absent column is skipped
  // for that window, as NAVSIM skips NaN.
  struct Acc {
    std::map<std::string, std::pair<double, int>> sums;
    int n = 0;
    int scenarios = 0, failed = 0;
    double pdms = 0;
    void Add(const json& w) {
      auto add = [&](const char* c) {
        const auto it = w.find(c);
        if (it == w.end() || !it->is_number()) return;
        auto& [sum, count] = sums[c];
        sum += it->get<double>();
        ++count;
      };
      for (const char* c : kPdmsMeanColumns) add(c);
      for (const char* c : kEpdmsColumns) add(c);
      pdms += w["score"].get<double>();
      ++n;
    }
    json Mean() const {
      // A group whose scenarios all failed is listed as failed, not left out.
      if (n == 0)
        return json{{"windows", 0}, {"scenarios", scenarios}, {"failed_scenarios", failed},
                    {"status", failed > 0 ? "failed" : "empty"}};
      json m = {{"windows", n}, {"scenarios", scenarios}, {"failed_scenarios", failed}};
      for (const auto& [c, sc] : sums) m[c] = sc.first / sc.second;
      return m;
    }
  };
  Acc all;
  std::map<std::string, Acc> per_tag, per_family;
  json failures = json::array();
  json per_scenario = json::object(), per_scenario_epdms = json::object();
  double wall = 0, sumo = 0, render = 0, policy_s = 0, scoring_s = 0, simulated = 0;
  for (const json& e : episodes) {
    const std::string name = e["scenario"];
    std::string tags;
    for (const auto& t : e["tags"]) tags += (tags.empty() ? "" : ";") + t.get<std::string>();
    std::string error = e["error"];
    std::replace(error.begin(), error.end(), ',', ';');
    std::replace(error.begin(), error.end(), '\n', ' ');
    eps << name << "," << e["family"].get<std::string>() << "," << tags << ","
        << (e["ok"].get<bool>() ? 1 : 0) << "," << error << "," << e["windows"].size() << ","
        << e["mean_pdms"].get<double>() << "," << e["at_fault_collisions"].get<int>() << ","
        << e["executed_collisions"].get<int>() << "," << e["off_road_s"].get<double>() << ","
        << e["route_completion"].get<double>() << "," << e["comfort_violations"].get<int>() << ","
        << e["min_ttc_s"].get<double>() << "," << e["teleports"].get<int>() << ","
        << e["wall_s"].get<double>() << "," << e.value("mean_epdms", 0.0) << ","
        << 0.1 * e["executed_collisions"].get<int>();
    const EventCounts ev = CountEvents(e);
    eps << "," << ev.all << "," << ev.at_fault << "," << ev.vehicle << "," << ev.vru << ","
        << ev.statics << "," << ev.all - ev.at_fault << ",";
    if (e.contains("cls")) {
      eps << e["cls"]["name"].get<std::string>() << "," << e["cls"]["score"].get<double>();
      for (const char* c : kClsColumns) eps << "," << e["cls"][c].get<double>();
    } else {
      eps << ",";
      for (size_t i = 0; i < std::size(kClsColumns); ++i) eps << ",";
    }
    // Episode files written before the column existed have none: left empty, not 0.
    eps << ",";
    if (e.contains("reversing_s")) eps << e["reversing_s"].get<double>();
    eps << "\n";
    for (const auto& t : e["tags"]) ++per_tag[t.get<std::string>()].scenarios;
    ++per_family[e["family"].get<std::string>()].scenarios;
    if (!e["ok"].get<bool>()) {
      failures.push_back({{"scenario", name}, {"error", e["error"]}});
      for (const auto& t : e["tags"]) ++per_tag[t.get<std::string>()].failed;
      ++per_family[e["family"].get<std::string>()].failed;
      continue;
    }
    per_scenario[name] = e["mean_pdms"];
    per_scenario_epdms[name] = e.value("mean_epdms", 0.0);
    wall += e["wall_s"].get<double>();
    if (e.contains("timing_s")) {
      const json& t = e["timing_s"];
      sumo += t["sumo"].get<double>();
      render += t["render"].get<double>();
      policy_s += t["policy"].get<double>();
      scoring_s += t["scoring"].get<double>();
      simulated += t["simulated"].get<double>();
    }
    for (const json& w : e["windows"]) {
      scores << name << "_" << w["window"].get<int>() << ","
             << (w["valid"].get<bool>() ? "True" : "False") << ","
             << w["no_at_fault_collisions"].get<double>() << ","
             << w["drivable_area_compliance"].get<double>() << ","
             << w["ego_progress"].get<double>() << ","
             << w["time_to_collision_within_bound"].get<double>() << ","
             << w["comfort"].get<double>() << "," << w["score"].get<double>() << "," << name << ","
             << w["window"].get<int>() << "," << w["driving_direction_compliance"].get<double>();
      for (const char* c : kEpdmsColumns) {
        scores << ",";
        const auto it = w.find(c);
        if (it != w.end() && it->is_number()) scores << it->get<double>();
      }
      scores << "\n";
      all.Add(w);
      for (const auto& t : e["tags"]) per_tag[t.get<std::string>()].Add(w);
      per_family[e["family"].get<std::string>()].Add(w);
    }
  }
  WriteAtomically(fs::path(out_dir) / "scores.csv", scores.str());
  WriteAtomically(fs::path(out_dir) / "episodes.csv", eps.str());
  json summary;
  summary["suite"] = info.suite;
  summary["policy"] = info.policy;
  summary["mode"] = info.mode;
  summary["seed"] = info.seed;
  summary["git_revision"] = info.git_revision;
  summary["versions"] = info.versions;
  summary["scorer"] = {{"lqr_velocity_fit", info.lqr_velocity_fit}};
  summary["policy_files"] = info.policy_files;
  summary["scenarios_planned"] = info.scenarios;
  summary["scenarios_finished"] = episodes.size();
  summary["mean"] = all.Mean();
  json tags = json::object(), fams = json::object();
  for (const auto& [t, a] : per_tag) tags[t] = a.Mean();
  for (const auto& [f, a] : per_family) fams[f] = a.Mean();
  summary["per_tag"] = tags;
  summary["per_family"] = fams;
  // nuPlan's closed-loop score: an episode-level mean over the finished scenarios that have it.
  {
    std::string name;
    std::map<std::string, std::pair<double, int>> sums, family_sums;
    int events = 0, at_fault_events = 0;
    double overlap_s = 0.0;
    for (const json& e : episodes) {
      if (!e["ok"].get<bool>()) continue;
      const EventCounts ev = CountEvents(e);
      events += ev.all;
      at_fault_events += ev.at_fault;
      overlap_s += 0.1 * e["executed_collisions"].get<int>();
      if (!e.contains("cls")) continue;
      name = e["cls"]["name"];
      auto add = [](std::pair<double, int>& p, double v) { p.first += v, ++p.second; };
      add(sums["score"], e["cls"]["score"].get<double>());
      for (const char* c : kClsColumns) add(sums[c], e["cls"][c].get<double>());
      add(family_sums[e["family"].get<std::string>()], e["cls"]["score"].get<double>());
    }
    summary["collisions"] = {{"events", events},
                             {"at_fault_events", at_fault_events},
                             {"overlap_s", overlap_s}};
    if (!name.empty()) {
      json cls = {{"name", name}, {"episodes", sums["score"].second}};
      for (const auto& [k, v] : sums) cls[k] = v.first / v.second;
      json fam = json::object();
      for (const auto& [f, v] : family_sums) fam[f] = v.first / v.second;
      cls["per_family"] = fam;
      summary["closed_loop_score"] = cls;
    }
  }
  summary["per_scenario_mean_pdms"] = per_scenario;
  summary["per_scenario_mean_epdms"] = per_scenario_epdms;
  summary["metric"] = info.metric;
  // NAVSIM's human filter needs a logged human on the same window: open-loop mode has it.
  summary["epdms_human_filter"] = info.mode == "open-loop";
  summary["failures"] = failures;
  summary["timing_s"] = {{"episodes_wall", wall},
                         {"sumo", sumo},
                         {"render", render},
                         {"policy", policy_s},
                         {"scoring", scoring_s},
                         {"simulated", simulated},
                         {"other", wall - sumo - render - policy_s - scoring_s},
                         {"real_time_factor_per_process", wall > 0 ? simulated / wall : 0.0}};
  summary["note"] =
      "Means are unweighted over valid windows (NAVSIM); sub-score means do not "
      "recombine into the mean PDMS.";
  WriteAtomically(fs::path(out_dir) / "summary.json", summary.dump(1));
  WriteReports(out_dir, summary, episodes);
  RunTotals totals;
  totals.mean_pdms = all.n ? all.pdms / all.n : 0.0;
  totals.windows = all.n;
  totals.finished = static_cast<int>(episodes.size());
  totals.failed = static_cast<int>(failures.size());
  return totals;
}

RunTotals MergeRuns(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  // Every shard is checked before anything is copied: a refused merge leaves no partial run.
  RunInfo info;
  std::string first_dir;
  int planned = 0;
  for (const std::string& d : shard_dirs) {
    // A worker that died before it wrote its run.json has no episodes either: nothing to check.
    if (!fs::exists(fs::path(d) / "run.json")) continue;
    const RunInfo shard = ReadRunInfo(d);
    if (info.policy.empty()) {
      info = shard;
      first_dir = d;
    } else if (const std::string m = ResultsMismatch(info, shard); !m.empty()) {
      throw std::invalid_argument("wrft merge: shard '" + d + "' is not a shard of the run of '" +
                                  first_dir + "': its run.json differs in " + m);
    }
    planned += shard.scenarios;
  }
  fs::create_directories(fs::path(out_dir) / "episodes");
  for (const std::string& d : shard_dirs) {
    if (!fs::exists(fs::path(d) / "episodes")) continue;
    for (const auto& e : fs::directory_iterator(fs::path(d) / "episodes")) {
      if (e.path().extension() == ".json") {
        fs::copy_file(e.path(), fs::path(out_dir) / "episodes" / e.path().filename(),
                      fs::copy_options::overwrite_existing);
      }
    }
  }
  // No shard wrote a run.json: keep what out_dir holds (the parent's), so the run resumes.
  if (!info.policy.empty() || !fs::exists(fs::path(out_dir) / "run.json")) {
    info.scenarios = planned;
    WriteRunInfo(out_dir, info);
  }
  return Finalize(out_dir);
}

}  // namespace wrft::harness
