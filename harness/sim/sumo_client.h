// The SUMO calls wrft makes, behind one interface with two implementations compiled from one
// source (sumo_client_impl.inc), the way SUMO compiles its own API twice:
// - embedded: libsumo (libsumocpp), SUMO inside this process; the default and what tests use.
// - remote: libtraci (libtracicpp), a `sumo` or `sumo-gui` process wrft starts and drives over
//   TraCI; `--sumo-gui` uses it so a person can watch.
// Both speak SUMO's units: positions in world m, angles in SUMO degrees (clockwise from north;
// core/sumo_angle.h converts), speeds in m/s. Errors are SUMO's, as std::runtime_error.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/pose2.h"

namespace wrft::harness {

// A vehicle's or person's state as SUMO reports it: `position` is a vehicle's front bumper
// centre (a person's centre), world m; `angle_deg` in SUMO degrees.
struct SumoObjectState {
  std::string vehicle_class;  // SUMO vClass ("passenger", "truck", "pedestrian", ...)
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;
  Point2 position;
  double angle_deg = 0.0;
  double speed_mps = 0.0;
};

struct SumoLaneLink {
  std::string approached_lane;      // next normal lane
  std::string approached_internal;  // the internal (junction) lane in between, "" if none
  std::string direction;            // SUMO's link direction: s, l, r, t, L, R
};

struct SumoRgba {
  int r = 255, g = 0, b = 0, a = 255;
};

class SumoClient {
 public:
  virtual ~SumoClient() = default;
  virtual std::string Name() const = 0;  // "libsumo" or "libtraci"

  // Simulation. Start loads the first time; Reload replaces the running simulation.
  virtual void Start(const std::vector<std::string>& args) = 0;
  virtual void Reload(const std::vector<std::string>& args) = 0;
  virtual void Close() = 0;
  virtual void Step() = 0;
  virtual double TimeS() = 0;
  virtual std::vector<std::string> StartingTeleportIds() = 0;
  virtual std::vector<std::string> CollidingVehicleIds() = 0;
  virtual std::string Version() = 0;

  // Vehicles.
  virtual std::vector<std::string> VehicleIds() = 0;
  virtual SumoObjectState Vehicle(const std::string& id) = 0;
  virtual void AddVehicle(const std::string& id, const std::string& route_id,
                          const std::string& type_id, const std::string& depart,
                          const std::string& depart_lane, const std::string& depart_pos,
                          const std::string& depart_speed) = 0;
  virtual void MoveToXY(const std::string& id, double x, double y, double angle_deg, int keep_route,
                        double match_threshold_m) = 0;
  virtual void SetSpeed(const std::string& id, double speed_mps) = 0;
  // The vehicle's own top speed (its driver model still accelerates and brakes towards it).
  virtual void SetMaxSpeed(const std::string& id, double speed_mps) = 0;
  virtual void SetPreviousSpeed(const std::string& id, double speed_mps, double accel_mps2) = 0;
  virtual void SetSpeedMode(const std::string& id, int mode) = 0;
  virtual void SetLaneChangeMode(const std::string& id, int mode) = 0;
  virtual void ChangeLane(const std::string& id, int lane_index, double duration_s) = 0;
  virtual std::string VehicleRoad(const std::string& id) = 0;
  virtual int VehicleLaneIndex(const std::string& id) = 0;
  virtual double VehicleLanePosition(const std::string& id) = 0;
  virtual double VehicleAcceleration(const std::string& id) = 0;
  virtual void AddRoute(const std::string& id, const std::vector<std::string>& edges) = 0;

  // Persons.
  virtual std::vector<std::string> PersonIds() = 0;
  virtual SumoObjectState Person(const std::string& id) = 0;
  virtual void AddPersonWalking(const std::string& id, const std::string& from_edge,
                                double position_m, const std::string& to_edge,
                                const std::string& type_id) = 0;

  // Network.
  virtual std::vector<std::string> LaneIds() = 0;
  virtual std::vector<Point2> LaneShape(const std::string& id) = 0;
  virtual double LaneWidth(const std::string& id) = 0;
  virtual double LaneLength(const std::string& id) = 0;
  virtual double LaneMaxSpeed(const std::string& id) = 0;
  virtual std::string LaneEdge(const std::string& id) = 0;
  virtual std::vector<std::string> LaneAllowed(const std::string& id) = 0;
  virtual std::vector<SumoLaneLink> LaneLinks(const std::string& id) = 0;
  virtual int EdgeLaneCount(const std::string& id) = 0;
  virtual std::vector<std::string> JunctionIds() = 0;
  virtual std::vector<Point2> JunctionShape(const std::string& id) = 0;

  // Traffic lights.
  virtual std::vector<std::string> TrafficLightIds() = 0;
  virtual std::string TrafficLightState(const std::string& id) = 0;
  virtual void SetTrafficLightState(const std::string& id, const std::string& state) = 0;
  virtual void SetTrafficLightProgram(const std::string& id, const std::string& program) = 0;
  // For each signal index, the internal lanes its links lead through.
  virtual std::vector<std::vector<std::string>> TrafficLightViaLanes(const std::string& id) = 0;

  // Drawing in sumo-gui (remote clients of a sumo-gui only; see HasGui). A polygon is added the
  // first time its id is drawn and reshaped after that; it does not take part in the traffic.
  // The view itself is set by a --gui-settings-file (see SumoGuiViewer), not through TraCI.
  virtual bool HasGui() = 0;
  virtual void DrawPolygon(const std::string& id, const std::vector<Point2>& shape_world,
                           const SumoRgba& color, bool filled, double line_width_m) = 0;
  virtual void Screenshot(const std::string& png_path, int width_px, int height_px) = 0;
};

// The program as the shell would find it (a name on PATH, or a path), "" when it cannot be run.
std::string FindProgram(const std::string& name);
// Whether a SUMO program opens a window: anything but the command-line `sumo` (sumo-gui).
bool IsGuiProgram(const std::string& binary);

// A remote client whose SUMO process is kept running between Worlds (one sumo-gui window across a
// suite): Park hands it over, Take returns it to the next remote World started with the same
// program and extra arguments (which then reloads it); otherwise Take ends the parked process
// (libtraci drives one connection at a time) and returns nullptr. CloseParked ends it; so does
// exit.
void ParkRemoteSumoClient(std::unique_ptr<SumoClient> client, const std::string& binary,
                          const std::vector<std::string>& extra_args);
std::unique_ptr<SumoClient> TakeParkedRemoteSumoClient(const std::string& binary,
                                                       const std::vector<std::string>& extra_args);
void CloseParkedRemoteSumoClient();
// How many SUMO processes remote clients have started in this process.
int RemoteSumoStarts();

// SUMO inside this process (libsumo allows one simulation per process).
std::unique_ptr<SumoClient> MakeEmbeddedSumoClient();

// A SUMO process started by Start(): `binary` is "sumo" or "sumo-gui" (or a path); `extra_args`
// are added to the arguments of every Start and Reload (e.g. sumo-gui's --start --delay).
std::unique_ptr<SumoClient> MakeRemoteSumoClient(const std::string& binary,
                                                 const std::vector<std::string>& extra_args);

}  // namespace wrft::harness
