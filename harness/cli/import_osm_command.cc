// netconvert, route sampling over the network's car lanes, scenario and suite files, the check.
#include "harness/cli/import_osm_command.h"

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cmath>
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

// What the input is, from its name: a SUMO network used as it is (or gzipped), or an
// OpenStreetMap extract as XML or gzipped XML (netconvert reads both), bzip2 XML or PBF
// (Geofabrik's and the planet's formats). Packed inputs are unpacked into XML first. The stem
// names the network and the suite.
enum class InputFormat { kSumoNetwork, kSumoNetworkGzip, kOsmXml, kOsmBzip2, kOsmPbf };
struct InputName {
  InputFormat format;
  std::string stem;
};

InputName ClassifyInput(const std::string& file_name) {
  struct Suffix {
    const char* text;
    InputFormat format;
  };
  // Longest first: "x.osm.pbf" is PBF named "x", not something named "x.osm". Matched in any
  // case ("Berlin.OSM.PBF").
  static const Suffix kSuffixes[] = {
      {".net.xml.gz", InputFormat::kSumoNetworkGzip},
      {".osm.xml.bz2", InputFormat::kOsmBzip2},
      {".osm.xml.gz", InputFormat::kOsmXml},
      {".net.xml", InputFormat::kSumoNetwork},
      {".osm.pbf", InputFormat::kOsmPbf},
      {".osm.bz2", InputFormat::kOsmBzip2},
      {".osm.gz", InputFormat::kOsmXml},
      {".osm.xml", InputFormat::kOsmXml},
      {".pbf", InputFormat::kOsmPbf},
      {".bz2", InputFormat::kOsmBzip2},
      {".gz", InputFormat::kOsmXml},
      {".osm", InputFormat::kOsmXml},
      {".xml", InputFormat::kOsmXml},
  };
  std::string lower = file_name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  InputName out{InputFormat::kOsmXml, fs::path(file_name).stem().string()};
  for (const Suffix& s : kSuffixes) {
    const std::string suffix = s.text;
    if (lower.size() >= suffix.size() &&
        lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out = {s.format, file_name.substr(0, file_name.size() - suffix.size())};
      break;
    }
  }
  if (out.stem.empty()) out.stem = "network";  // a file named just ".osm" or ".net.xml"
  return out;
}

// The first "Error: ..." line netconvert wrote (with the line after it, which names the file or
// the position), or "" when there is none.
std::string FirstNetconvertError(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Error:", 0) != 0) continue;
    std::string next;
    if (std::getline(in, next) && !next.empty() && next[0] == ' ') line += ";" + next;
    return line;
  }
  return "";
}

// Unpacks a gzipped network, a bzip2 or a PBF extract into plain XML at `xml`; throws naming the
// input and the program's complaint, or what to install.
void UnpackToXml(const std::string& input, InputFormat format, const fs::path& xml,
                 const fs::path& log) {
  const std::string in = ShellQuote(fs::absolute(input).string());
  const std::string to = ShellQuote(xml.string());
  struct Unpacker {
    std::string program, package, what, command;
  };
  const Unpacker u = format == InputFormat::kOsmPbf
                         ? Unpacker{"osmium", "osmium-tool", "OpenStreetMap PBF",
                                    "osmium cat --overwrite -o " + to + " " + in}
                     : format == InputFormat::kOsmBzip2
                         ? Unpacker{"bzip2", "bzip2", "bzip2", "bzip2 -dc " + in + " > " + to}
                         : Unpacker{"gzip", "gzip", "gzip", "gzip -dc " + in + " > " + to};
  if (FindProgram(u.program).empty()) {
    throw std::runtime_error(input + ": reading it needs " + u.program + " (apt-get install " +
                             u.package + "; scripts/install-deps.sh installs it)");
  }
  // The redirections inside the shell, so that its own complaint (an unwritable --out) is logged.
  const std::string cmd = "{ " + u.command + "; } 2> " + ShellQuote(log.string());
  if (std::system(cmd.c_str()) != 0 || !fs::is_regular_file(xml)) {
    std::ifstream l(log);
    std::string first;
    while (first.empty() && std::getline(l, first)) {
    }
    throw std::runtime_error(input + ": " + u.program + " could not read it as " + u.what +
                             (first.empty() ? "" : " (" + first + ")"));
  }
  if (fs::file_size(xml) == 0) {
    throw std::runtime_error(input + ": it is empty once unpacked (" + u.program + ")");
  }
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
    double car_lane_speed_mps = 0.0;  // the speed limit of car_lane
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
    if (e.car_lane < 0 || index < e.car_lane) {
      e.car_lane = index;
      e.car_lane_speed_mps = sumo.LaneMaxSpeed(lane);
    }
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

// A YAML single-quoted scalar: OSM-derived edge ids hold '[', ']', '#', ':' and the like
// (e.g. "38[0]a"), which a plain scalar in a flow sequence cannot.
std::string YamlQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + YamlQuoted(s);
  return out;
}

// The ego's start speed: 8 m/s, or 0.8x the first lane's limit where that is lower (SUMO refuses
// a departure above the limit, and wrft refuses such a scenario in every mode).
double StartSpeedMps(const CarGraph::Edge& first) {
  const double limited = std::floor(0.8 * first.car_lane_speed_mps * 100.0) / 100.0;
  return first.car_lane_speed_mps > 0.0 ? std::min(8.0, limited) : 8.0;
}

}  // namespace

