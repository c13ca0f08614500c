// Scenario -> YAML, the inverse of scenario_loader.cc's ParseScenario.
#include "scenarios/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace wrft::scenarios {

namespace {

// The shortest decimal that reads back as the same double (16.888, not 16.888000000000002);
// YAML's own spellings for the infinities (the loader takes an endless flow's end_s: .inf).
std::string Number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buffer[32];  // the longest shortest form, -2.2250738585072014e-308, takes 24
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  if (r.ec != std::errc()) throw std::logic_error("ScenarioToYaml: cannot write a number");
  return std::string(buffer, r.ptr);
}

// A comment's text on one line: a newline in a name would end the comment.
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

// Starts a list under the key just written: an empty one as "[]" on the key's line.
void BeginList(YAML::Emitter& out, bool empty) {
  if (empty) out << YAML::Flow;
  out << YAML::BeginSeq;
}

}  // namespace

std::string ScenarioToYaml(const ScenarioSpec& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "network" << YAML::Value << s.network_path;
  out << YAML::Key << "mode" << YAML::Value << EvalModeName(s.mode);
  out << YAML::Key << "seed" << YAML::Value << std::to_string(s.seed);
  out << YAML::Key << "duration_s" << YAML::Value << Number(s.duration_s);
  out << YAML::Key << "planning_period_s" << YAML::Value << Number(s.planning_period_s);
  out << YAML::Key << "tags" << YAML::Value << YAML::Flow << s.tags;

  out << YAML::Key << "traffic" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "warmup_s" << YAML::Value << Number(s.warmup_s);
  out << YAML::Key << "route_files" << YAML::Value;
  BeginList(out, s.route_files.empty());
  for (const std::string& f : s.route_files) out << f;
  out << YAML::EndSeq;
  out << YAML::Key << "flows" << YAML::Value;
  BeginList(out, s.flows.empty());
  for (const FlowSpec& f : s.flows) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "from" << YAML::Value << f.from_edge
        << YAML::Key << "to" << YAML::Value << f.to_edge << YAML::Key << "vehicles_per_hour"
        << YAML::Value << Number(f.vehicles_per_hour) << YAML::Key << "begin_s" << YAML::Value
        << Number(f.begin_s) << YAML::Key << "end_s" << YAML::Value << Number(f.end_s)
        << YAML::Key << "type" << YAML::Value << f.vehicle_type << YAML::Key << "depart_lane"
        << YAML::Value << f.depart_lane << YAML::Key << "depart_speed" << YAML::Value
        << f.depart_speed << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "pedestrians" << YAML::Value;
  BeginList(out, s.pedestrian_flows.empty());
  for (const PedestrianFlowSpec& p : s.pedestrian_flows) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "from" << YAML::Value << p.from_edge
        << YAML::Key << "to" << YAML::Value << p.to_edge << YAML::Key << "persons_per_hour"
        << YAML::Value << Number(p.persons_per_hour) << YAML::Key << "begin_s" << YAML::Value
        << Number(p.begin_s) << YAML::Key << "end_s" << YAML::Value << Number(p.end_s)
        << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;

  out << YAML::Key << "ego" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "route" << YAML::Value << YAML::Flow << s.ego.route_edges;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "lane"
      << YAML::Value << std::to_string(s.ego.start_lane_index) << YAML::Key << "position_m"
      << YAML::Value << Number(s.ego.start_position_m) << YAML::Key << "speed_mps" << YAML::Value
      << Number(s.ego.start_speed_mps) << YAML::EndMap;
  out << YAML::EndMap;

  out << YAML::Key << "events" << YAML::Value;
  BeginList(out, s.events.empty());
  for (const EventSpec& e : s.events) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << e.type
        << YAML::Key << "time_s" << YAML::Value << Number(e.time_s);
    if (!e.lane.empty()) out << YAML::Key << "lane" << YAML::Value << e.lane;
    out << YAML::Key << "position_m" << YAML::Value << Number(e.position_m);
    if (e.duration_s != EventSpec{}.duration_s) {  // the default: to the end of the scenario
      out << YAML::Key << "duration_s" << YAML::Value << Number(e.duration_s);
    }
    if (!e.tls.empty()) out << YAML::Key << "tls" << YAML::Value << e.tls;
    if (!e.from_edge.empty()) out << YAML::Key << "from" << YAML::Value << e.from_edge;
    if (!e.to_edge.empty()) out << YAML::Key << "to" << YAML::Value << e.to_edge;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;

  if (!out.good()) throw std::logic_error("ScenarioToYaml: " + out.GetLastError());
  std::ostringstream header;
  header << s.name;
  if (!s.family.empty()) header << ": instance " << s.family_index << " of family " << s.family;
  if (!s.source.empty()) header << ", from " << s.source;
  std::ostringstream text;
  text << "# " << OneLine(header.str()) << "\n" << out.c_str() << "\n";
  return text.str();
}

}  // namespace wrft::scenarios
