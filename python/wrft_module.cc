// The `wrft` Python module: wrft.score, wrft.Env and wrft.run over the C++ core (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/cli/run_command.h"
#include "harness/eval/score_json.h"
#include "python/env_session.h"
#include "python/python_policy.h"
#include "python/sim_thread.h"
#include "scenarios/scenario_loader.h"
#include "scoring/pdm_closed.h"
#include "scoring/pdm_scorer.h"
#include "scoring/scene_json.h"

namespace py = pybind11;

namespace wrft::python {

namespace {

// A scene argument: a file path, or the scene file's JSON as a dict.
scoring::ScoringScene SceneFromArg(const py::handle& scene) {
  if (py::isinstance<py::str>(scene) || py::isinstance(scene, py::module_::import("pathlib").attr("Path"))) {
    return scoring::LoadSceneFile(py::str(scene).cast<std::string>());
  }
  if (py::isinstance<py::dict>(scene)) {
    const std::string text = py::module_::import("json").attr("dumps")(scene).cast<std::string>();
    return scoring::ParseSceneJson(text, "<scene dict>");
  }
  throw std::invalid_argument("scene: expected a scene file path or the scene JSON as a dict");
}

// Plans [P, T, 3] (or one [T, 3]); `who` names the argument in errors ("plans" for wrft.score,
// "Env.fork(plans" for Env.fork); validate as PlanFromArray.
std::vector<Trajectory> PlansFromArg(const py::handle& plans, double interval_s,
                                     const std::string& who, const std::string& closing,
                                     bool validate) {
  py::array arr = py::array::ensure(plans);
  if (!arr) throw std::invalid_argument(who + closing + ": expected a numpy array [P, T, 3]");
  if (arr.ndim() == 2) arr = arr.attr("reshape")(1, arr.shape(0), arr.shape(1));
  if (arr.ndim() != 3) {
    throw std::invalid_argument(who + closing +
                                ": expected shape [P, T, 3] (x, y, heading in the ego frame; "
                                "m, rad), got " + std::to_string(arr.ndim()) + " dimensions");
  }
  std::vector<Trajectory> out;
  for (py::ssize_t p = 0; p < arr.shape(0); ++p) {
    out.push_back(PlanFromArray(arr.attr("__getitem__")(p), interval_s,
                                who + "[" + std::to_string(p) + "]" + closing, validate));
  }
  return out;
}

// Per-proposal columns (NAVSIM's names, as `wrft score --json`) as numpy arrays.
py::dict ScoresToDict(const std::vector<scoring::ProposalScore>& scores) {
  std::map<std::string, std::vector<double>> numbers;
  std::vector<std::string> order;
  for (size_t p = 0; p < scores.size(); ++p) {
    const nlohmann::json j = harness::SubScoresJson(scores[p]);
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!numbers.count(it.key())) {
        numbers[it.key()] = std::vector<double>(scores.size(), std::nan(""));
        order.push_back(it.key());
      }
      if (it->is_number() || it->is_boolean())
        numbers[it.key()][p] = it->is_boolean() ? (it->get<bool>() ? 1.0 : 0.0) : it->get<double>();
    }
  }
  py::dict d;
  for (const std::string& key : order) {
    if (key == "valid") {
      py::array_t<bool> a(static_cast<py::ssize_t>(scores.size()));
      for (size_t p = 0; p < scores.size(); ++p) a.mutable_at(p) = numbers[key][p] != 0.0;
      d[key.c_str()] = a;
    } else {
      d[key.c_str()] = py::array_t<double>(static_cast<py::ssize_t>(scores.size()), numbers[key].data());
    }
  }
  py::array_t<double> states({static_cast<py::ssize_t>(scores.size()), py::ssize_t{41}, py::ssize_t{11}});
  double* s = states.mutable_data();
  std::fill(s, s + states.size(), std::nan(""));
  py::list invalid;
  for (size_t p = 0; p < scores.size(); ++p) {
    for (size_t k = 0; k < scores[p].states.size() && k < 41; ++k) {
      const auto fields = scoring::SimStateFields(scores[p].states[k]);
      std::copy(fields.begin(), fields.end(), s + (p * 41 + k) * 11);
    }
    invalid.append(scores[p].valid ? std::string() : scores[p].invalid_reason);
  }
  d["states"] = states;
  d["state_fields"] = std::vector<std::string>(scoring::kSimStateFieldNames.begin(),
                                                scoring::kSimStateFieldNames.end());
  d["invalid_reason"] = invalid;
  return d;
}

