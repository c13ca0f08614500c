// The SumoClient implementation, written once against SUMO's C++ API and compiled twice: the file
// that includes it has included <libsumo/libsumo.h> or <libsumo/libtraci.h>, which set
// LIBSUMO_NAMESPACE to libsumo or libtraci (SUMO builds both libraries from one source the same
// way). Everything here has internal linkage, so the two copies never meet.
// The includer defines WRFT_SUMO_CLIENT_REMOTE to 0 (embedded) or 1 (remote).

#include <algorithm>
#include <csignal>
#include <iostream>
#include <set>
#include <stdexcept>

#include "harness/sim/sumo_client.h"

namespace wrft::harness {
namespace {

namespace api = LIBSUMO_NAMESPACE;

std::vector<Point2> ToPoints(const libsumo::TraCIPositionVector& v) {
  std::vector<Point2> out;
  out.reserve(v.value.size());
  for (const libsumo::TraCIPosition& p : v.value) out.push_back({p.x, p.y});
  return out;
}

libsumo::TraCIPositionVector FromPoints(const std::vector<Point2>& points) {
  libsumo::TraCIPositionVector v;
  for (const Point2& p : points) {
    libsumo::TraCIPosition q;
    q.x = p.x;
    q.y = p.y;
    q.z = 0.0;
    v.value.push_back(q);
  }
  return v;
}

// SUMO reports its errors as libsumo::TraCIException (a std::runtime_error) or, for socket
// failures, tcpip::SocketException; both derive from std::exception and pass through as they are.
#if WRFT_SUMO_CLIENT_REMOTE
int g_remote_starts = 0;  // SUMO processes started
#endif

class Client final : public SumoClient {
 public:
  Client(std::string binary, std::vector<std::string> extra_args)
      : binary_(std::move(binary)), extra_args_(std::move(extra_args)) {}

  std::string Name() const override { return WRFT_SUMO_CLIENT_REMOTE ? "libtraci" : "libsumo"; }

  void Start(const std::vector<std::string>& args) override {
    std::vector<std::string> all = args;
    all.insert(all.end(), extra_args_.begin(), extra_args_.end());
#if WRFT_SUMO_CLIENT_REMOTE
    if (FindProgram(binary_).empty()) {
      throw std::runtime_error("'" + binary_ + "' not found (on PATH, or not executable)");
    }
    all.insert(all.begin(), binary_);
    // A SUMO process that goes away (its window closed) must surface as an error on the next
    // TraCI call, not as SIGPIPE ending wrft.
    std::signal(SIGPIPE, SIG_IGN);
    // 20 tries, 1 s apart: sumo-gui needs a moment to open its window before it listens.
    // libtraci prints every failed try on stdout, where wrft prints its progress: silenced (a
    // final failure still throws, with SUMO's message).
    std::streambuf* const stdout_buffer = std::cout.rdbuf(nullptr);
    try {
      api::Simulation::start(all, /*port=*/-1, /*numRetries=*/20);
    } catch (...) {
      std::cout.rdbuf(stdout_buffer);
      throw;
    }
    std::cout.rdbuf(stdout_buffer);
    connected_ = true;
    ++g_remote_starts;
#else
    api::Simulation::load(all);
#endif
    polygons_.clear();
    // From the program's name: libtraci's hasGUI() asks by sending a GUI command, which a
    // command-line sumo answers with an error on stderr.
    has_gui_ = WRFT_SUMO_CLIENT_REMOTE && IsGuiProgram(binary_);
  }

  void Reload(const std::vector<std::string>& args) override {
#if WRFT_SUMO_CLIENT_REMOTE
    std::vector<std::string> all = args;
    all.insert(all.end(), extra_args_.begin(), extra_args_.end());
    api::Simulation::load(all);  // the same SUMO process loads the new simulation
    polygons_.clear();
#else
    api::Simulation::close();
    Start(args);
#endif
  }

