// World on a SumoClient (embedded libsumo, or a sumo / sumo-gui process over libtraci): load
// with generated vTypes/flows, ego insertion and moveToXY, snapshots, scripted events,
// save/restore.
#include "harness/sim/world.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/sumo_angle.h"
#include "harness/sim/curve_speed.h"
#include "harness/sim/sumo_client.h"
#include "harness/sim/sumo_home.h"
#include "harness/sim/sumo_map.h"
#include "scoring/centerline.h"
#include "scoring/map_index.h"
#include "scoring/path.h"
#include "scoring/vehicle_params.h"

namespace wrft::harness {

namespace fs = std::filesystem;

namespace {

// libsumo is a process-wide singleton, and libtraci has one default connection: one World of
// each kind at a time.
std::atomic<bool> g_embedded_world_open{false};
std::atomic<bool> g_remote_world_open{false};

std::atomic<bool>& OpenFlag(const WorldOptions& o) {
  return o.sumo_binary.empty() ? g_embedded_world_open : g_remote_world_open;
}
const char* kEgoId = "ego";
constexpr double kSumoPassengerMaxSpeedMps = 55.55;
const char* kEgoRouteId = "wrft_ego_route";

std::string Num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// A length for a message: to the centimetre, no float noise and no trailing zeros (237.52, not
// 237.52000000000001; 500, not 500.00).
std::string Metres(double v) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << v;
  std::string text = os.str();
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

// Edges of a .net.xml's text (non-internal) with the indices of their car lanes, by scanning it:
// lets us name a bad edge before SUMO and pick departure lanes ourselves.
std::string ReadNetworkText(const std::string& net_path) {
  std::ifstream in(net_path);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::map<std::string, std::vector<int>> NetworkEdges(const std::string& text) {
  std::map<std::string, std::vector<int>> edges;
  static const std::regex edge_re("<edge id=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), edge_re);
       it != std::sregex_iterator(); ++it) {
    const std::string id = (*it)[1];
    if (!id.empty() && id[0] != ':') edges[id];
  }
  static const std::regex lane_re("<lane id=\"([^\"]+)_([0-9]+)\"([^>]*)>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), lane_re);
       it != std::sregex_iterator(); ++it) {
    auto e = edges.find((*it)[1]);
    const std::string attrs = (*it)[3];
    if (e == edges.end() || attrs.find("allow=\"pedestrian\"") != std::string::npos) continue;
    e->second.push_back(std::stoi((*it)[2]));
  }
  return edges;
}

// The traffic-light ids of a .net.xml's text.
std::set<std::string> NetworkTrafficLights(const std::string& text) {
  std::set<std::string> ids;
  static const std::regex tls_re("<tlLogic id=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tls_re);
       it != std::sregex_iterator(); ++it) {
    ids.insert((*it)[1]);
  }
  return ids;
}

// Work folders ("wrft-world-<pid>-<n>") of processes that no longer exist: a worker killed with
// -9 cannot remove its own. Removed once per process, at its first World (a forked child is
// another process: it sweeps again).
void RemoveStaleWorkFolders() {
  static pid_t swept_by = 0;
  if (swept_by == ::getpid()) return;
  swept_by = ::getpid();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("wrft-world-", 0) != 0) continue;
    const std::string rest = name.substr(11);
    const std::string pid_text = rest.substr(0, rest.find('-'));
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours
    fs::remove_all(e.path(), ec);
  }
}

void CheckEdge(const std::map<std::string, std::vector<int>>& edges, const std::string& edge,
               const std::string& where) {
  if (edges.count(edge)) return;
  std::string known;
  int n = 0;
  for (const auto& [e, lanes] : edges) {
    if (n++ == 12) {
      known += ", ...";
      break;
    }
    known += (known.empty() ? "" : ", ") + e;
  }
  throw std::runtime_error(where + ": unknown edge '" + edge + "'; the network's edges: " + known);
}

AgentClass ClassOfVehicle(const std::string& vclass) {
  if (vclass == "truck" || vclass == "trailer" || vclass == "delivery") return AgentClass::kTruck;
  if (vclass == "bus" || vclass == "coach") return AgentClass::kBus;
  if (vclass == "bicycle" || vclass == "moped" || vclass == "motorcycle")
    return AgentClass::kBicycle;
  if (vclass == "pedestrian") return AgentClass::kPedestrian;
  return AgentClass::kCar;
}

// The warm-up in whole SUMO steps; the ego appears one step after it (StartSimulation).
int WarmupSteps(const scenarios::ScenarioSpec& s, double step_s) {
  return static_cast<int>(std::lround(s.warmup_s / step_s));
}

// The first step at or after an event's time (when RunEvents first sees it), in steps after the
// ego appeared.
int64_t EventStep(double event_time_s, double step_s) {
  return static_cast<int64_t>(std::max(0.0, std::ceil(event_time_s / step_s - 1e-9)));
}

// How long SUMO may keep a stopped_vehicle car waiting because a vehicle is on its spot (one
// driving over it clears a car's length in well under this) before the scenario fails.
constexpr double kStoppedVehicleWaitS = 2.0;

// The SUMO id of the vehicle or person an event adds ("event<i>").
std::string EventObjectId(size_t event_index) {
  return "event" + std::to_string(event_index);
}

// A lane id "<edge>_<index>" split at its last '_' (index empty when there is none).
struct LaneIdParts {
  std::string edge;
  std::string index;
};
LaneIdParts SplitLaneId(const std::string& lane_id) {
  const size_t us = lane_id.rfind('_');
  if (us == std::string::npos) return {lane_id, ""};
  return {lane_id.substr(0, us), lane_id.substr(us + 1)};
}

// The traffic drawn with wrft's own seeded generator, written as explicit trips and persons (and
// the standing cars of stopped_vehicle events):
// Poisson arrivals per flow, a departure lane and a speed factor per vehicle, a walking speed per
// pedestrian. SUMO itself draws no random numbers (sigma = 0, speedDev = 0), so the seed alone
// decides the traffic and the same seed gives the same run, bit for bit.
void WriteTraffic(const scenarios::ScenarioSpec& s, uint64_t seed,
                  const std::map<std::string, std::vector<int>>& edges, double step_s,
                  const fs::path& route_file) {
  const scoring::VehicleParams ego;
  std::mt19937_64 rng(seed);
  const double horizon_s = s.warmup_s + s.duration_s + 30.0;  // nothing departing later matters
  // Departures half a step after a step time, so rounding never moves one across a step.
  auto quantise = [&](double t) { return (std::floor(t / step_s) + 0.5) * step_s; };
  struct Entry {
    double depart_s;
    std::string xml;
  };
  std::vector<Entry> entries;
  for (size_t i = 0; i < s.flows.size(); ++i) {
    const scenarios::FlowSpec& f = s.flows[i];
    std::exponential_distribution<double> gap(f.vehicles_per_hour / 3600.0);
    std::normal_distribution<double> speed_factor(1.0, 0.1);
    const std::vector<int>& lanes = edges.at(f.from_edge);
    std::uniform_int_distribution<size_t> pick(0, lanes.empty() ? 0 : lanes.size() - 1);
    int n = 0;
    for (double t = f.begin_s + gap(rng); t < std::min(f.end_s, horizon_s); t += gap(rng)) {
      const double factor = std::clamp(speed_factor(rng), 0.8, 1.2);
      std::string lane = f.depart_lane;
      if (lane == "random") lane = lanes.empty() ? "best" : std::to_string(lanes[pick(rng)]);
      std::ostringstream x;
      x << "  <trip id=\"flow" << i << "." << n++ << "\" type=\"" << f.vehicle_type
        << "\" depart=\"" << Num(quantise(t)) << "\" from=\"" << f.from_edge << "\" to=\""
        << f.to_edge << "\" departLane=\"" << lane << "\" departSpeed=\"" << f.depart_speed
        << "\" speedFactor=\"" << Num(factor) << "\"/>\n";
      entries.push_back({quantise(t), x.str()});
    }
  }
  for (size_t i = 0; i < s.pedestrian_flows.size(); ++i) {
    const scenarios::PedestrianFlowSpec& p = s.pedestrian_flows[i];
    std::exponential_distribution<double> gap(p.persons_per_hour / 3600.0);
    std::normal_distribution<double> walking_speed(1.3, 0.15);
    int n = 0;
    for (double t = p.begin_s + gap(rng); t < std::min(p.end_s, horizon_s); t += gap(rng)) {
      std::ostringstream x;
      x << "  <person id=\"peds" << i << "." << n++ << "\" type=\"ped\" depart=\""
        << Num(quantise(t)) << "\">\n    <walk from=\"" << p.from_edge << "\" to=\"" << p.to_edge
        << "\" speed=\"" << Num(std::clamp(walking_speed(rng), 0.8, 1.8)) << "\"/>\n  </person>\n";
      entries.push_back({quantise(t), x.str()});
    }
  }
  // stopped_vehicle events: the car departs, standing, at the first step at or after the event's
  // time (time 0 is the step at which the ego appears, after the warm-up). Added through TraCI at
  // that time, SUMO ran its full insertion checks and kept the car waiting while any follower (an
  // IDM ego at 19 m/s wants about 105 m) could not brake for it: it appeared 6.5-7 s late, next to
  // the ego. A scenario's standing car stands where it says from when it says; only a vehicle
  // physically on the spot can delay it, and RunEvents fails the scenario after 2 s of that.
  // In SUMO's whole milliseconds, as SUMO counts its time (a step of 0.1 s is 100 ms exactly).
  const int64_t step_ms = std::llround(step_s * 1000.0);
  const int64_t t0_ms = (WarmupSteps(s, step_s) + 1) * step_ms;
  for (size_t i = 0; i < s.events.size(); ++i) {
    const scenarios::EventSpec& e = s.events[i];
    if (e.type != "stopped_vehicle") continue;
    const LaneIdParts lane = SplitLaneId(e.lane);
    const double depart_s =
        static_cast<double>(t0_ms + EventStep(e.time_s, step_s) * step_ms) / 1000.0;
    std::ostringstream x;
    x << "  <vehicle id=\"" << EventObjectId(i) << "\" type=\"car\" depart=\"" << Num(depart_s)
      << "\" departLane=\"" << lane.index << "\" departPos=\"" << Num(e.position_m)
      << "\" departSpeed=\"0\" insertionChecks=\"collision\">\n    <route edges=\"" << lane.edge
      << "\"/>\n  </vehicle>\n";
    entries.push_back({depart_s, x.str()});
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.depart_s < b.depart_s; });
  std::ostringstream x;
  x << "<routes>\n"
    << "  <vType id=\"ego\" vClass=\"passenger\" length=\"" << ego.LengthM() << "\" width=\""
    << ego.width_m << "\" height=\"" << ego.height_m
    // SUMO's own ego (the sumo-expert "human") follows with IDM, whose acceleration changes
    // smoothly, at PDM-Closed's comfortable limits; Krauss switches between full acceleration and
    // none from one 0.1 s step to the next, which no human does and every jerk check fails. It
    // stops 2.5 m behind a standing car (SUMO's default minGap, a human's gap): at 0.5 m, the
    // LQR-tracked replay of its 4 s plan ran into the car it had stopped behind (NC 0).
    << "\" minGap=\"2.5\" sigma=\"0\" speedDev=\"0\" carFollowModel=\"IDM\" accel=\"1.5\" "
       "decel=\"3.0\" color=\"1,0,0\"/>\n"
    << "  <vType id=\"car\" vClass=\"passenger\" length=\"4.6\" width=\"1.85\" height=\"1.5\" "
       "sigma=\"0\" speedDev=\"0\"/>\n"
    << "  <vType id=\"truck\" vClass=\"truck\" length=\"9.0\" width=\"2.5\" height=\"3.2\" "
       "sigma=\"0\" speedDev=\"0\"/>\n"
    << "  <vType id=\"bus\" vClass=\"bus\" length=\"12.0\" width=\"2.55\" height=\"3.0\" "
       "sigma=\"0\" speedDev=\"0\"/>\n"
    << "  <vType id=\"bicycle\" vClass=\"bicycle\" length=\"1.8\" width=\"0.65\" height=\"1.7\" "
       "sigma=\"0\" speedDev=\"0\"/>\n"
    << "  <vType id=\"ped\" vClass=\"pedestrian\" length=\"0.4\" width=\"0.6\" height=\"1.75\" "
       "speedDev=\"0\"/>\n";
  for (const Entry& e : entries) x << e.xml;
  x << "</routes>\n";
  std::ofstream(route_file) << x.str();
}

}  // namespace

