// netconvert, route sampling over the network's car lanes, scenario and suite files, the check.
#include "harness/cli/import_osm_command.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/cli/scenarios_command.h"
#include "harness/sim/sumo_client.h"
#include "harness/sim/sumo_home.h"
#include "harness/sim/sumo_map.h"

namespace wrft::harness {

namespace fs = std::filesystem;

namespace {

// Options that make an OSM extract drivable: joined junction clusters, guessed on/off ramps and
// signals, simple signals dropped and neighbouring ones joined, no geometry-only nodes.
const char* const kNetconvertOptions =
    "--geometry.remove --ramps.guess --junctions.join --tls.guess-signals --tls.discard-simple "
    "--tls.join --no-turnarounds --no-warnings";

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool AllowsCars(const std::vector<std::string>& allowed) {
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), "passenger") != allowed.end();
}

// The car graph of a loaded network: per edge its length, first car lane and the edges a car can
// go on to (no U-turns).
struct CarGraph {
  struct Edge {
    double length_m = 0.0;
    int car_lane = -1;
    std::set<std::string> next;
  };
  std::map<std::string, Edge> edges;
};

CarGraph ReadCarGraph(SumoClient& sumo) {
  CarGraph g;
  for (const std::string& lane : sumo.LaneIds()) {
    if (lane.empty() || lane[0] == ':' || !AllowsCars(sumo.LaneAllowed(lane))) continue;
    const std::string edge = sumo.LaneEdge(lane);
    CarGraph::Edge& e = g.edges[edge];
    e.length_m = sumo.LaneLength(lane);
    const int index = std::stoi(lane.substr(lane.rfind('_') + 1));
    if (e.car_lane < 0 || index < e.car_lane) e.car_lane = index;
    for (const SumoLaneLink& link : sumo.LaneLinks(lane)) {
      if (link.direction == "t" || !AllowsCars(sumo.LaneAllowed(link.approached_lane))) continue;
      e.next.insert(sumo.LaneEdge(link.approached_lane));
    }
  }
  return g;
}

// A random walk of 2 .. 6 edges and 120 m or more, never revisiting an edge; empty if none.
std::vector<std::string> SampleRoute(const CarGraph& g, std::mt19937_64& rng) {
  std::vector<const std::string*> starts;
  for (const auto& [id, e] : g.edges) {
    if (e.length_m >= 40.0) starts.push_back(&id);
  }
  if (starts.empty()) return {};
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::vector<std::string> route{*starts[rng() % starts.size()]};
    double length = g.edges.at(route[0]).length_m;
    while (route.size() < 6 && length < 250.0) {
      const CarGraph::Edge& e = g.edges.at(route.back());
      std::vector<std::string> options;
      for (const std::string& n : e.next) {
        if (g.edges.count(n) && std::find(route.begin(), route.end(), n) == route.end()) {
          options.push_back(n);
        }
      }
      if (options.empty()) break;
      route.push_back(options[rng() % options.size()]);
      length += g.edges.at(route.back()).length_m;
    }
    if (route.size() >= 2 && length >= 120.0) return route;
  }
  return {};
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

int RunImportOsm(const ImportOsmOptions& o, std::ostream& out) {
  if (!fs::is_regular_file(o.osm_path)) {
    throw std::invalid_argument(o.osm_path + ": no such OpenStreetMap file");
  }
  if (o.out_dir.empty()) throw std::invalid_argument("wrft scenarios import-osm: --out is required");
  if (o.count < 1 || o.count > 10000) {
    throw std::invalid_argument("wrft scenarios import-osm --count: " + std::to_string(o.count) +
                                " is outside 1 .. 10000");
  }
  EnsureSumoHome();
  const std::string stem = fs::path(o.osm_path).stem().string();
  const fs::path dir = fs::absolute(o.out_dir);
  fs::create_directories(dir / "scenarios");
  const fs::path net = dir / (stem + ".net.xml");
  const fs::path log = dir / "netconvert.log";
  const std::string cmd = "netconvert --osm-files " + ShellQuote(fs::absolute(o.osm_path).string()) +
                          " " + kNetconvertOptions + " -o " + ShellQuote(net.string()) + " > " +
                          ShellQuote(log.string()) + " 2>&1";
  if (std::system(cmd.c_str()) != 0 || !fs::is_regular_file(net)) {
    throw std::runtime_error(o.osm_path + ": netconvert failed (its output is in " + log.string() +
                             ")");
  }
  out << "network " << net.string() << "\n";

  CarGraph graph;
  {
    std::unique_ptr<SumoClient> sumo = MakeEmbeddedSumoClient();
    sumo->Start({"-n", net.string(), "--no-step-log", "true", "--no-warnings", "true",
                 "--duration-log.disable", "true"});
    graph = ReadCarGraph(*sumo);
    // The map layer once now: its warnings (skipped degenerate lanes) and errors show here.
    ExtractSumoMap(net.string(), *sumo);
    sumo->Close();
  }
  std::mt19937_64 rng(o.seed);
  std::ostringstream suite;
  suite << "# Scenarios on random routes through " << fs::path(o.osm_path).filename().string()
        << ", written by wrft scenarios import-osm (seed " << o.seed << ").\nname: " << stem
        << "\nscenarios:\n";
  int written = 0;
  for (int k = 0; k < o.count; ++k) {
    const std::vector<std::string> route = SampleRoute(graph, rng);
    if (route.empty()) break;
    const CarGraph::Edge& first = graph.edges.at(route.front());
    const std::string name = stem + "_" + std::to_string(k);
    std::ofstream f(dir / "scenarios" / (name + ".yaml"));
    f << "# A random route through " << stem << " with light traffic along it.\n"
      << "name: " << name << "\nnetwork: ../" << net.filename().string() << "\nduration_s: "
      << o.duration_s << "\nseed: " << (o.seed * 1000 + k) << "\ntags: [osm, " << stem << "]\n"
      << "traffic:\n  warmup_s: 20\n  flows:\n    - {from: " << route.front()
      << ", to: " << route.back() << ", vehicles_per_hour: 300}\n"
      << "ego:\n  route: [" << Join(route) << "]\n  start: {lane: " << first.car_lane
      << ", position_m: " << std::min(10.0, 0.25 * first.length_m) << ", speed_mps: 8}\n";
    suite << "  - scenarios/" << name << ".yaml\n";
    ++written;
  }
  if (written == 0) {
    throw std::runtime_error(net.string() +
                             ": no route of 2+ edges and 120 m for a car (is the extract too small?)");
  }
  const fs::path suite_path = dir / (stem + ".suite.yaml");
  std::ofstream(suite_path) << suite.str();
  out << "suite " << suite_path.string() << " (" << written << " scenarios)\n";
  return RunScenariosCheck(suite_path.string(), o.check_run_s, out);
}

}  // namespace wrft::harness