  void Close() override {
#if WRFT_SUMO_CLIENT_REMOTE
    // libtraci's close without a connection dereferences a null socket.
    if (!connected_) return;
    connected_ = false;
#endif
    api::Simulation::close();
  }
  void Step() override { api::Simulation::step(); }
  double TimeS() override { return api::Simulation::getTime(); }
  std::vector<std::string> StartingTeleportIds() override {
    return api::Simulation::getStartingTeleportIDList();
  }
  std::vector<std::string> CollidingVehicleIds() override {
    return api::Simulation::getCollidingVehiclesIDList();
  }
  std::string Version() override { return api::Simulation::getVersion().second; }

  std::vector<std::string> VehicleIds() override { return api::Vehicle::getIDList(); }
  SumoObjectState Vehicle(const std::string& id) override {
    SumoObjectState s;
    s.vehicle_class = api::Vehicle::getVehicleClass(id);
    s.length_m = api::Vehicle::getLength(id);
    s.width_m = api::Vehicle::getWidth(id);
    s.height_m = api::Vehicle::getHeight(id);
    const libsumo::TraCIPosition p = api::Vehicle::getPosition(id);
    s.position = {p.x, p.y};
    s.angle_deg = api::Vehicle::getAngle(id);
    s.speed_mps = api::Vehicle::getSpeed(id);
    return s;
  }
  void AddVehicle(const std::string& id, const std::string& route_id, const std::string& type_id,
                  const std::string& depart, const std::string& depart_lane,
                  const std::string& depart_pos, const std::string& depart_speed) override {
    api::Vehicle::add(id, route_id, type_id, depart, depart_lane, depart_pos, depart_speed);
  }
  void MoveToXY(const std::string& id, double x, double y, double angle_deg, int keep_route,
                double match_threshold_m) override {
    api::Vehicle::moveToXY(id, "", 0, x, y, angle_deg, keep_route, match_threshold_m);
  }
  void SetSpeed(const std::string& id, double speed_mps) override {
    api::Vehicle::setSpeed(id, speed_mps);
  }
  void SetMaxSpeed(const std::string& id, double speed_mps) override {
    api::Vehicle::setMaxSpeed(id, speed_mps);
  }
  void SetPreviousSpeed(const std::string& id, double speed_mps, double accel_mps2) override {
    api::Vehicle::setPreviousSpeed(id, speed_mps, accel_mps2);
  }
  void SetSpeedMode(const std::string& id, int mode) override {
    api::Vehicle::setSpeedMode(id, mode);
  }
  void SetLaneChangeMode(const std::string& id, int mode) override {
    api::Vehicle::setLaneChangeMode(id, mode);
  }
  void ChangeLane(const std::string& id, int lane_index, double duration_s) override {
    api::Vehicle::changeLane(id, lane_index, duration_s);
  }
  std::string VehicleRoad(const std::string& id) override { return api::Vehicle::getRoadID(id); }
  int VehicleLaneIndex(const std::string& id) override { return api::Vehicle::getLaneIndex(id); }
  double VehicleLanePosition(const std::string& id) override {
    return api::Vehicle::getLanePosition(id);
  }
  double VehicleAcceleration(const std::string& id) override {
    return api::Vehicle::getAcceleration(id);
  }
  void AddRoute(const std::string& id, const std::vector<std::string>& edges) override {
    api::Route::add(id, edges);
  }

  std::vector<std::string> PersonIds() override { return api::Person::getIDList(); }
  SumoObjectState Person(const std::string& id) override {
    SumoObjectState s;
    s.vehicle_class = "pedestrian";
    s.length_m = api::Person::getLength(id);
    s.width_m = api::Person::getWidth(id);
    s.height_m = api::Person::getHeight(id);
    const libsumo::TraCIPosition p = api::Person::getPosition(id);
    s.position = {p.x, p.y};
    s.angle_deg = api::Person::getAngle(id);
    s.speed_mps = api::Person::getSpeed(id);
    return s;
  }
  void AddPersonWalking(const std::string& id, const std::string& from_edge, double position_m,
                        const std::string& to_edge, const std::string& type_id) override {
    api::Person::add(id, from_edge, position_m, libsumo::DEPARTFLAG_NOW, type_id);
    api::Person::appendWalkingStage(id, {from_edge, to_edge}, -1);
  }

