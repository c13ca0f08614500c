// Python policies in wrft's closed loop: observation -> dict, plan array -> Trajectory, errors.
#include "python/python_policy.h"

#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "scoring/scene_json.h"

namespace py = pybind11;

namespace wrft::python {

namespace {

template <typename T>
T Get(const py::dict& d, const char* key, T fallback, const std::string& who) {
  if (!d.contains(key)) return fallback;
  try {
    return d[key].cast<T>();
  } catch (const py::cast_error&) {
    throw std::invalid_argument(who + ": sensor_config()[\"" + key + "\"] has the wrong type (" +
                                std::string(py::str(py::type::of(d[key]).attr("__name__"))) +
                                ")");
  }
}

// One view's field as [H, W, C] (C = 0: [H, W]).
template <typename T, typename Field>
py::array_t<T> ViewArray(const render::CameraFrame& c, Field field, int channels) {
  std::vector<py::ssize_t> shape = {c.height, c.width};
  if (channels > 0) shape.push_back(channels);
  py::array_t<T> a(shape);
  const auto& src = field(c);
  std::memcpy(a.mutable_data(), src.data(), src.size() * sizeof(T));
  return a;
}

// Same-sized views stacked as [V, H, W, C] (C = 0: [V, H, W]); otherwise a list of arrays.
template <typename T, typename Field>
py::object StackViews(const std::vector<render::CameraFrame>& cams, Field field, int channels) {
  bool same = !cams.empty();
  for (const auto& c : cams)
    same = same && c.width == cams[0].width && c.height == cams[0].height;
  if (!same) {
    py::list views;
    for (const auto& c : cams) views.append(ViewArray<T>(c, field, channels));
    return std::move(views);
  }
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(cams.size()), cams[0].height,
                                    cams[0].width};
  if (channels > 0) shape.push_back(channels);
  py::array_t<T> a(shape);
  size_t offset = 0;
  for (const auto& c : cams) {
    const auto& src = field(c);
    std::memcpy(a.mutable_data() + offset, src.data(), src.size() * sizeof(T));
    offset += src.size();
  }
  return std::move(a);
}

}  // namespace

SensorConfig ReadSensorConfig(const py::handle& policy, const std::string& who) {
  SensorConfig s;
  if (!py::hasattr(policy, "sensor_config")) return s;
  const py::object cfg = policy.attr("sensor_config")();
  if (!py::isinstance<py::dict>(cfg))
    throw std::invalid_argument(who + ": sensor_config() must return a dict");
  const py::dict d = cfg.cast<py::dict>();
  static const char* kKeys[] = {"images", "rig", "scale", "depth", "semantics", "privileged",
                                "plan_interval_s"};
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    bool known = false;
    for (const char* k : kKeys) known = known || key == k;
    if (!known) {
      throw std::invalid_argument(who + ": sensor_config() has an unknown key '" + key +
                                  "' (expected images, rig, scale, depth, semantics, privileged, "
                                  "plan_interval_s)");
    }
  }
  s.images = Get<bool>(d, "images", s.images, who);
  s.rig = Get<std::string>(d, "rig", s.rig, who);
  s.scale = Get<double>(d, "scale", s.scale, who);
  s.depth = Get<bool>(d, "depth", s.depth, who);
  s.semantics = Get<bool>(d, "semantics", s.semantics, who);
  s.privileged = Get<bool>(d, "privileged", s.privileged, who);
  s.plan_interval_s = Get<double>(d, "plan_interval_s", s.plan_interval_s, who);
  if (!(s.scale > 0.0 && s.scale <= 1.0))
    throw std::invalid_argument(who + ": sensor_config()[\"scale\"] must be in (0, 1]");
  if (!(s.plan_interval_s >= 0.05 && s.plan_interval_s <= 2.0))
    throw std::invalid_argument(who + ": sensor_config()[\"plan_interval_s\"] must be 0.05 .. 2 s");
  return s;
}

py::dict ObservationToDict(const harness::Observation& o, const SensorConfig& sensors) {
  py::dict d;
  d["time_s"] = o.time_s;
  py::array_t<double> pose(3), vel(2), acc(2), cmd(4);
  pose.mutable_at(0) = o.ego.X_W_rear_axle.x;
  pose.mutable_at(1) = o.ego.X_W_rear_axle.y;
  pose.mutable_at(2) = o.ego.X_W_rear_axle.yaw_rad;
  vel.mutable_at(0) = o.ego.velocity_body_mps.x;
  vel.mutable_at(1) = o.ego.velocity_body_mps.y;
  acc.mutable_at(0) = o.ego.acceleration_body_mps2.x;
  acc.mutable_at(1) = o.ego.acceleration_body_mps2.y;
  for (int i = 0; i < 4; ++i) cmd.mutable_at(i) = i == static_cast<int>(o.command) ? 1.0 : 0.0;
  d["ego_pose_world"] = pose;
  d["ego_velocity"] = vel;
  d["ego_acceleration"] = acc;
  d["speed_mps"] = std::hypot(o.ego.velocity_body_mps.x, o.ego.velocity_body_mps.y);
  d["yaw_rate_radps"] = o.ego.yaw_rate_radps;
  d["driving_command"] = cmd;
  d["command"] = DrivingCommandName(o.command);
  if (o.frames != nullptr) {
    const auto& cams = o.frames->cameras;
    if (sensors.images) {
      d["images"] = StackViews<uint8_t>(cams, [](const render::CameraFrame& c) -> const auto& { return c.rgb; }, 3);
      if (!o.frames->stitched.rgb.empty()) {
        d["stitched"] = ViewArray<uint8_t>(
            o.frames->stitched, [](const render::CameraFrame& c) -> const auto& { return c.rgb; }, 3);
      }
    }
    if (sensors.depth) {
      d["depth"] = StackViews<float>(cams, [](const render::CameraFrame& c) -> const auto& { return c.depth_m; }, 0);
    }
    if (sensors.semantics) {
      d["semantics"] =
          StackViews<uint8_t>(cams, [](const render::CameraFrame& c) -> const auto& { return c.semantic; }, 0);
    }
  }
  if (sensors.privileged && o.scene != nullptr) d["scene"] = scoring::SceneToJson(*o.scene);
  return d;
}