py::dict Score(const py::object& scene_arg, const py::object& plans_arg, bool epdms,
               double interval_s, const std::string& lqr_velocity_fit) {
  const scoring::ScoringScene scene = SceneFromArg(scene_arg);
  const std::vector<Trajectory> plans =
      PlansFromArg(plans_arg, interval_s, "plans", "", /*validate=*/false);
  scoring::ScorerConfig config;
  config.lqr.velocity_fit = scoring::ParseVelocityFit(lqr_velocity_fit, "lqr_velocity_fit");
  std::vector<scoring::ProposalScore> scores;
  scoring::ProposalScore reference;
  {
    py::gil_scoped_release nogil;
    const scoring::PdmScorer scorer(scene, config);
    const scoring::PdmClosedPlan pdm = scoring::PlanPdmClosed(scorer);
    scores = scorer.ScorePlans(pdm.reference, plans, &pdm.reference_v2);
    reference = pdm.reference;
  }
  if (!epdms) {
    for (auto& s : scores) s.v2.computed = false;
    reference.v2.computed = false;
  }
  py::dict d = ScoresToDict(scores);
  py::dict pdm_closed;
  const py::dict ref = ScoresToDict({reference});
  for (const auto& item : ref) {
    const std::string key = py::str(item.first);
    if (key == "states" || key == "state_fields" || key == "invalid_reason") continue;
    pdm_closed[item.first] = item.second.attr("__getitem__")(0).attr("item")();
  }
  d["pdm_closed"] = pdm_closed;
  d["token"] = scene.token;
  return d;
}

py::dict SubScores(const scoring::ProposalScore& s) {
  const nlohmann::json j = harness::SubScoresJson(s);
  py::dict d;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_boolean()) d[it.key().c_str()] = it->get<bool>();
    else if (it->is_number()) d[it.key().c_str()] = it->get<double>();
    else d[it.key().c_str()] = py::none();
  }
  if (!s.valid) d["invalid_reason"] = s.invalid_reason;
  return d;
}

// SimStates as [N, 11] (scoring::kSimStateFieldNames).
py::array_t<double> StatesArray(const std::vector<scoring::SimState>& states) {
  py::array_t<double> a({static_cast<py::ssize_t>(states.size()), py::ssize_t{11}});
  double* out = a.mutable_data();
  for (size_t k = 0; k < states.size(); ++k) {
    const auto fields = scoring::SimStateFields(states[k]);
    std::copy(fields.begin(), fields.end(), out + k * 11);
  }
  return a;
}

// Agent tracks as arrays: ids, classes, sizes, and per 0.1 s step the box centre pose (x, y,
// heading; world frame) and velocity (world frame), NaN where an agent is absent.
py::dict FuturesToDict(const std::vector<scoring::AgentTrack>& tracks) {
  size_t steps = 0;
  for (const auto& t : tracks) steps = std::max(steps, t.steps.size());
  const auto A = static_cast<py::ssize_t>(tracks.size()), K = static_cast<py::ssize_t>(steps);
  py::array_t<double> poses({A, K, py::ssize_t{3}}), velocities({A, K, py::ssize_t{2}});
  py::array_t<double> sizes({A, py::ssize_t{2}});
  double* P = poses.mutable_data();
  double* V = velocities.mutable_data();
  std::fill(P, P + poses.size(), std::nan(""));
  std::fill(V, V + velocities.size(), std::nan(""));
  py::list ids, classes;
  for (py::ssize_t a = 0; a < A; ++a) {
    const scoring::AgentTrack& t = tracks[a];
    ids.append(t.id);
    classes.append(AgentClassName(t.cls));
    sizes.mutable_at(a, 0) = t.length_m;
    sizes.mutable_at(a, 1) = t.width_m;
    for (size_t k = 0; k < t.steps.size(); ++k) {
      if (!t.steps[k]) continue;
      const scoring::AgentSample& s = *t.steps[k];
      double* p = P + (a * K + static_cast<py::ssize_t>(k)) * 3;
      p[0] = s.X_W_center.x;
      p[1] = s.X_W_center.y;
      p[2] = s.X_W_center.yaw_rad;
      double* v = V + (a * K + static_cast<py::ssize_t>(k)) * 2;
      v[0] = s.velocity_world_mps.x;
      v[1] = s.velocity_world_mps.y;
    }
  }
  py::dict d;
  d["ids"] = ids;
  d["classes"] = classes;
  d["size_m"] = sizes;
  d["poses"] = poses;
  d["velocities"] = velocities;
  d["step_s"] = 0.1;
  return d;
}