  std::vector<std::string> LaneIds() override { return api::Lane::getIDList(); }
  std::vector<Point2> LaneShape(const std::string& id) override {
    return ToPoints(api::Lane::getShape(id));
  }
  double LaneWidth(const std::string& id) override { return api::Lane::getWidth(id); }
  double LaneLength(const std::string& id) override { return api::Lane::getLength(id); }
  double LaneMaxSpeed(const std::string& id) override { return api::Lane::getMaxSpeed(id); }
  std::string LaneEdge(const std::string& id) override { return api::Lane::getEdgeID(id); }
  std::vector<std::string> LaneAllowed(const std::string& id) override {
    return api::Lane::getAllowed(id);
  }
  std::vector<SumoLaneLink> LaneLinks(const std::string& id) override {
    std::vector<SumoLaneLink> out;
    for (const libsumo::TraCIConnection& c : api::Lane::getLinks(id)) {
      out.push_back({c.approachedLane, c.approachedInternal, c.direction});
    }
    return out;
  }
  int EdgeLaneCount(const std::string& id) override { return api::Edge::getLaneNumber(id); }
  std::vector<std::string> JunctionIds() override { return api::Junction::getIDList(); }
  std::vector<Point2> JunctionShape(const std::string& id) override {
    return ToPoints(api::Junction::getShape(id));
  }

  std::vector<std::string> TrafficLightIds() override { return api::TrafficLight::getIDList(); }
  std::string TrafficLightState(const std::string& id) override {
    return api::TrafficLight::getRedYellowGreenState(id);
  }
  void SetTrafficLightState(const std::string& id, const std::string& state) override {
    api::TrafficLight::setRedYellowGreenState(id, state);
  }
  void SetTrafficLightProgram(const std::string& id, const std::string& program) override {
    api::TrafficLight::setProgram(id, program);
  }
  std::vector<std::vector<std::string>> TrafficLightViaLanes(const std::string& id) override {
    std::vector<std::vector<std::string>> out;
    for (const std::vector<libsumo::TraCILink>& links : api::TrafficLight::getControlledLinks(id)) {
      out.emplace_back();
      for (const libsumo::TraCILink& l : links) out.back().push_back(l.viaLane);
    }
    return out;
  }

  bool HasGui() override { return has_gui_; }
  void DrawPolygon(const std::string& id, const std::vector<Point2>& shape_world,
                   const SumoRgba& color, bool filled, double line_width_m) override {
    if (!HasGui()) return;
    const libsumo::TraCIPositionVector shape = FromPoints(shape_world);
    if (polygons_.insert(id).second) {
      api::Polygon::add(id, shape, libsumo::TraCIColor(color.r, color.g, color.b, color.a), filled,
                        "wrft", /*layer=*/100, line_width_m);
    } else {
      api::Polygon::setShape(id, shape);
    }
  }
  // libsumo's GUI class only exists in SUMO builds with an in-process GUI; views are remote-only.
  // No call that moves the view (setOffset, setZoom): sumo-gui 1.15 runs them on its simulation
  // thread, racing its GUI thread inside FOX's repaint list (seen: both threads spinning forever
  // in FXApp::addRepaint). A screenshot is only queued for the GUI thread.
#if WRFT_SUMO_CLIENT_REMOTE
  void Screenshot(const std::string& png_path, int width_px, int height_px) override {
    if (HasGui()) api::GUI::screenshot(DEFAULT_VIEW, png_path, width_px, height_px);
  }
#else
  void Screenshot(const std::string&, int, int) override {}
#endif

 private:
  std::string binary_;
  std::vector<std::string> extra_args_;
  std::set<std::string> polygons_;  // ids drawn in this simulation
  bool has_gui_ = false;
  bool connected_ = false;  // remote: a SUMO process is connected
};

}  // namespace
}  // namespace wrft::harness
