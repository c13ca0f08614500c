// yaml-cpp based loading with strict field checks (unknown keys are errors: a typo must not
// silently fall back to a default).
#include "scenarios/scenario_loader.h"

#include "core/name_or_path.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>

namespace wrft::scenarios {

namespace {
// Limits of a scenario, with their reasons in the errors that name them.
constexpr double kMaxDurationS = 3600.0;
constexpr double kMaxVehiclesPerHour = 20000.0;  // a flow of an edge: 2,400/h per lane x 8 lanes
constexpr double kMaxSpeedMps = 100.0;
constexpr int kMaxCount = 100000;  // scenarios of one family, and of one suite in all
}  // namespace

namespace fs = std::filesystem;

const char* EvalModeName(EvalMode mode) {
  switch (mode) {
    case EvalMode::kOpenLoop:
      return "open-loop";
    case EvalMode::kClosedLoopNonReactive:
      return "closed-loop-nonreactive";
    case EvalMode::kClosedLoopReactive:
      return "closed-loop-reactive";
  }
  return "unknown";
}

EvalMode EvalModeFromString(const std::string& name) {
  for (EvalMode m :
       {EvalMode::kOpenLoop, EvalMode::kClosedLoopNonReactive, EvalMode::kClosedLoopReactive}) {
    if (name == EvalModeName(m)) return m;
  }
  throw std::invalid_argument("unknown mode '" + name +
                              "'; expected open-loop, closed-loop-nonreactive or "
                              "closed-loop-reactive");
}

namespace {

// Reads fields of one YAML document, prefixing errors with file:line and the dotted field path.
class Fields {
 public:
  Fields(std::string source, std::string base_dir)
      : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& path,
                         const std::string& what) const {
    std::string where = source_;
    if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
    throw ScenarioError(where + ": " + (path.empty() ? "(document)" : path) + ": " + what);
  }
  void OnlyKeys(const YAML::Node& map, const std::string& path,
                const std::set<std::string>& allowed) const {
    if (!map.IsMap()) Fail(map, path, "expected a mapping");
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) Fail(kv.first, path, "expected a field name, got a list or mapping");
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string choices;
        for (const std::string& a : allowed) choices += (choices.empty() ? "" : ", ") + a;
        Fail(kv.first, Join(path, key), "unknown field; valid fields: " + choices);
      }
    }
  }
  YAML::Node Required(const YAML::Node& map, const std::string& key,
                      const std::string& path) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) Fail(map, Join(path, key), "missing (required field)");
    return n;
  }
  double Number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected a number");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(n, path, "expected a number, got '" + n.Scalar() + "'");
    }
  }
  double NumberOr(const YAML::Node& map, const std::string& key, const std::string& path,
                  double fallback) const {
    const YAML::Node n = map[key];
    return n.IsDefined() && !n.IsNull() ? Number(n, Join(path, key)) : fallback;
  }
  double PositiveOr(const YAML::Node& map, const std::string& key, const std::string& path,
                    double fallback) const {
    const double v = NumberOr(map, key, path, fallback);
    if (!(v > 0.0)) Fail(map[key], Join(path, key), "must be > 0");
    return v;
  }
  double NonNegativeOr(const YAML::Node& map, const std::string& key, const std::string& path,
                       double fallback) const {
    const double v = NumberOr(map, key, path, fallback);
    if (!(v >= 0.0)) Fail(map[key], Join(path, key), "must be >= 0");
    return v;
  }
  // A seed: a whole number in [0, 2^64), read exactly (a double would round seeds above 2^53).
  uint64_t SeedOr(const YAML::Node& map, const std::string& key, const std::string& path,
                  uint64_t fallback) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) return fallback;
    if (n.IsScalar()) {
      const std::string& text = n.Scalar();
      uint64_t v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec == std::errc() && end == text.data() + text.size()) return v;
    }
    const double v = Number(n, Join(path, key));  // 1e3, 12.0: whole numbers written otherwise
    if (!(v >= 0.0 && v < 18446744073709551616.0) || v != std::floor(v)) {
      Fail(n, Join(path, key), "must be a whole number from 0 to 18446744073709551615");
    }
    // Above 2^53 a double has already rounded what was written.
    if (v > 9007199254740992.0) {
      Fail(n, Join(path, key), "above 2^53 write it in plain digits (a double would round it)");
    }
    return static_cast<uint64_t>(v);
  }
  // A value in [lo, hi] ((lo, hi] when !lo_inclusive), finite; the error names the range.
  double InRangeOr(const YAML::Node& map, const std::string& key, const std::string& path,
                   double fallback, double lo, double hi, bool lo_inclusive,
                   const char* unit_and_reason) const {
    const double v = NumberOr(map, key, path, fallback);
    if (!std::isfinite(v) || v > hi || v < lo || (!lo_inclusive && v == lo)) {
      std::ostringstream range;
      range << "must be in " << (lo_inclusive ? "[" : "(") << lo << ", " << hi << "] "
            << unit_and_reason;
      Fail(map[key], Join(path, key), range.str());
    }
    return v;
  }
  // A whole number in [lo, hi].
  int WholeInRangeOr(const YAML::Node& map, const std::string& key, const std::string& path,
                     int fallback, int lo, int hi) const {
    const double v = NumberOr(map, key, path, fallback);
    if (!std::isfinite(v) || v != std::floor(v) || v < lo || v > hi) {
      Fail(map[key], Join(path, key),
           "must be a whole number in " + std::to_string(lo) + " .. " + std::to_string(hi));
    }
    return static_cast<int>(v);
  }
  std::string String(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected a string");
    return n.Scalar();
  }
  std::string StringOr(const YAML::Node& map, const std::string& key, const std::string& path,
                       const std::string& fallback) const {
    const YAML::Node n = map[key];
    return n.IsDefined() && !n.IsNull() ? String(n, Join(path, key)) : fallback;
  }
  std::vector<std::string> Strings(const YAML::Node& n, const std::string& path) const {
    std::vector<std::string> out;
    if (!n.IsDefined() || n.IsNull()) return out;
    if (!n.IsSequence()) Fail(n, path, "expected a list of strings");
    for (size_t i = 0; i < n.size(); ++i) out.push_back(String(n[i], Index(path, i)));
    return out;
  }
  // A path in the file, relative to the file's folder; must exist.
  std::string ExistingPath(const YAML::Node& n, const std::string& path, const char* what) const {
    const std::string rel = String(n, path);
    const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(base_dir_) / rel;
    if (!fs::exists(p)) Fail(n, path, std::string(what) + " '" + p.string() + "' does not exist");
    // A folder, FIFO or device would be read as garbage or block forever.
    if (!fs::is_regular_file(p))
      Fail(n, path, std::string(what) + " '" + p.string() + "' is not a regular file");
    return fs::weakly_canonical(p).string();
  }
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Index(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }
  const std::string& source() const { return source_; }
  const std::string& base_dir() const { return base_dir_; }

 private:
  std::string source_;
  std::string base_dir_;
};