// The Python-facing Env: scenario selection, sensors, the gym calling convention.
class Env {
 public:
  Env(const std::string& scenario_or_suite, const std::string& mode, const std::string& rig,
      double scale, bool images, bool privileged, std::optional<uint64_t> seed,
      const std::string& scenario_name, const std::string& metric)
      : metric_(metric) {
    if (metric != "pdms" && metric != "epdms")
      throw std::invalid_argument("metric: expected 'pdms' or 'epdms', got '" + metric + "'");
    try {
      scenarios_ = scenarios::LoadSuite(scenario_or_suite).scenarios;
    } catch (const std::exception&) {
      if (!std::filesystem::is_regular_file(scenario_or_suite)) throw;
      scenarios_ = {scenarios::LoadScenarioFile(scenario_or_suite)};
    }
    if (!scenario_name.empty()) {
      std::vector<scenarios::ScenarioSpec> picked;
      for (const auto& s : scenarios_)
        if (s.name == scenario_name) picked.push_back(s);
      if (picked.empty()) {
        throw std::invalid_argument(scenario_or_suite + ": no scenario named '" + scenario_name + "'");
      }
      scenarios_ = picked;
    }
    if (scenarios_.empty()) throw std::invalid_argument(scenario_or_suite + ": no scenarios");
    for (auto& s : scenarios_) {
      if (!mode.empty()) s.mode = scenarios::EvalModeFromString(mode);
      if (seed) s.seed = *seed;
    }
    EnvSensors sensors;
    sensors.images = images;
    sensors.privileged = privileged;
    if (images) sensors.rig = render::LoadRig(rig, scale);
    sensors_.images = images;
    sensors_.depth = images;
    sensors_.semantics = images;
    sensors_.privileged = privileged;
    harness::EpisodeOptions options;
    options.scorer.epdms = true;
    session_ = std::make_unique<EnvSession>(std::move(sensors), std::move(options));
  }

  py::tuple Reset(std::optional<int> index) {
    if (index) {
      if (*index < 0 || *index >= static_cast<int>(scenarios_.size()))
        throw std::out_of_range("reset(index): 0 .. " + std::to_string(scenarios_.size() - 1));
      next_ = *index;
    }
    current_ = next_;
    next_ = (next_ + 1) % static_cast<int>(scenarios_.size());
    EnvStep step;
    {
      py::gil_scoped_release nogil;
      step = session_->Reset(scenarios_[current_]);
    }
    window_ = 0;
    py::dict info = Info(step);
    if (step.done) {
      throw std::runtime_error(scenarios_[current_].name + ": the episode ended before its first "
                               "window: " + (step.result ? step.result->error : std::string()));
    }
    last_obs_ = ObservationToDict(step.observation->observation, sensors_);
    return py::make_tuple(last_obs_, info);
  }

  py::tuple Step(const py::object& plan, double interval_s) {
    const Trajectory traj = PlanFromArray(plan, interval_s, "Env.step(plan)");
    EnvStep step;
    {
      py::gil_scoped_release nogil;
      step = session_->Step(traj);
    }
    ++window_;
    double reward = 0.0;
    if (step.has_score) reward = Reward(step.score);
    py::dict info = Info(step);
    bool terminated = false, truncated = false;
    if (step.done) {
      terminated = step.result && !step.result->ok;
      truncated = !terminated;
    } else {
      last_obs_ = ObservationToDict(step.observation->observation, sensors_);
    }
    return py::make_tuple(last_obs_, reward, terminated, truncated, info);
  }

