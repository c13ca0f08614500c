// SUMO doctor checks (libsumo, and libtraci with a sumo process) on a network they write.
#include "harness/sim/sumo_probe.h"

#include <filesystem>
#include <fstream>

#include "harness/sim/sumo_client.h"
#include "harness/sim/sumo_home.h"

namespace wrft::harness {

namespace {

// A 200 m straight one-lane edge "ab", as netconvert 1.15 writes it.
constexpr const char* kTinyNet = R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,0.00" origBoundary="0.00,0.00,200.00,0.00" projParameter="!"/>
    <edge id="ab" from="a" to="b" priority="-1">
        <lane id="ab_0" index="0" speed="13.89" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="b" type="dead_end" x="200.00" y="0.00" incLanes="ab_0" intLanes="" shape="200.00,-3.20 200.00,0.00"/>
</net>
)";

ProbeResult Probe(const std::string& name, SumoClient& sumo, const std::string& work_dir) {
  ProbeResult r{name, false, ""};
  EnsureSumoHome();
  const std::string net_path = (std::filesystem::path(work_dir) / "tiny.net.xml").string();
  {
    std::ofstream out(net_path);
    out << kTinyNet;
    if (!out) return {name, false, "cannot write " + net_path};
  }
  try {
    sumo.Start({"-n", net_path, "--step-length", "0.1", "--no-step-log", "true", "--no-warnings",
                "true", "--duration-log.disable", "true"});
    sumo.AddRoute("doctor_route", {"ab"});
    sumo.AddVehicle("doctor_car", "doctor_route", "DEFAULT_VEHTYPE", "0", "first", "0", "10");
    for (int i = 0; i < 30; ++i) sumo.Step();
    const Point2 p = sumo.Vehicle("doctor_car").position;
    const double t = sumo.TimeS();
    sumo.Close();
    r.ok = p.x > 20.0;
    r.detail = sumo.Name() + " stepped " + std::to_string(t) +
               " s, vehicle at x = " + std::to_string(p.x) + " m" +
               (r.ok ? "" : " (expected > 20 m)");
  } catch (const std::exception& e) {
    r.detail = sumo.Name() + " error: " + e.what();
    try {
      sumo.Close();
    } catch (...) {
    }
  }
  return r;
}

}  // namespace

ProbeResult ProbeSumo(const std::string& work_dir) {
  return Probe("sumo", *MakeEmbeddedSumoClient(), work_dir);
}

ProbeResult ProbeSumoOverTraci(const std::string& work_dir) {
  return Probe("traci", *MakeRemoteSumoClient("sumo", {}), work_dir);
}

std::string SumoVersion() {
  try {
    return MakeEmbeddedSumoClient()->Version();
  } catch (const std::exception& e) {
    return std::string("unknown (") + e.what() + ")";
  }
}

}  // namespace wrft::harness