// A saved state is the number of steps taken and wrft's ego: Restore rebuilds SUMO's state by
// reloading the scenario and replaying the recorded ego inputs, which is exact because the run
// is deterministic (libsumo 1.15's own saveState/loadState is not: it drops transient vehicle
// state and shifts insertions; measured drift up to 100 m within 5 s).
struct World::SavedState {
  size_t steps = 0;
  EgoState ego;
  WorldCounters counters;
};

struct World::Impl {
  std::unique_ptr<SumoClient> sumo;
  scenarios::ScenarioSpec scenario;
  WorldOptions options;
  fs::path work_dir;
  const Map* map = nullptr;
  Route route;
  EgoState ego;
  double t0_s = 0.0;  // SUMO time when the ego appeared
  bool ego_inserted = false;
  bool ego_left = false;  // SUMO's own ego (ego_driven_by_sumo) reached its route's end
  std::vector<char> events_done;
  // stopped_vehicle events whose time has come: held at speed 0 once SUMO has placed them.
  struct FrozenVehicle {
    std::string id;
    size_t event_index = 0;
    bool placed = false;
  };
  std::vector<FrozenVehicle> frozen_vehicles;
  DrivingCommand last_command = DrivingCommand::kStraight;
  // The lanes of the route's edges (not connectors), id = the edge's index in route.edge_ids: the
  // edge under an ego that is not in SUMO (RouteEdgeUnder). Built on first use.
  std::optional<scoring::PolygonLayer> route_edge_lanes;
  WorldCounters counters;
  // What it takes to rebuild the simulation from scratch (Restore).
  std::vector<std::string> load_args;
  int warmup_steps = 0;
  std::string ego_depart_lane, ego_depart_pos, ego_depart_speed;
  EgoState start_ego;
  std::vector<EgoState> inputs;  // wrft's ego at every Step since the start
  bool replaying = false;        // Restore re-runs steps whose incidents were logged already
  // SUMO's own ego (ego_driven_by_sumo): its route's centreline, whose curves cap its speed as a
  // human's (CurveSpeedCapMps), and the cap last given to SUMO.
  scoring::Path human_path;
  double human_speed_cap_mps = -1.0;
  // SUMO's own ego as a car: SUMO puts its front bumper on the lane and its heading along the
  // chord to its back bumper, so a point a fixed distance behind the front slides sideways in a
  // turn; the rear axle here is towed by the front axle instead (a kinematic bicycle's, which
  // only moves along its heading). Valid once human_tracked.
  Pose2 human_X_W_rear_axle;
  bool human_tracked = false;