  // What-ifs of plans [P, T, 3] at the current window: per plan its reward and sub-scores exactly
  // as step(plan) would give them, the simulated scoring states, the executed motion and the
  // agents' futures it is scored against (a SUMO fork per plan in reactive mode).
  py::list Fork(const py::object& plans, double interval_s) {
    if (!session_) throw std::logic_error("Env.fork(): the Env is closed");
    const std::vector<Trajectory> trajs =
        PlansFromArg(plans, interval_s, "Env.fork(plans", ")", /*validate=*/true);
    std::vector<harness::WhatIf> what_ifs;
    {
      py::gil_scoped_release nogil;
      what_ifs = session_->Fork(trajs);
    }
    py::list out;
    for (const harness::WhatIf& w : what_ifs) {
      py::dict d;
      d["reward"] = Reward(w.score);
      d["scores"] = SubScores(w.score);
      d["states"] = StatesArray(w.score.states);
      d["executed"] = StatesArray(w.executed);
      d["futures"] = FuturesToDict(w.futures);
      out.append(d);
    }
    return out;
  }

  void Close() { session_.reset(); }
  int size() const { return static_cast<int>(scenarios_.size()); }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& s : scenarios_) n.push_back(s.name);
    return n;
  }

 private:
  // A window's reward under the Env's metric.
  double Reward(const scoring::ProposalScore& score) const {
    return metric_ == "epdms" ? score.v2.epdms : score.pdms;
  }

  py::dict Info(const EnvStep& step) const {
    py::dict info;
    const auto& s = scenarios_[current_];
    info["scenario"] = s.name;
    info["family"] = s.family;
    info["mode"] = scenarios::EvalModeName(s.mode);
    info["window"] = window_;
    if (step.has_score) info["scores"] = SubScores(step.score);
    if (step.done && step.result) {
      const harness::EpisodeResult& r = *step.result;
      py::dict e;
      e["ok"] = r.ok;
      e["error"] = r.error;
      e["windows"] = static_cast<int>(r.windows.size());
      e["mean_pdms"] = r.mean_pdms;
      e["mean_epdms"] = r.mean_epdms;
      e["route_completion"] = r.route_completion;
      e["off_road_s"] = r.off_road_s;
      e["reversing_s"] = r.reversing_s;
      e["at_fault_collisions"] = r.at_fault_collisions;
      e["collision_events"] = static_cast<int>(r.collision_events.size());
      e["cls_name"] = r.cls_name;
      e["cls"] = r.cls.score;
      info["episode"] = e;
    }
    return info;
  }

  std::string metric_;
  std::vector<scenarios::ScenarioSpec> scenarios_;
  SensorConfig sensors_;
  std::unique_ptr<EnvSession> session_;
  int current_ = 0, next_ = 0, window_ = 0;
  py::object last_obs_ = py::none();
};

// Python objects handed to wrft.run, by id, for the "python-object:" policy prefix.
std::mutex g_objects_mutex;
std::map<std::string, py::object>* g_objects = new std::map<std::string, py::object>();

std::string WrftExecutable() {
  if (const char* env = std::getenv("WRFT_EXECUTABLE")) return env;
  return WRFT_EXECUTABLE_PATH;
}

py::dict Run(const std::string& suite, const py::object& policy, const std::string& out,
             const std::string& mode, int limit, int jobs, const std::string& metric, bool resume,
             bool allow_failures) {
  harness::RunOptions options;
  options.suite = suite;
  options.out_dir = out;
  options.mode = mode;
  options.limit = limit;
  options.jobs = jobs;
  options.metric = metric;
  options.resume = resume;
  options.allow_failures = allow_failures;
  options.self_exe = WrftExecutable();
  std::string key;
  if (py::isinstance<py::str>(policy)) {
    options.policy = policy.cast<std::string>();
  } else {
    if (jobs != 1) {
      throw std::invalid_argument("wrft.run: a Python policy object runs in this process only; "
                                  "use jobs=1, or give 'python:FILE.py:CLASS' to run workers");
    }
    static std::atomic<int> counter{0};
    key = std::to_string(counter++);
    {
      std::lock_guard<std::mutex> lock(g_objects_mutex);
      (*g_objects)[key] = policy;
    }
    const std::string cls = py::str(py::type::of(policy).attr("__name__"));
    options.policy = "python-object:" + key + ":" + cls;
  }
  options.argv = {options.self_exe, "run", "--suite", suite, "--policy", options.policy,
                  "--out", out};
  int code = 0;
  std::string error;
  {
    py::gil_scoped_release nogil;
    RunOnSimThread([&] {
      try {
        code = harness::RunSuiteCommand(options, std::cout);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }).wait();
  }
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(g_objects_mutex);
    g_objects->erase(key);
  }
  if (!error.empty()) throw std::invalid_argument(error);
  py::dict result;
  result["exit_code"] = code;
  const std::string summary = out + "/summary.json";
  if (std::filesystem::is_regular_file(summary)) {
    std::ifstream in(summary);
    std::stringstream text;
    text << in.rdbuf();
    result["summary"] = py::module_::import("json").attr("loads")(text.str());
  }
  return result;
}

}  // namespace