YAML::Node LoadYaml(const std::string& path) {
  if (!fs::exists(path)) throw ScenarioError(path + ": file does not exist");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) +
                        ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": cannot read YAML: " + e.what());
  }
}

const std::set<std::string> kVehicleTypes = {"car", "truck", "bus", "bicycle"};
const std::set<std::string> kEventTypes = {"stopped_vehicle", "cut_in", "red_light",
                                           "pedestrian_crossing"};

ScenarioSpec ParseScenario(const YAML::Node& doc, const Fields& f) {
  f.OnlyKeys(doc, "",
             {"name", "network", "duration_s", "seed", "mode", "tags", "traffic", "ego", "events",
              "planning_period_s"});
  ScenarioSpec s;
  s.source = f.source();
  s.name = f.String(f.Required(doc, "name", ""), "name");
  s.network_path = f.ExistingPath(f.Required(doc, "network", ""), "network", "network file");
  s.duration_s = f.InRangeOr(doc, "duration_s", "", s.duration_s, 0.0, kMaxDurationS, false,
                             "s (an hour at most)");
  // A plan covers 4 s: a longer period would execute past its end.
  s.planning_period_s = f.InRangeOr(doc, "planning_period_s", "", s.planning_period_s, 0.0, 4.0,
                                    false, "s (the plan's 4 s horizon)");
  s.seed = f.SeedOr(doc, "seed", "", 0);
  if (doc["mode"].IsDefined()) {
    try {
      s.mode = EvalModeFromString(f.String(doc["mode"], "mode"));
    } catch (const std::invalid_argument& e) {
      f.Fail(doc["mode"], "mode", e.what());
    }
  }
  s.tags = f.Strings(doc["tags"], "tags");

  if (const YAML::Node t = doc["traffic"]; t.IsDefined() && !t.IsNull()) {
    f.OnlyKeys(t, "traffic", {"route_files", "flows", "pedestrians", "warmup_s"});
    s.warmup_s = f.InRangeOr(t, "warmup_s", "traffic", 0.0, 0.0, kMaxDurationS, true,
                             "s (an hour at most)");
    if (const YAML::Node rf = t["route_files"]; rf.IsDefined() && !rf.IsNull()) {
      if (!rf.IsSequence()) f.Fail(rf, "traffic.route_files", "expected a list of paths");
      for (size_t i = 0; i < rf.size(); ++i) {
        s.route_files.push_back(
            f.ExistingPath(rf[i], Fields::Index("traffic.route_files", i), "route file"));
      }
    }
    if (const YAML::Node flows = t["flows"]; flows.IsDefined() && !flows.IsNull()) {
      if (!flows.IsSequence()) f.Fail(flows, "traffic.flows", "expected a list");
      for (size_t i = 0; i < flows.size(); ++i) {
        const std::string p = Fields::Index("traffic.flows", i);
        const YAML::Node& n = flows[i];
        f.OnlyKeys(n, p,
                   {"from", "to", "vehicles_per_hour", "begin_s", "end_s", "type", "depart_lane",
                    "depart_speed"});
        FlowSpec fl;
        fl.from_edge = f.String(f.Required(n, "from", p), Fields::Join(p, "from"));
        fl.to_edge = f.String(f.Required(n, "to", p), Fields::Join(p, "to"));
        fl.vehicles_per_hour = f.InRangeOr(n, "vehicles_per_hour", p, fl.vehicles_per_hour, 0.0,
                                           kMaxVehiclesPerHour, false,
                                           "vehicles/h (about 2,400 per lane is a lane's capacity)");
        fl.begin_s = f.NonNegativeOr(n, "begin_s", p, fl.begin_s);
        fl.end_s = f.PositiveOr(n, "end_s", p, fl.end_s);
        fl.vehicle_type = f.StringOr(n, "type", p, fl.vehicle_type);
        if (!kVehicleTypes.count(fl.vehicle_type)) {
          f.Fail(n["type"], Fields::Join(p, "type"),
                 "unknown vehicle type '" + fl.vehicle_type +
                     "'; expected car, truck, bus or bicycle");
        }
        fl.depart_lane = f.StringOr(n, "depart_lane", p, fl.depart_lane);
        fl.depart_speed = f.StringOr(n, "depart_speed", p, fl.depart_speed);
        s.flows.push_back(fl);
      }
    }
    if (const YAML::Node peds = t["pedestrians"]; peds.IsDefined() && !peds.IsNull()) {
      if (!peds.IsSequence()) f.Fail(peds, "traffic.pedestrians", "expected a list");
      for (size_t i = 0; i < peds.size(); ++i) {
        const std::string p = Fields::Index("traffic.pedestrians", i);
        const YAML::Node& n = peds[i];
        f.OnlyKeys(n, p, {"from", "to", "persons_per_hour", "begin_s", "end_s"});
        PedestrianFlowSpec pf;
        pf.from_edge = f.String(f.Required(n, "from", p), Fields::Join(p, "from"));
        pf.to_edge = f.String(f.Required(n, "to", p), Fields::Join(p, "to"));
        pf.persons_per_hour = f.InRangeOr(n, "persons_per_hour", p, pf.persons_per_hour, 0.0,
                                          kMaxVehiclesPerHour, false, "persons/h");
        pf.begin_s = f.NonNegativeOr(n, "begin_s", p, pf.begin_s);
        pf.end_s = f.PositiveOr(n, "end_s", p, pf.end_s);
        s.pedestrian_flows.push_back(pf);
      }
    }
  }

  const YAML::Node ego = f.Required(doc, "ego", "");
  f.OnlyKeys(ego, "ego", {"route", "start"});
  s.ego.route_edges = f.Strings(f.Required(ego, "route", "ego"), "ego.route");
  if (s.ego.route_edges.empty()) f.Fail(ego["route"], "ego.route", "needs at least one edge");
  if (const YAML::Node st = ego["start"]; st.IsDefined() && !st.IsNull()) {
    f.OnlyKeys(st, "ego.start", {"lane", "position_m", "speed_mps"});
    // A lane index (SUMO's edges have at most a few dozen lanes; 1e30 was cast undefined).
    s.ego.start_lane_index = f.WholeInRangeOr(st, "lane", "ego.start", 0, 0, 255);
    s.ego.start_position_m =
        f.InRangeOr(st, "position_m", "ego.start", 0.0, 0.0, 1e5, true, "m (along the lane)");
    s.ego.start_speed_mps =
        f.InRangeOr(st, "speed_mps", "ego.start", 0.0, 0.0, kMaxSpeedMps, true, "m/s");
  }

  if (const YAML::Node ev = doc["events"]; ev.IsDefined() && !ev.IsNull()) {
    if (!ev.IsSequence()) f.Fail(ev, "events", "expected a list");
    for (size_t i = 0; i < ev.size(); ++i) {
      const std::string p = Fields::Index("events", i);
      const YAML::Node& n = ev[i];
      f.OnlyKeys(n, p, {"type", "time_s", "lane", "position_m", "duration_s", "tls", "from", "to"});
      EventSpec e;
      e.type = f.String(f.Required(n, "type", p), Fields::Join(p, "type"));
      if (!kEventTypes.count(e.type)) {
        f.Fail(n["type"], Fields::Join(p, "type"),
               "unknown event '" + e.type +
                   "'; expected stopped_vehicle, cut_in, red_light or pedestrian_crossing");
      }
      e.time_s = f.InRangeOr(n, "time_s", p, 0.0, 0.0, kMaxDurationS, true, "s");
      e.lane = f.StringOr(n, "lane", p, "");
      e.position_m = f.NonNegativeOr(n, "position_m", p, 0.0);
      // Absent (or null, as every other optional field): for the rest of the scenario.
      if (n["duration_s"].IsDefined() && !n["duration_s"].IsNull())
        e.duration_s = f.InRangeOr(n, "duration_s", p, e.duration_s, 0.0, kMaxDurationS, false, "s");
      e.tls = f.StringOr(n, "tls", p, "");
      e.from_edge = f.StringOr(n, "from", p, "");
      e.to_edge = f.StringOr(n, "to", p, "");
      if (e.type == "stopped_vehicle" && e.lane.empty()) f.Fail(n, p, "stopped_vehicle needs lane");
      if (e.type == "red_light" && e.tls.empty()) f.Fail(n, p, "red_light needs tls");
      if (e.type == "pedestrian_crossing" && (e.from_edge.empty() || e.to_edge.empty())) {
        f.Fail(n, p, "pedestrian_crossing needs from and to");
      }
      s.events.push_back(e);
    }
  }
  return s;
}

