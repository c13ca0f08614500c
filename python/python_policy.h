// Python policies: a Python object with `plan(obs) -> [T, 3]` (x, y, heading in the ego frame at
// planning time; m, rad) and an optional `sensor_config()` drives in wrft's closed loop, NAVSIM's
// AbstractAgent shape (docs/python.md). Used by the `wrft` module (wrft.run, wrft.Env) and by the
// wrft executable's `--policy python:FILE.py:CLASS`, which embeds an interpreter per process.
// The GIL is taken only inside the calls into Python.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "core/trajectory.h"
#include "harness/eval/policy.h"
#include "render/rig.h"

namespace wrft::python {

// What a Python policy asks to see (its `sensor_config()` dict; every key optional).
struct SensorConfig {
  bool images = true;      // "images": camera views in obs["images"] [V, H, W, 3] uint8
  std::string rig = "navsim";  // "rig": a rig name under render/rigs or a rig YAML
  double scale = 0.0625;   // "scale": resolution scale of the rig (0.0625: 64 x 256 NAVSIM view)
  bool depth = false;      // "depth": obs["depth"] [V, H, W] float32, camera z in m (inf: sky)
  bool semantics = false;  // "semantics": obs["semantics"] [V, H, W] uint8 (render/semantic.h)
  bool privileged = false; // "privileged": obs["scene"], the scoring scene as scene-file JSON
  double plan_interval_s = 0.5;  // "plan_interval_s": the plan's pose spacing (NAVSIM: 0.5 s)
};

// Reads `sensor_config()` of `policy` when it has one (GIL held by the caller). Unknown keys or
// wrong types throw std::invalid_argument naming the key.
SensorConfig ReadSensorConfig(const pybind11::handle& policy, const std::string& who);

// The observation as a dict of numpy arrays and numbers (GIL held): "time_s", "ego_pose_world"
// [3] (x, y, yaw of the rear axle; m, rad), "ego_velocity" [2] and "ego_acceleration" [2] (body
// frame; m/s, m/s^2), "speed_mps", "driving_command" [4] one-hot (left, straight, right,
// unknown: NAVSIM's order), "command" (its name), then what the sensor config asked for.
pybind11::dict ObservationToDict(const harness::Observation& observation, const SensorConfig& sensors);

// A [T, 3] float array as a plan with poses at (i + 1) * interval_s. A wrong shape or dtype, and
// with `validate` a non-finite value, throws std::invalid_argument saying what was expected
// (`who` prefixes it). Without `validate` a non-finite plan is left for the scorer to mark invalid.
Trajectory PlanFromArray(const pybind11::handle& array, double interval_s, const std::string& who,
                         bool validate = true);

// The text of the Python exception being handled, with its traceback (GIL held).
std::string FormatPythonError(pybind11::error_already_set& error);

// A Policy over a Python object. Plan() takes the GIL, calls obj.plan(obs) and converts; a Python
// exception becomes std::runtime_error carrying the traceback (the episode records it as failed).
// Hidden, as pybind11's own types are (so the wrft executable's translation units, built with
// default visibility, do not warn that it holds a hidden py::object).
class __attribute__((visibility("hidden"))) PythonPolicy final : public harness::Policy {
 public:
  // `object` must outlive the policy's use; the GIL must be held when constructing.
  PythonPolicy(pybind11::object object, std::string name);
  ~PythonPolicy() override;
  std::string Name() const override { return name_; }
  bool NeedsImages() const override { return sensors_.images || sensors_.depth || sensors_.semantics; }
  bool Privileged() const override { return sensors_.privileged; }
  const render::RigSpec* Rig() const override { return NeedsImages() ? &rig_ : nullptr; }
  harness::PolicyPlan Plan(const harness::Observation& observation) override;

 private:
  pybind11::object object_;
  std::string name_;
  SensorConfig sensors_;
  render::RigSpec rig_;
};

// Loads CLASS from FILE.py (spec "FILE.py:CLASS") and instantiates it without arguments,
// starting an interpreter in this process first when none runs (the wrft executable).
std::unique_ptr<harness::Policy> MakePythonPolicyFromFile(const std::string& file_and_class);

// Registers the "python:" policy prefix with harness::MakePolicy.
void RegisterPythonPolicies();

}  // namespace wrft::python