PYBIND11_MODULE(wrft, m) {
  m.doc() = "wrft: closed-loop driving benchmark (NAVSIM-style PDMS / EPDMS) from Python";
  RegisterPythonPolicies();
  harness::RegisterPolicyFactory("python-object:", [](const std::string& rest) {
    const std::string key = rest.substr(0, rest.find(':'));
    py::gil_scoped_acquire gil;
    std::lock_guard<std::mutex> lock(g_objects_mutex);
    const auto it = g_objects->find(key);
    if (it == g_objects->end()) throw std::invalid_argument("python-object:" + rest + ": gone");
    return std::unique_ptr<harness::Policy>(
        new PythonPolicy(it->second, "python:" + rest.substr(rest.find(':') + 1)));
  });

  m.def("score", &Score, py::arg("scene"), py::arg("plans"), py::arg("epdms") = false,
        py::arg("interval_s") = 0.5, py::arg("lqr_velocity_fit") = "navsim",
        "Scores plans [P, T, 3] (ego frame; m, rad; poses at (i + 1) * interval_s) against a scene "
        "(file path or dict), as `wrft score`: a dict of per-plan arrays under NAVSIM's column "
        "names, 'states' [P, 41, 11], and PDM-Closed's 'pdm_closed' scores.");

  py::class_<Env>(m, "Env",
                  "A closed-loop episode stepped from Python, one planning window per step, "
                  "gym's calling convention (docs/python.md).")
      .def(py::init<const std::string&, const std::string&, const std::string&, double, bool, bool,
                    std::optional<uint64_t>, const std::string&, const std::string&>(),
           py::arg("scenario_or_suite"), py::arg("mode") = "", py::arg("rig") = "navsim",
           py::arg("scale") = 0.0625, py::arg("images") = true, py::arg("privileged") = false,
           py::arg("seed") = py::none(), py::arg("scenario") = "", py::arg("metric") = "pdms")
      .def("reset", &Env::Reset, py::arg("index") = py::none(),
           "Starts the next scenario (or `index`): (obs, info).")
      .def("step", &Env::Step, py::arg("plan"), py::arg("interval_s") = 0.5,
           "Plans the current window: (obs, reward, terminated, truncated, info).")
      .def("fork", &Env::Fork, py::arg("plans"), py::arg("interval_s") = 0.5,
           "What-ifs of plans [P, T, 3] at the current window, the episode left as it was: per "
           "plan a dict with 'reward' and 'scores' (exactly what step(plan) would give), "
           "'states' [41, 11], 'executed' [41, 11] and the agents' 'futures' it is scored "
           "against (a SUMO fork per plan in reactive mode).")
      .def("close", &Env::Close)
      .def("__len__", &Env::size)
      .def_property_readonly("scenarios", &Env::names);

  m.def("run", &Run, py::arg("suite"), py::arg("policy"), py::arg("out"), py::arg("mode") = "",
        py::arg("limit") = 0, py::arg("jobs") = 1, py::arg("metric") = "pdms",
        py::arg("resume") = false, py::arg("allow_failures") = true,
        "Runs a suite as `wrft run` with a policy spec or a Python policy object; returns "
        "{'exit_code', 'summary'}.");
}

}  // namespace wrft::python