Fields FieldsFor(const std::string& path) {
  return Fields(path, fs::absolute(path).parent_path().string());
}

// Sets a dotted path ("traffic.flows.0.vehicles_per_hour") inside a cloned document.
void SetPath(YAML::Node root, const std::string& dotted, double value, const Fields& f,
             const YAML::Node& at) {
  YAML::Node cur;
  cur.reset(root);
  size_t start = 0;
  while (true) {
    const size_t dot = dotted.find('.', start);
    const std::string key =
        dotted.substr(start, dot == std::string::npos ? dotted.npos : dot - start);
    YAML::Node next;
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(key.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || static_cast<size_t>(idx) >= cur.size()) {
        f.Fail(at, "vary." + dotted, "'" + key + "' is not an index of the list in base");
      }
      next.reset(cur[static_cast<size_t>(idx)]);
    } else if (cur.IsMap() && cur[key].IsDefined()) {
      next.reset(cur[key]);
    } else {
      f.Fail(at, "vary." + dotted, "'" + key + "' is not a field of base");
    }
    if (dot == std::string::npos) {
      if (!next.IsScalar()) f.Fail(at, "vary." + dotted, "only numbers can be varied");
      next = value;
      return;
    }
    cur.reset(next);
    start = dot + 1;
  }
}