int RunImportOsm(const ImportOsmOptions& o, std::ostream& out) {
  if (!fs::is_regular_file(o.osm_path)) {
    throw std::invalid_argument(o.osm_path + ": no such OpenStreetMap or SUMO network file");
  }
  if (o.out_dir.empty())
    throw std::invalid_argument("wrft scenarios import-osm: --out is required");
  if (o.count < 1 || o.count > 10000) {
    throw std::invalid_argument("wrft scenarios import-osm --count: " + std::to_string(o.count) +
                                " is outside 1 .. 10000");
  }
  EnsureSumoHome();
  // A SUMO network already converted (e.g. from OSM by someone else's netconvert run) is copied
  // as it is; an .osm extract is converted here.
  const InputName input = ClassifyInput(fs::path(o.osm_path).filename().string());
  const std::string& stem = input.stem;
  const fs::path dir = fs::absolute(o.out_dir);
  fs::create_directories(dir / "scenarios");
  const fs::path net = dir / (stem + ".net.xml");
  if (input.format == InputFormat::kSumoNetwork) {
    if (fs::weakly_canonical(o.osm_path) != fs::weakly_canonical(net))
      fs::copy_file(o.osm_path, net, fs::copy_options::overwrite_existing);
  } else if (input.format == InputFormat::kSumoNetworkGzip) {
    UnpackToXml(o.osm_path, input.format, net, dir / "unpack.log");
  } else {
    if (FindProgram("netconvert").empty()) {
      throw std::runtime_error(o.osm_path +
                               ": converting it needs SUMO's netconvert, which is "
                               "not on PATH (apt-get install sumo; scripts/install-deps.sh)");
    }
    std::string osm_xml = fs::absolute(o.osm_path).string();
    // An unpacked extract is 10-20x its PBF: a name of its own, removed once converted.
    struct RemoveAfter {
      fs::path path;
      ~RemoveAfter() {
        std::error_code ec;
        if (!path.empty()) fs::remove(path, ec);
      }
    } unpacked;
    if (input.format != InputFormat::kOsmXml) {
      unpacked.path = dir / (stem + ".unpacked.osm");
      UnpackToXml(o.osm_path, input.format, unpacked.path, dir / "unpack.log");
      osm_xml = unpacked.path.string();
    }
    const fs::path log = dir / "netconvert.log";
    const std::string cmd = "netconvert --osm-files " + ShellQuote(osm_xml) + " " +
                            kNetconvertOptions + " -o " + ShellQuote(net.string()) + " > " +
                            ShellQuote(log.string()) + " 2>&1";
    const int status = std::system(cmd.c_str());
    if (status != 0 || !fs::is_regular_file(net)) {
      const std::string error = FirstNetconvertError(log);
      throw std::runtime_error(
          o.osm_path + ": netconvert could not make a road network of it" +
          (error.empty()
               ? " (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                     ", no Error line)"
               : " (" + error + ")") +
          "; an OpenStreetMap extract (.osm, .osm.gz, .osm.bz2, .osm.pbf) with highways is needed "
          "(netconvert's output is in " +
          log.string() + ")");
    }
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
  if (graph.edges.empty()) {
    throw std::runtime_error(net.string() + ": no lane of this network allows cars (from " +
                             o.osm_path + ": footways, cycleways or rail only?)");
  }
  std::mt19937_64 rng(o.seed);
  std::ostringstream suite;
  suite << "# Scenarios on random routes through " << fs::path(o.osm_path).filename().string()
        << ", written by wrft scenarios import-osm (seed " << o.seed
        << ").\nname: " << YamlQuoted(stem) << "\nscenarios:\n";
  int written = 0;
  for (int k = 0; k < o.count; ++k) {
    const std::vector<std::string> route = SampleRoute(graph, rng);
    if (route.empty()) break;
    const CarGraph::Edge& first = graph.edges.at(route.front());
    const std::string name = stem + "_" + std::to_string(k);
    std::ofstream f(dir / "scenarios" / (name + ".yaml"));
    f << "# A random route through " << stem << " with light traffic along it.\n"
      << "name: " << YamlQuoted(name)
      << "\nnetwork: " << YamlQuoted("../" + net.filename().string())
      << "\nduration_s: " << o.duration_s << "\nseed: " << (o.seed * 1000 + k) << "\ntags: [osm, "
      << YamlQuoted(stem) << "]\n"
      << "traffic:\n  warmup_s: 20\n  flows:\n    - {from: " << YamlQuoted(route.front())
      << ", to: " << YamlQuoted(route.back()) << ", vehicles_per_hour: 300}\n"
      << "ego:\n  route: [" << Join(route) << "]\n  start: {lane: " << first.car_lane
      << ", position_m: " << std::min(10.0, 0.25 * first.length_m)
      << ", speed_mps: " << StartSpeedMps(first) << "}\n";
    suite << "  - " << YamlQuoted("scenarios/" + name + ".yaml") << "\n";
    ++written;
  }
  if (written == 0) {
    throw std::runtime_error(
        net.string() + ": no route of 2+ edges and 120 m for a car (is the extract too small?)");
  }
  const fs::path suite_path = dir / (stem + ".suite.yaml");
  std::ofstream(suite_path) << suite.str();
  out << "suite " << suite_path.string() << " (" << written << " scenarios)\n";
  return RunScenariosCheck(suite_path.string(), o.check_run_s, out);
}

}  // namespace wrft::harness