Trajectory PlanFromArray(const py::handle& obj, double interval_s, const std::string& who,
                         bool validate) {
  py::array arr;
  try {
    arr = py::array::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!arr) {
    throw std::invalid_argument(who + ": expected a numpy array of shape [T, 3] (x, y, heading in "
                                "the ego frame; m, rad), got a " +
                                std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  const std::string kind(1, arr.dtype().kind());
  if (kind != "f" && kind != "i") {
    throw std::invalid_argument(who + ": expected a float array of shape [T, 3], got dtype " +
                                std::string(py::str(arr.dtype())));
  }
  if (arr.ndim() != 2 || arr.shape(1) != 3 || arr.shape(0) < 2) {
    std::ostringstream shape;
    shape << "(";
    for (py::ssize_t i = 0; i < arr.ndim(); ++i) shape << (i ? ", " : "") << arr.shape(i);
    shape << ")";
    throw std::invalid_argument(who + ": expected shape [T, 3] with T >= 2 (x, y, heading in the "
                                "ego frame; m, rad), got shape " + shape.str());
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(arr);
  std::vector<TrajectoryPoint> poses;
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    poses.push_back({0.0, a.at(i, 0), a.at(i, 1), a.at(i, 2)});
  Trajectory plan = Trajectory::FromPoses(poses, interval_s);
  if (validate) plan.ValidateOrThrow(who);
  return plan;
}

std::string FormatPythonError(py::error_already_set& error) {
  try {
    const py::object format = py::module_::import("traceback").attr("format_exception");
    std::string text;
    for (const py::handle line : format(error.type(), error.value(), error.trace()))
      text += py::str(line).cast<std::string>();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  } catch (...) {
    return error.what();
  }
}

PythonPolicy::PythonPolicy(py::object object, std::string name)
    : object_(std::move(object)), name_(std::move(name)) {
  if (!py::hasattr(object_, "plan"))
    throw std::invalid_argument(name_ + ": the policy object has no plan(obs) method");
  sensors_ = ReadSensorConfig(object_, name_);
  if (NeedsImages()) rig_ = render::LoadRig(sensors_.rig, sensors_.scale);
}

PythonPolicy::~PythonPolicy() {
  if (!Py_IsInitialized()) {
    object_.release();  // the interpreter is gone: nothing to decrement
    return;
  }
  py::gil_scoped_acquire gil;
  object_ = py::object();
}

harness::PolicyPlan PythonPolicy::Plan(const harness::Observation& observation) {
  py::gil_scoped_acquire gil;
  try {
    const py::dict obs = ObservationToDict(observation, sensors_);
    const py::object out = object_.attr("plan")(obs);
    harness::PolicyPlan plan;
    plan.traj_ego = PlanFromArray(out, sensors_.plan_interval_s, name_ + ".plan()");
    return plan;
  } catch (py::error_already_set& e) {
    throw std::runtime_error(name_ + ".plan() raised:\n" + FormatPythonError(e));
  }
}

std::unique_ptr<harness::Policy> MakePythonPolicyFromFile(const std::string& spec) {
  const size_t colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw std::invalid_argument("policy 'python:" + spec + "': expected python:<file.py>:<class>");
  const std::string file = spec.substr(0, colon), cls = spec.substr(colon + 1);
  if (!std::filesystem::is_regular_file(file))
    throw std::invalid_argument("policy 'python:" + spec + "': " + file + ": no such file");
  if (!Py_IsInitialized()) {
    py::initialize_interpreter();
    PyEval_SaveThread();  // the GIL is taken only inside calls into Python
  }
  py::gil_scoped_acquire gil;
  try {
    const std::string path = std::filesystem::absolute(file).string();
    const py::module_ util = py::module_::import("importlib.util");
    const std::string module_name = "wrft_policy_" + std::filesystem::path(file).stem().string();
    const py::object module_spec = util.attr("spec_from_file_location")(module_name, path);
    const py::object module = util.attr("module_from_spec")(module_spec);
    py::module_::import("sys").attr("modules")[py::str(module_name)] = module;
    py::module_::import("sys").attr("path").attr("insert")(
        0, std::filesystem::path(path).parent_path().string());
    module_spec.attr("loader").attr("exec_module")(module);
    if (!py::hasattr(module, cls.c_str()))
      throw std::invalid_argument("policy 'python:" + spec + "': " + file + " defines no '" + cls + "'");
    return std::make_unique<PythonPolicy>(module.attr(cls.c_str())(), "python:" + cls);
  } catch (py::error_already_set& e) {
    throw std::invalid_argument("policy 'python:" + spec + "': loading failed:\n" +
                                FormatPythonError(e));
  }
}

void RegisterPythonPolicies() {
  harness::RegisterPolicyFactory("python:", &MakePythonPolicyFromFile);
}

}  // namespace wrft::python