// yaml-cpp's own errors (a conversion the checks above did not foresee) still name the file.
template <typename F>
auto NamingTheFile(const std::string& path, F&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": " + e.what());
  }
}

std::vector<ScenarioSpec> LoadFamilyFileUnchecked(const std::string& path, int count_override,
                                                  int first_index);
SuiteSpec LoadSuiteFileUnchecked(const std::string& path, int limit);

}  // namespace

ScenarioSpec LoadScenarioFile(const std::string& path) {
  return NamingTheFile(path, [&] { return ParseScenario(LoadYaml(path), FieldsFor(path)); });
}

std::vector<ScenarioSpec> LoadFamilyFile(const std::string& path, int count_override,
                                         int first_index) {
  return NamingTheFile(path,
                       [&] { return LoadFamilyFileUnchecked(path, count_override, first_index); });
}

SuiteSpec LoadSuiteFile(const std::string& path, int limit) {
  return NamingTheFile(path, [&] { return LoadSuiteFileUnchecked(path, limit); });
}

namespace {

std::vector<ScenarioSpec> LoadFamilyFileUnchecked(const std::string& path, int count_override,
                                                  int first_index) {
  const YAML::Node doc = LoadYaml(path);
  const Fields f = FieldsFor(path);
  f.OnlyKeys(doc, "", {"family", "base", "vary", "count", "seed_base", "tags"});
  const std::string family = f.String(f.Required(doc, "family", ""), "family");
  const YAML::Node base = f.Required(doc, "base", "");
  const int count =
      count_override >= 0 ? count_override : f.WholeInRangeOr(doc, "count", "", 1, 1, kMaxCount);
  const uint64_t seed_base = f.SeedOr(doc, "seed_base", "", 0);
  {
    // Validate base once where its nodes still carry their line numbers (clones do not), so an
    // unknown or bad field of base points at its own line.
    YAML::Node probe = base;
    const bool had_name = probe["name"].IsDefined();
    if (!had_name) probe["name"] = family + "_base";
    ParseScenario(probe, f);
    if (!had_name) probe.remove("name");
  }
  std::map<std::string, std::pair<double, double>> ranges;  // sorted: a stable draw order
  std::map<std::string, YAML::Node> range_nodes;            // each key's own node, for errors
  if (const YAML::Node vary = doc["vary"]; vary.IsDefined() && !vary.IsNull()) {
    if (!vary.IsMap()) f.Fail(vary, "vary", "expected field: [low, high] pairs");
    for (const auto& kv : vary) {
      const std::string key = kv.first.as<std::string>();
      const std::string p = "vary." + key;
      if (!kv.second.IsSequence() || kv.second.size() != 2)
        f.Fail(kv.second, p, "expected [low, high]");
      const double lo = f.Number(kv.second[0], p), hi = f.Number(kv.second[1], p);
      if (hi < lo) f.Fail(kv.second, p, "high must be >= low");
      ranges[key] = {lo, hi};
      range_nodes[key] = kv.second;
    }
  }
  if (count > 0 && seed_base > UINT64_MAX - static_cast<uint64_t>(first_index + count - 1)) {
    f.Fail(doc["seed_base"], "seed_base",
           "seed_base + the last instance index would pass 18446744073709551615");
  }
  std::vector<ScenarioSpec> out;
  for (int i = first_index; i < first_index + count; ++i) {
    const uint64_t seed = seed_base + static_cast<uint64_t>(i);
    YAML::Node instance = YAML::Clone(base);
    std::mt19937_64 rng(seed);
    for (const auto& [key, range] : ranges) {
      std::uniform_real_distribution<double> u(range.first, range.second);
      SetPath(instance, key, u(rng), f, range_nodes.at(key));
    }
    char name[256];
    std::snprintf(name, sizeof(name), "%s_%03d", family.c_str(), i);
    instance["name"] = std::string(name);
    instance["seed"] = seed;
    ScenarioSpec s = ParseScenario(instance, f);
    s.family = family;
    s.family_index = i;
    for (const std::string& tag : f.Strings(doc["tags"], "tags")) s.tags.push_back(tag);
    out.push_back(std::move(s));
  }
  return out;
}

// A family file's own `count` (validated as LoadFamilyFile does), without building it.
int FamilyCount(const std::string& path) {
  return NamingTheFile(path, [&] {
    return FieldsFor(path).WholeInRangeOr(LoadYaml(path), "count", "", 1, 1, kMaxCount);
  });
}

// A suite file checked and counted, with the suites it includes, before anything is built: a
// suite too large is refused up front, and a limit stops the building, not only the running.
struct SuitePlan {
  struct FamilyEntry {
    std::string file;
    int count = 0, first_index = 0;
    std::vector<std::string> extra_tags;
  };
  std::string path;
  std::vector<std::shared_ptr<const SuitePlan>> includes;  // built first, in order, own modes
  std::vector<std::string> scenario_files;
  std::vector<FamilyEntry> families;
  bool has_mode = false;
  EvalMode mode = EvalMode::kClosedLoopNonReactive;
  int64_t planned = 0;  // scenarios in all, the included suites' too
};

constexpr size_t kMaxIncludeDepth = 32;

// `chain`: the suite files that include this one, outermost first (a cycle is an error).
// `cache`: the files planned so far by canonical path, so a suite included many times is read
// once.
using PlanCache = std::map<std::string, std::shared_ptr<const SuitePlan>>;
SuitePlan PlanSuite(const std::string& path, std::vector<std::string>& chain, PlanCache& cache,
                    std::string* name) {
  const YAML::Node doc = LoadYaml(path);
  const Fields f = FieldsFor(path);
  f.OnlyKeys(doc, "", {"name", "include", "scenarios", "families", "mode"});
  const std::string suite_name = f.String(f.Required(doc, "name", ""), "name");
  if (name) *name = suite_name;
  SuitePlan plan;
  plan.path = path;
  if (const YAML::Node n = doc["include"]; n.IsDefined() && !n.IsNull()) {
    if (!n.IsSequence()) f.Fail(n, "include", "expected a list of suite files");
    const std::string canonical = fs::weakly_canonical(path).string();
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string p = Fields::Index("include", i);
      const std::string file = f.ExistingPath(n[i], p, "suite file");  // canonical
      chain.push_back(canonical);
      for (size_t k = 0; k < chain.size(); ++k) {
        if (chain[k] != file) continue;
        std::string loop;
        for (size_t j = k; j < chain.size(); ++j) loop += chain[j] + " -> ";
        f.Fail(n[i], p, "the suite includes itself (" + loop + file + ")");
      }
      if (chain.size() > kMaxIncludeDepth)
        f.Fail(n[i], p, "includes nest deeper than " + std::to_string(kMaxIncludeDepth) + " suites");
      auto& cached = cache[file];
      if (!cached) {
        cached = std::make_shared<const SuitePlan>(
            NamingTheFile(file, [&] { return PlanSuite(file, chain, cache, nullptr); }));
      }
      chain.pop_back();
      if (cached->planned == 0) f.Fail(n[i], p, "the suite '" + file + "' lists no scenarios");
      plan.includes.push_back(cached);
      plan.planned += cached->planned;
      if (plan.planned > kMaxCount) {
        throw ScenarioError(path + ": the suite lists more than " + std::to_string(kMaxCount) +
                            " scenarios with its includes (split it into several suites)");
      }
    }
  }
  if (const YAML::Node n = doc["scenarios"]; n.IsDefined() && !n.IsNull()) {
    if (!n.IsSequence()) f.Fail(n, "scenarios", "expected a list of scenario files");
    for (size_t i = 0; i < n.size(); ++i) {
      plan.scenario_files.push_back(
          f.ExistingPath(n[i], Fields::Index("scenarios", i), "scenario file"));
    }
    plan.planned += static_cast<int64_t>(plan.scenario_files.size());
  }
  if (const YAML::Node fam = doc["families"]; fam.IsDefined() && !fam.IsNull()) {
    if (!fam.IsSequence()) f.Fail(fam, "families", "expected a list of {file, count}");
    for (size_t i = 0; i < fam.size(); ++i) {
      const std::string p = Fields::Index("families", i);
      f.OnlyKeys(fam[i], p, {"file", "count", "first_index", "tags"});
      SuitePlan::FamilyEntry e;
      e.file = f.ExistingPath(f.Required(fam[i], "file", p), Fields::Join(p, "file"), "family file");
      // Absent: the family's own count. Given: checked, never silently replaced.
      e.count = fam[i]["count"].IsDefined() ? f.WholeInRangeOr(fam[i], "count", p, 1, 1, kMaxCount)
                                            : FamilyCount(e.file);
      // Instances first_index .. first_index + count - 1 (seeds seed_base + index): suites that
      // must not share scenarios (navtrain and the benchmarks) take disjoint index ranges.
      const double first = f.NonNegativeOr(fam[i], "first_index", p, 0.0);
      if (first != std::floor(first) || first > 1e6)
        f.Fail(fam[i]["first_index"], Fields::Join(p, "first_index"), "must be a whole number in 0..1000000");
      e.first_index = static_cast<int>(first);
      // Extra tags for these instances (e.g. a measured difficulty), after the family's own.
      if (fam[i]["tags"].IsDefined()) e.extra_tags = f.Strings(fam[i]["tags"], Fields::Join(p, "tags"));
      plan.planned += e.count;
      plan.families.push_back(std::move(e));
    }
  }
  if (doc["mode"].IsDefined()) {
    try {
      plan.mode = EvalModeFromString(f.String(doc["mode"], "mode"));
    } catch (const std::invalid_argument& e) {
      f.Fail(doc["mode"], "mode", e.what());
    }
    plan.has_mode = true;
  }
  return plan;
}