  // Warm-up, ego insertion and the first step; loads SUMO first unless `loaded`.
  void StartSimulation(bool loaded);
  void StepOnce();
  void RunEvents();
  void DetectEgoInsertion();
  void SyncEgoToSumo();
  void FollowHuman();
  void TowHumanRearAxle(const SumoObjectState& sumo_ego);
  void CapHumanSpeedForCurves(const Point2& front_bumper);
  // The route edge one of whose lanes holds p (the first along the route), "" when none does (on
  // a junction's connector, or off the route).
  std::string RouteEdgeUnder(const Point2& p);
};

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

World::~World() {
  if (impl_->options.keep_sumo_process && !impl_->options.sumo_binary.empty()) {
    ParkRemoteSumoClient(std::move(impl_->sumo), impl_->options.sumo_binary,
                         impl_->options.sumo_extra_args);
  } else {
    try {
      impl_->sumo->Close();
    } catch (...) {
    }
  }
  std::error_code ignored;
  fs::remove_all(impl_->work_dir, ignored);
  OpenFlag(impl_->options) = false;
}

std::unique_ptr<World> World::Open(const scenarios::ScenarioSpec& s, uint64_t seed,
                                   const WorldOptions& options) {
  if (OpenFlag(options).exchange(true)) {
    throw std::runtime_error(
        options.sumo_binary.empty()
            ? "World::Open: a World is already open in this process (libsumo allows one "
              "simulation per process; close it first or use another process)"
            : "World::Open: a World on a SUMO process is already open in this process (one "
              "libtraci connection; close it first)");
  }
  auto impl = std::make_unique<Impl>();
  std::unique_ptr<SumoClient> kept;
  if (!options.sumo_binary.empty()) {
    kept = TakeParkedRemoteSumoClient(options.sumo_binary, options.sumo_extra_args);
  }
  impl->scenario = s;
  impl->options = options;
  impl->events_done.assign(s.events.size(), 0);
  static std::atomic<int> counter{0};
  RemoveStaleWorkFolders();
  impl->work_dir = fs::temp_directory_path() /
                   ("wrft-world-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  try {
    fs::create_directories(impl->work_dir);
    EnsureSumoHome();
    if (!fs::exists(s.network_path)) {
      throw std::runtime_error(s.source + ": network: file '" + s.network_path +
                               "' does not exist");
    }
    if (!fs::is_regular_file(s.network_path)) {
      throw std::runtime_error(s.source + ": network: '" + s.network_path +
                               "' is not a regular file");
    }
    const std::string network_text = ReadNetworkText(s.network_path);
    const std::map<std::string, std::vector<int>> edges = NetworkEdges(network_text);
    if (edges.empty()) {
      throw std::runtime_error(s.source + ": network: '" + s.network_path +
                               "' holds no edges (is it a SUMO .net.xml written by netconvert?)");
    }
    // Every id an event names, before SUMO sees it (SUMO's own message names neither the file
    // nor the field).
    const std::set<std::string> lights = NetworkTrafficLights(network_text);
    for (size_t i = 0; i < s.events.size(); ++i) {
      const scenarios::EventSpec& e = s.events[i];
      const std::string where = s.source + ": events[" + std::to_string(i) + "]";
      if (e.type == "stopped_vehicle") {
        const auto [edge, index] = SplitLaneId(e.lane);
        CheckEdge(edges, edge, where + ".lane '" + e.lane + "'");
        const std::vector<int>& car_lanes = edges.at(edge);
        if (index.empty() || index.size() > 4 ||
            index.find_first_not_of("0123456789") != std::string::npos ||
            std::find(car_lanes.begin(), car_lanes.end(), std::stoi(index)) == car_lanes.end()) {
          throw std::runtime_error(where + ".lane: '" + e.lane + "' is not a car lane of edge '" +
                                   edge + "' (lanes are <edge>_<index>)");
        }
      } else if (e.type == "pedestrian_crossing") {
        CheckEdge(edges, e.from_edge, where + ".from");
        CheckEdge(edges, e.to_edge, where + ".to");
      } else if (e.type == "red_light" && !lights.count(e.tls)) {
        std::string known;
        for (const std::string& id : lights) known += (known.empty() ? "" : ", ") + id;
        throw std::runtime_error(where + ".tls: unknown traffic light '" + e.tls +
                                 "'; the network's: " + (known.empty() ? "none" : known));
      }
    }
    for (size_t i = 0; i < s.ego.route_edges.size(); ++i) {
      CheckEdge(edges, s.ego.route_edges[i], s.source + ": ego.route[" + std::to_string(i) + "]");
    }
    for (size_t i = 0; i < s.flows.size(); ++i) {
      const std::string where = s.source + ": traffic.flows[" + std::to_string(i) + "]";
      CheckEdge(edges, s.flows[i].from_edge, where + ".from");
      CheckEdge(edges, s.flows[i].to_edge, where + ".to");
    }
    for (size_t i = 0; i < s.pedestrian_flows.size(); ++i) {
      const std::string where = s.source + ": traffic.pedestrians[" + std::to_string(i) + "]";
      CheckEdge(edges, s.pedestrian_flows[i].from_edge, where + ".from");
      CheckEdge(edges, s.pedestrian_flows[i].to_edge, where + ".to");
    }
    const fs::path traffic_file = impl->work_dir / "traffic.rou.xml";
    WriteTraffic(s, seed, edges, options.step_s, traffic_file);
    std::string routes = traffic_file.string();
    for (const std::string& r : s.route_files) routes += "," + r;
    impl->load_args = {"-n",
                       s.network_path,
                       "-r",
                       routes,
                       "--step-length",
                       Num(options.step_s),
                       "--seed",
                       std::to_string(seed % 2147483647),
                       "--no-step-log",
                       "true",
                       "--no-warnings",
                       "true",
                       "--duration-log.disable",
                       "true",
                       "--collision.action",
                       "warn",
                       "--xml-validation",
                       "never",
                       "--device.rerouting.probability",
                       "0",
                       // Lane changes move sideways over this many seconds instead of jumping a
                       // lane in one step (agents and SUMO's own ego alike).
                       "--lanechange.duration",
                       Num(kLaneChangeDurationS),
                       "--begin",
                       "0"};
    if (kept) {
      try {
        kept->Reload(impl->load_args);  // the kept SUMO process loads this scenario
        impl->sumo = std::move(kept);
      } catch (const std::exception&) {
        try {
          kept->Close();  // gone (a closed window): start a new one below
        } catch (...) {
        }
      }
    }
    try {
      if (!impl->sumo) {
        impl->sumo = options.sumo_binary.empty()
                         ? MakeEmbeddedSumoClient()
                         : MakeRemoteSumoClient(options.sumo_binary, options.sumo_extra_args);
        impl->sumo->Start(impl->load_args);
      }
    } catch (const std::exception& e) {
      if (!options.sumo_binary.empty()) {
        throw std::runtime_error(s.source + ": could not start '" + options.sumo_binary +
                                 "' and load network '" + s.network_path +
                                 "' over TraCI: " + e.what());
      }
      // With route files, their content is as likely the cause as the network: name them.
      std::string route_files;
      for (const std::string& f : s.route_files) route_files += (route_files.empty() ? "" : ", ") + f;
      throw std::runtime_error(
          s.source + ": SUMO 1.15 could not load network '" + s.network_path + "' with its traffic" +
          (route_files.empty() ? "" : " (traffic.route_files: " + route_files + ")") + ": " +
          e.what() +
          (route_files.empty() ? " (a network written by a SUMO newer than 1.15 can fail to load; "
                                 "rebuild it from its sources with this SUMO)"
                               : ""));
    }
    impl->map = &ExtractSumoMap(s.network_path, *impl->sumo);
    try {
      impl->route = BuildRoute(*impl->map, s.ego.route_edges, s.source);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
    // Ego start: rear axle at start_position_m along the start lane.
    const std::string& first_edge = s.ego.route_edges.front();
    const int lanes = impl->sumo->EdgeLaneCount(first_edge);
    if (s.ego.start_lane_index >= lanes) {
      throw std::runtime_error(s.source + ": ego.start.lane: edge '" + first_edge + "' has " +
                               std::to_string(lanes) + " lanes (0.." + std::to_string(lanes - 1) +
                               "), not " + std::to_string(s.ego.start_lane_index));
    }
    const std::string lane_id = first_edge + "_" + std::to_string(s.ego.start_lane_index);
    if (!impl->map->FindLane(lane_id)) {
      throw std::runtime_error(s.source + ": ego.start.lane: lane '" + lane_id +
                               "' does not allow cars (a sidewalk or bike lane); choose another "
                               "index of edge '" +
                               first_edge + "'");
    }
    const double lane_length = impl->sumo->LaneLength(lane_id);
    // Where events put their vehicle or person: along the lane they name (SUMO's own message,
    // "Invalid departure position.", names neither the file nor the event).
    for (size_t i = 0; i < s.events.size(); ++i) {
      const scenarios::EventSpec& e = s.events[i];
      std::string lane;
      if (e.type == "stopped_vehicle") lane = e.lane;
      if (e.type == "pedestrian_crossing") lane = e.from_edge + "_0";
      if (lane.empty()) continue;
      const double length = impl->sumo->LaneLength(lane);
      if (!(e.position_m >= 0.0 && e.position_m <= length)) {
        throw std::runtime_error(s.source + ": events[" + std::to_string(i) + "].position_m: " +
                                 Metres(e.position_m) + " m is not on lane '" + lane + "' (0 .. " +
                                 Metres(length) + " m)");
      }
    }
    const scoring::VehicleParams vehicle;
    if (s.ego.start_position_m + vehicle.front_length_m > lane_length) {
      throw std::runtime_error(s.source + ": ego.start.position_m: " +
                               Metres(s.ego.start_position_m) + " m puts the ego's front beyond lane '" +
                               lane_id + "' (" + Metres(lane_length) +
                               " m long; the rear axle can be at most " +
                               Metres(lane_length - vehicle.front_length_m) + " m)");
    }
    // SUMO refuses to insert its ego (reactive runs, the human's log) faster than the lane's
    // limit; the scenario is refused in every mode, so that it does not pass in one and fail in
    // another.
    if (const double limit = impl->sumo->LaneMaxSpeed(lane_id); s.ego.start_speed_mps > limit) {
      throw std::runtime_error(s.source + ": ego.start.speed_mps: " + Metres(s.ego.start_speed_mps) +
                               " m/s is above the speed limit of lane '" + lane_id + "' (" +
                               Metres(limit) + " m/s), where SUMO refuses the ego's departure; "
                               "start at most at the limit");
    }
    impl->warmup_steps = WarmupSteps(s, options.step_s);
    impl->ego_depart_lane = std::to_string(s.ego.start_lane_index);
    impl->ego_depart_pos = Num(s.ego.start_position_m + vehicle.front_length_m);
    impl->ego_depart_speed = Num(s.ego.start_speed_mps);
    // Where the start is, from the lane's own centerline.
    const Lane* lane = impl->map->FindLane(lane_id);
    const scoring::Path path(lane->centerline);
    impl->start_ego.X_W_rear_axle = path.PoseAt(s.ego.start_position_m);
    impl->start_ego.velocity_body_mps = {s.ego.start_speed_mps, 0.0};
    if (options.ego_driven_by_sumo) {
      const scoring::MapIndex index = scoring::BuildMapIndex(*impl->map, impl->route);
      impl->human_path = scoring::FindCenterline(*impl->map, impl->route,
                                                 impl->start_ego.X_W_rear_axle, index, vehicle,
                                                 1000)
                             .path;
    }
    impl->StartSimulation(/*loaded=*/true);
  } catch (...) {
    try {
      if (impl->sumo) impl->sumo->Close();
    } catch (...) {
    }
    std::error_code ignored;
    fs::remove_all(impl->work_dir, ignored);
    OpenFlag(options) = false;
    throw;
  }
  return std::unique_ptr<World>(new World(std::move(impl)));
}

void World::Impl::DetectEgoInsertion() {
  if (!options.ego_in_sumo || ego_inserted) return;
  const std::vector<std::string> ids = sumo->VehicleIds();
  ego_inserted = std::find(ids.begin(), ids.end(), kEgoId) != ids.end();
  if (!ego_inserted || options.ego_driven_by_sumo) return;
  sumo->SetSpeedMode(kEgoId, 0);       // no safety checks: wrft drives
  sumo->SetLaneChangeMode(kEgoId, 0);  // no own lane changes
}

// Called only right before a SUMO step: libsumo 1.15 keeps a raw pointer to every vehicle moved
// by moveToXY until the next step, and does not clear it on close, so a moveToXY not followed by
// a step would crash the next simulation that has an "ego".
void World::Impl::SyncEgoToSumo() {
  if (!options.ego_in_sumo || !ego_inserted || options.ego_driven_by_sumo) return;
  const scoring::VehicleParams vehicle;
  const Pose2& X = ego.X_W_rear_axle;
  const Point2 front = X * Point2{vehicle.front_length_m, 0.0};
  const double angle_deg = YawRadToSumoAngleDeg(X.yaw_rad);
  // keepRoute = 2: placed exactly where wrft says (keepRoute = 1 would snap the front bumper onto
  // the lane's centerline, cm to dm off on curves); SUMO still matches it to the nearest lane
  // within 5 m, preferring its route, so traffic sees and reacts to it; further off it is off-road.
  sumo->MoveToXY(kEgoId, front.x, front.y, angle_deg, 2, 5.0);
  const double speed = std::max(0.0, ego.velocity_body_mps.x);
  sumo->SetSpeed(kEgoId, speed);
  sumo->SetPreviousSpeed(kEgoId, speed, ego.acceleration_body_mps2.x);
}

// After every SUMO step, SUMO's own ego (ego_driven_by_sumo) read once: its rear axle towed
// behind its front axle, and its top speed for the curves ahead.
void World::Impl::FollowHuman() {
  if (!options.ego_driven_by_sumo || !ego_inserted || ego_left) return;
  const std::vector<std::string> ids = sumo->VehicleIds();
  if (std::find(ids.begin(), ids.end(), kEgoId) == ids.end()) return;
  const SumoObjectState e = sumo->Vehicle(kEgoId);
  TowHumanRearAxle(e);
  CapHumanSpeedForCurves(e.position);
}

// The front axle is where SUMO's front bumper is, less the front overhang along SUMO's heading
// (on the lane, as a driver steering along it puts it); the rear axle follows it at the wheel base
// like a towed axle (the exact kinematic bicycle path in the limit of small steps).
void World::Impl::TowHumanRearAxle(const SumoObjectState& e) {
  const scoring::VehicleParams vehicle;
  const double sumo_yaw = SumoAngleDegToYawRad(e.angle_deg);
  const double overhang = vehicle.front_length_m - vehicle.wheel_base_m;
  const Point2 front_axle{e.position.x - overhang * std::cos(sumo_yaw),
                          e.position.y - overhang * std::sin(sumo_yaw)};
  if (!human_tracked) {
    human_X_W_rear_axle = {front_axle.x - vehicle.wheel_base_m * std::cos(sumo_yaw),
                           front_axle.y - vehicle.wheel_base_m * std::sin(sumo_yaw), sumo_yaw};
    human_tracked = true;
    return;
  }
  const double dx = front_axle.x - human_X_W_rear_axle.x, dy = front_axle.y - human_X_W_rear_axle.y;
  const double d = std::hypot(dx, dy);
  if (d < 1e-9) return;
  const double yaw = std::atan2(dy, dx);
  human_X_W_rear_axle = {front_axle.x - vehicle.wheel_base_m * dx / d,
                         front_axle.y - vehicle.wheel_base_m * dy / d, yaw};
}

// SUMO drives a junction's connector at its speed limit, which netconvert sets for a lateral
// acceleration of 5.5 m/s^2 (6.6 m/s round a 5.75 m corner, where a person slows to about 4):
// the LQR replay of such a turn's 4 s plan then leaves the road. SUMO's ego gets a human's curve
// speed (from its front bumper's place on the route) as its top speed for the next step instead;
// its IDM brakes and accelerates towards it.
void World::Impl::CapHumanSpeedForCurves(const Point2& front_bumper) {
  if (human_path.empty()) return;
  const double s_m = human_path.Project(front_bumper);
  // SUMO's default top speed of a passenger car when no curve is ahead.
  const double cap = std::min(CurveSpeedCapMps(human_path, s_m), kSumoPassengerMaxSpeedMps);
  if (cap == human_speed_cap_mps) return;
  sumo->SetMaxSpeed(kEgoId, cap);
  human_speed_cap_mps = cap;
}

void World::Impl::RunEvents() {
  const double t = sumo->TimeS() - t0_s;
  for (size_t i = 0; i < scenario.events.size(); ++i) {
    const scenarios::EventSpec& e = scenario.events[i];
    if (events_done[i] == 2 || e.time_s > t + 1e-9) continue;
    const std::string id = EventObjectId(i);
    try {
      if (e.type == "stopped_vehicle" && events_done[i] == 0) {
        // The car itself departs from the route file (WriteTraffic) in the coming step.
        frozen_vehicles.push_back({id, i, false});
        events_done[i] = 2;
      } else if (e.type == "cut_in" && events_done[i] == 0) {
        events_done[i] = 2;
        if (!ego_inserted) continue;
        const std::string ego_edge = sumo->VehicleRoad(kEgoId);
        const int ego_index = sumo->VehicleLaneIndex(kEgoId);
        const double ego_pos = sumo->VehicleLanePosition(kEgoId);
        std::string best;
        double best_gap = 30.0;
        for (const std::string& v : sumo->VehicleIds()) {
          if (v == kEgoId || sumo->VehicleRoad(v) != ego_edge) continue;
          if (std::abs(sumo->VehicleLaneIndex(v) - ego_index) != 1) continue;
          const double gap = sumo->VehicleLanePosition(v) - ego_pos;
          if (gap > 0.0 && gap < best_gap) best_gap = gap, best = v;
        }
        if (!best.empty()) {
          sumo->SetLaneChangeMode(best, 0);
          sumo->ChangeLane(best, ego_index, 5.0);
        }
      } else if (e.type == "red_light") {
        if (events_done[i] == 0) {
          const std::string state = sumo->TrafficLightState(e.tls);
          sumo->SetTrafficLightState(e.tls, std::string(state.size(), 'r'));
          events_done[i] = 1;
        } else if (t >= e.time_s + e.duration_s) {
          sumo->SetTrafficLightProgram(e.tls, "0");
          events_done[i] = 2;
        }
      } else if (e.type == "pedestrian_crossing" && events_done[i] == 0) {
        sumo->AddPersonWalking(id, e.from_edge, e.position_m, e.to_edge, "ped");
        events_done[i] = 2;
      }
    } catch (const std::exception& error) {
      // What SUMO refuses of an event, with the event it belongs to.
      throw std::runtime_error(scenario.source + ": events[" + std::to_string(i) + "] (" + e.type +
                               " at " + Metres(e.time_s) + " s): SUMO refused it: " + error.what());
    }
  }
  if (frozen_vehicles.empty()) return;
  const std::vector<std::string> present = sumo->VehicleIds();
  for (FrozenVehicle& v : frozen_vehicles) {
    if (std::find(present.begin(), present.end(), v.id) == present.end()) {
      const scenarios::EventSpec& e = scenario.events[v.event_index];
      // It departs in the step after the event's; later, SUMO is keeping it waiting because a
      // vehicle is on its spot.
      const double due_s =
          static_cast<double>(EventStep(e.time_s, options.step_s) + 1) * options.step_s;
      if (!v.placed && t > due_s + kStoppedVehicleWaitS + 1e-9) {
        throw std::runtime_error(
            scenario.source + ": events[" + std::to_string(v.event_index) +
            "] (stopped_vehicle at " + Metres(e.time_s) + " s): SUMO could not place the car at " +
            Metres(e.position_m) + " m on lane '" + e.lane + "' within " +
            Metres(kStoppedVehicleWaitS) + " s: another vehicle stands there; move position_m or "
            "time_s");
      }
      continue;
    }
    v.placed = true;
    sumo->SetSpeedMode(v.id, 0);
    sumo->SetSpeed(v.id, 0.0);
  }
}

void World::Impl::StartSimulation(bool loaded) {
  if (!loaded) sumo->Reload(load_args);
  for (int i = 0; i < warmup_steps; ++i) sumo->Step();
  sumo->AddRoute(kEgoRouteId, scenario.ego.route_edges);
  if (options.ego_in_sumo) {
    sumo->AddVehicle(kEgoId, kEgoRouteId, "ego", "now", ego_depart_lane, ego_depart_pos,
                     ego_depart_speed);
  }
  ego = start_ego;
  ego_inserted = false;
  ego_left = false;
  human_speed_cap_mps = -1.0;
  human_tracked = false;
  events_done.assign(scenario.events.size(), 0);
  frozen_vehicles.clear();
  last_command = DrivingCommand::kStraight;
  counters = WorldCounters();
  sumo->Step();
  t0_s = sumo->TimeS();
  ego.time_s = 0.0;
  DetectEgoInsertion();
  FollowHuman();
  RunEvents();
}

void World::Impl::StepOnce() {
  SyncEgoToSumo();
  sumo->Step();
  const double t = sumo->TimeS() - t0_s;
  // SUMO's own incidents are logged and counted, never fatal.
  const std::vector<std::string> teleported = sumo->StartingTeleportIds();
  const std::vector<std::string> colliding = sumo->CollidingVehicleIds();
  if (options.log_sumo_incidents && !replaying) {
    for (const std::string& id : teleported) {
      std::cerr << "wrft: " << scenario.name << " t=" << t << " s: SUMO teleported vehicle " << id
                << "\n";
    }
    for (const std::string& id : colliding) {
      std::cerr << "wrft: " << scenario.name << " t=" << t << " s: SUMO reports a collision of "
                << id << "\n";
    }
  }
  counters.teleports += static_cast<int>(teleported.size());
  counters.sumo_collisions += static_cast<int>(colliding.size());
  ego.time_s = t;
  DetectEgoInsertion();
  FollowHuman();
  RunEvents();
}

void World::Step() {
  impl_->inputs.push_back(impl_->ego);
  impl_->StepOnce();
}

double World::TimeS() const { return impl_->sumo->TimeS() - impl_->t0_s; }

void World::ApplyEgo(const Pose2& X_W_rear_axle, double speed_mps, double accel_mps2) {
  if (impl_->options.ego_driven_by_sumo) return;
  impl_->ego.X_W_rear_axle = X_W_rear_axle;
  impl_->ego.velocity_body_mps = {speed_mps, 0.0};
  impl_->ego.acceleration_body_mps2 = {accel_mps2, 0.0};
}

EgoState World::Ego() const {
  if (impl_->options.ego_driven_by_sumo && impl_->ego_inserted && !impl_->ego_left) {
    // SUMO removes its ego at the end of the route: the log then holds its last state, stopped.
    const std::vector<std::string> ids = impl_->sumo->VehicleIds();
    if (std::find(ids.begin(), ids.end(), kEgoId) == ids.end()) {
      impl_->ego_left = true;
      impl_->ego.velocity_body_mps = {0.0, 0.0};
      impl_->ego.acceleration_body_mps2 = {0.0, 0.0};
    }
  }
  if (impl_->options.ego_driven_by_sumo && impl_->ego_inserted && !impl_->ego_left) {
    // SUMO's ego: the rear axle towed by its front axle (Impl::TowHumanRearAxle).
    const SumoObjectState e = impl_->sumo->Vehicle(kEgoId);
    if (impl_->human_tracked) impl_->ego.X_W_rear_axle = impl_->human_X_W_rear_axle;
    impl_->ego.velocity_body_mps = {e.speed_mps, 0.0};
    impl_->ego.acceleration_body_mps2 = {impl_->sumo->VehicleAcceleration(kEgoId), 0.0};
  }
  EgoState ego = impl_->ego;
  ego.time_s = TimeS();
  return ego;
}

std::string World::Impl::RouteEdgeUnder(const Point2& p) {
  if (!route_edge_lanes) {
    std::map<std::string, int> edge_index;
    for (size_t i = 0; i < route.edge_ids.size(); ++i)
      edge_index.emplace(route.edge_ids[i], static_cast<int>(i));  // the first visit
    std::vector<std::vector<Point2>> rings;
    std::vector<int> ids;
    for (const Lane& lane : map->lanes) {
      const auto it = edge_index.find(lane.road_segment_id);
      if (lane.is_connector || it == edge_index.end() || lane.polygon.ring.size() < 3) continue;
      rings.push_back(lane.polygon.ring);
      ids.push_back(it->second);
    }
    route_edge_lanes.emplace(std::move(rings), std::move(ids));
  }
  std::vector<int> edges;
  route_edge_lanes->Containing(p, &edges);
  if (edges.empty()) return "";
  return route.edge_ids[*std::min_element(edges.begin(), edges.end())];
}

WorldSnapshot World::Snapshot() const {
  SumoClient& sumo = *impl_->sumo;
  WorldSnapshot snap;
  snap.ego = Ego();
  snap.time_s = snap.ego.time_s;  // one time query, not two (a TraCI round trip each remotely)
  auto add_agent = [&](const std::string& id, const SumoObjectState& o, double center_back_m) {
    AgentBox a;
    a.id = id;
    a.cls = ClassOfVehicle(o.vehicle_class);
    a.length_m = o.length_m;
    a.width_m = o.width_m;
    a.height_m = o.height_m;
    const double yaw = SumoAngleDegToYawRad(o.angle_deg);
    a.X_W_center = {o.position.x - center_back_m * std::cos(yaw),
                    o.position.y - center_back_m * std::sin(yaw), yaw};
    a.velocity_world_mps = {o.speed_mps * std::cos(yaw), o.speed_mps * std::sin(yaw)};
    snap.agents.push_back(a);
  };
  // A vehicle's position is its front bumper, a person's its centre.
  for (const std::string& id : sumo.VehicleIds()) {
    if (id == kEgoId) continue;
    const SumoObjectState o = sumo.Vehicle(id);
    add_agent(id, o, 0.5 * o.length_m);
  }
  for (const std::string& id : sumo.PersonIds()) add_agent(id, sumo.Person(id), 0.0);
  for (const std::string& tls : sumo.TrafficLightIds()) {
    const std::string state = sumo.TrafficLightState(tls);
    const std::vector<std::vector<std::string>> via = sumo.TrafficLightViaLanes(tls);
    for (size_t i = 0; i < via.size() && i < state.size(); ++i) {
      for (const std::string& lane : via[i]) {
        if (!lane.empty()) snap.traffic_lights.push_back({lane, state[i]});
      }
    }
  }
  snap.ego_present = !impl_->ego_left;
  if (impl_->options.ego_in_sumo && impl_->ego_inserted && !impl_->ego_left) {
    snap.ego_edge_id = sumo.VehicleRoad(kEgoId);
    const DrivingCommand c = CommandAtNextJunction(impl_->route, snap.ego_edge_id, sumo);
    if (c != DrivingCommand::kUnknown) impl_->last_command = c;
  } else if (!impl_->options.ego_in_sumo) {
    // wrft's ego outside SUMO (non-reactive runs, collection): the route edge under its front
    // bumper, the point SUMO matches a vehicle to its lane by, gives the same command the ego
    // would get in SUMO; on a connector, or off the route, the last command stays.
    const scoring::VehicleParams vehicle;
    const Point2 front = snap.ego.X_W_rear_axle * Point2{vehicle.front_length_m, 0.0};
    const std::string edge = impl_->RouteEdgeUnder(front);
    if (!edge.empty()) {
      const DrivingCommand c = CommandAtNextJunction(impl_->route, edge, sumo);
      if (c != DrivingCommand::kUnknown) impl_->last_command = c;
    }
  }
  snap.command = impl_->last_command;
  return snap;
}

std::shared_ptr<const World::SavedState> World::Save() {
  auto s = std::make_shared<SavedState>();
  s->steps = impl_->inputs.size();
  s->ego = impl_->ego;
  s->counters = impl_->counters;
  return s;
}

void World::Restore(const std::shared_ptr<const SavedState>& s) {
  if (s->steps > impl_->inputs.size())
    throw std::logic_error("World::Restore: state from another run");
  impl_->StartSimulation(/*loaded=*/false);
  impl_->replaying = true;
  for (size_t i = 0; i < s->steps; ++i) {
    impl_->ego = impl_->inputs[i];
    impl_->StepOnce();
  }
  impl_->replaying = false;
  impl_->inputs.resize(s->steps);
  impl_->ego = s->ego;
  impl_->counters = s->counters;
}

bool World::EgoIsSumoVehicle() const { return impl_->options.ego_in_sumo && impl_->ego_inserted; }

std::optional<Pose2> World::SumoEgoFront() const {
  if (!EgoIsSumoVehicle()) return std::nullopt;
  const SumoObjectState front = impl_->sumo->Vehicle(kEgoId);
  return Pose2{front.position.x, front.position.y, SumoAngleDegToYawRad(front.angle_deg)};
}

const Map& World::map() const { return *impl_->map; }
SumoClient& World::sumo() const { return *impl_->sumo; }
const std::vector<EgoState>& World::ego_inputs() const { return impl_->inputs; }
const Route& World::route() const { return impl_->route; }
const scenarios::ScenarioSpec& World::scenario() const { return impl_->scenario; }
WorldCounters World::counters() const { return impl_->counters; }
void World::set_log_sumo_incidents(bool log) { impl_->options.log_sumo_incidents = log; }
bool World::log_sumo_incidents() const { return impl_->options.log_sumo_incidents; }
void World::set_keep_sumo_process(bool keep) { impl_->options.keep_sumo_process = keep; }

}  // namespace wrft::harness