// Appends the plan's scenarios to `out` until it holds `max_total`: the included suites', then
// the scenario files', then the families'. A suite's mode covers what it includes.
void BuildSuite(const SuitePlan& plan, size_t max_total, std::vector<ScenarioSpec>& out) {
  const size_t first = out.size();
  const auto room = [&] { return max_total > out.size() ? max_total - out.size() : 0; };
  for (const std::shared_ptr<const SuitePlan>& inc : plan.includes) {
    if (room() == 0) break;
    NamingTheFile(inc->path, [&] { BuildSuite(*inc, max_total, out); });
  }
  for (const std::string& file : plan.scenario_files) {
    if (room() == 0) break;
    out.push_back(LoadScenarioFile(file));
  }
  for (const SuitePlan::FamilyEntry& e : plan.families) {
    if (room() == 0) break;
    const int count = static_cast<int>(std::min<size_t>(static_cast<size_t>(e.count), room()));
    for (ScenarioSpec& s : LoadFamilyFile(e.file, count, e.first_index)) {
      s.tags.insert(s.tags.end(), e.extra_tags.begin(), e.extra_tags.end());
      out.push_back(std::move(s));
    }
  }
  if (plan.has_mode) {
    for (size_t i = first; i < out.size(); ++i) out[i].mode = plan.mode;
  }
}

SuiteSpec LoadSuiteFileUnchecked(const std::string& path, int limit) {
  SuiteSpec suite;
  suite.source = path;
  std::vector<std::string> chain;
  PlanCache cache;
  const SuitePlan plan = PlanSuite(path, chain, cache, &suite.name);
  if (plan.planned > kMaxCount) {
    throw ScenarioError(path + ": the suite lists " + std::to_string(plan.planned) +
                        " scenarios in all" + (plan.includes.empty() ? "" : ", with its includes") +
                        "; at most " + std::to_string(kMaxCount) + " (split it into several suites)");
  }
  BuildSuite(plan, limit > 0 ? static_cast<size_t>(limit) : static_cast<size_t>(kMaxCount),
             suite.scenarios);
  std::map<std::string, std::string> names;  // name -> the file it came from
  for (const ScenarioSpec& s : suite.scenarios) {
    const auto [it, fresh] = names.emplace(s.name, s.source);
    if (!fresh) {
      throw ScenarioError(path + ": scenario name '" + s.name + "' appears twice" +
                          (plan.includes.empty() ? std::string()
                                                 : " (its included suites count too: from " +
                                                       it->second + " and " + s.source + ")"));
    }
  }
  if (suite.scenarios.empty()) throw ScenarioError(path + ": the suite lists no scenarios");
  return suite;
}

}  // namespace

std::string ScenariosDir() {
  if (const char* env = std::getenv("WRFT_SCENARIOS_DIR")) return env;
  return WRFT_SCENARIOS_DIR;
}

SuiteSpec LoadSuite(const std::string& name_or_path, int limit) {
  if (LooksLikePath(name_or_path)) {
    if (!fs::is_regular_file(name_or_path))
      throw ScenarioError(name_or_path + ": suite file does not exist or is not a file");
    return LoadSuiteFile(name_or_path, limit);
  }
  const fs::path shipped = fs::path(ScenariosDir()) / "suites" / (name_or_path + ".yaml");
  if (fs::exists(shipped)) return LoadSuiteFile(shipped.string(), limit);
  std::string known;
  for (const auto& e : fs::directory_iterator(fs::path(ScenariosDir()) / "suites")) {
    if (e.path().extension() == ".yaml") known += " " + e.path().stem().string();
  }
  throw ScenarioError("unknown suite '" + name_or_path + "'; shipped suites:" + known +
                      " (or give a path to a suite file)");
}

ScenarioSpec FindScenarioInSuite(const std::string& suite, const std::string& name) {
  for (const ScenarioSpec& s : LoadSuite(suite).scenarios) {
    if (s.name == name) return s;
  }
  throw ScenarioError("no scenario '" + name + "' in suite '" + suite +
                      "' (see: wrft scenarios list --suite " + suite + ")");
}

}  // namespace wrft::scenarios
