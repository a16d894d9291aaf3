// docksim Python extension — one docking environment (docksim._docksim.Env): the C++ DockingEnv
// with numpy observations, checked actions and info dictionaries. step() and render() release
// the GIL, so environments on different Python threads run at the same time.
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bindings.h"
#include "convert.h"
#include "docksim/env.h"
#include "docksim/scenario.h"
#include "docksim/state.h"
#include "render_frame.h"

namespace docksim::python {

namespace {

class EnvCore {
 public:
  EnvCore(const std::string& scenario, const OverridePairs& overrides, bool record)
      : scenario_(std::make_shared<const ScenarioDef>(load_scenario(scenario, to_overrides(overrides)))),
        env_(scenario_), record_(record) {}

  py::tuple reset(std::optional<std::uint64_t> seed) {
    Busy busy(mu_);
    StepResult r;
    {
      py::gil_scoped_release unlocked;
      r = env_.reset(seed);
      if (record_) {
        trail_.clear();
        trail_.record(env_);
      }
    }
    docked_ = false;
    started_ = true;
    ended_ = false;
    return py::make_tuple(float_array(r.obs), info_dict(r.info));
  }

  py::tuple step(py::handle action) {
    Busy busy(mu_);
    if (!started_) throw std::runtime_error("docksim: call reset() before step()");
    if (ended_) throw std::runtime_error("docksim: the episode has ended (terminated or truncated): call reset()");
    read_action(action, env_.action_space(), action_);
    StepResult r;
    {
      py::gil_scoped_release unlocked;
      r = env_.step(action_);
      if (record_) trail_.record(env_);
    }
    docked_ = r.info.success;
    ended_ = r.terminated || r.truncated;
    return py::make_tuple(float_array(r.obs), r.reward, r.terminated, r.truncated, info_dict(r.info));
  }

  py::array_t<std::uint8_t> render(const FrameOptions& options) {
    if (!record_) throw py::value_error("docksim: this environment was made without render_mode='rgb_array'");
    Busy busy(mu_);
    std::vector<std::uint8_t> rgb;
    {
      py::gil_scoped_release unlocked;
      rgb = frames_.render(*scenario_, trail_, docked_, ended_, options);
    }
    py::array_t<std::uint8_t> out({options.height, options.width, 3});
    std::copy(rgb.begin(), rgb.end(), out.mutable_data());
    return out;
  }

  // The vehicle's state: time, pose eta (NED) and body velocity nu (SNAME), the nose relative to
  // the goal in the station frame, rotor speeds, the commands held in the last step, and the
  // episode's scale factors on the vehicle's added mass and damping (a scenario's coefficients:).
  py::dict state() const {
    Busy busy(mu_);
    const State& s = env_.state();
    const Vec6 e = eta(s), v = nu(env_.model(), s);
    const Vec3 nose = env_.nose_rel_S();
    py::dict d;
    d["t"] = s.t;
    d["eta"] = py::array_t<double>(6, e.data());
    d["nu"] = py::array_t<double>(6, v.data());
    d["nose"] = py::array_t<double>(3, nose.data());
    d["rpm"] = py::array_t<double>(static_cast<py::ssize_t>(s.rpm.size()), s.rpm.data());
    d["commands"] = py::array_t<double>(static_cast<py::ssize_t>(s.commands.size()), s.commands.data());
    py::dict coefficients;
    coefficients["added_mass"] = s.coefficients.added_mass;
    coefficients["damping"] = s.coefficients.damping;
    d["coefficients"] = coefficients;
    return d;
  }

  // bench/python: steps through actions (n x A) in a C++ loop, resetting (continuing the RNG)
  // when an episode ends, with the GIL released; returns the wall time [s] of the loop.
  double time_steps(py::handle actions) {
    Busy busy(mu_);
    if (!started_) throw std::runtime_error("docksim: call reset() before time_steps()");
    std::vector<std::vector<double>> rows;
    const auto a = py::array::ensure(actions);
    if (!a || a.ndim() != 2) throw py::value_error("docksim: time_steps() takes an (n, action size) array");
    read_actions(actions, static_cast<int>(a.shape(0)), env_.action_space(), rows);
    py::gil_scoped_release unlocked;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& row : rows) {
      if (ended_) env_.reset();
      const StepResult r = env_.step(row);
      ended_ = r.terminated || r.truncated;
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void close() {
    Busy busy(mu_);
    frames_ = FrameRenderer{};  // frees the OSMesa context; a later render() makes a new one
  }

  const DockingEnv& env() const { return env_; }
  const ScenarioDef& scenario() const { return *scenario_; }

 private:
  std::shared_ptr<const ScenarioDef> scenario_;
  DockingEnv env_;
  bool record_ = false;
  bool docked_ = false;
  bool started_ = false, ended_ = false;
  std::vector<double> action_;
  EpisodeTrail trail_;
  FrameRenderer frames_;
  mutable std::mutex mu_;
};

CameraDef::Kind camera_kind(const std::string& name) {
  const auto kind = camera_kind_from_string(name);
  if (!kind) throw py::value_error(fmt::format("docksim: unknown camera '{}' (expected top, side, iso or chase)", name));
  return *kind;
}

}  // namespace

const DockingEnv& docking_env(py::handle core) { return core.cast<const EnvCore&>().env(); }

void bind_env(py::module_& m) {
  py::class_<EnvCore>(m, "Env", "One docking environment (the C++ DockingEnv); use docksim.make().")
      .def(py::init<const std::string&, const OverridePairs&, bool>(), py::arg("scenario"),
           py::arg("overrides") = OverridePairs{}, py::arg("record") = false)
      .def("reset", &EnvCore::reset, py::arg("seed") = py::none(), "(obs, info); a seed re-seeds the episode RNG")
      .def("step", &EnvCore::step, py::arg("action"), "(obs, reward, terminated, truncated, info)")
      .def(
          "render",
          [](EnvCore& e, int width, int height, const std::string& camera, int samples, bool docking_view) {
            return e.render({width, height, camera_kind(camera), samples, docking_view});
          },
          py::arg("width") = 640, py::arg("height") = 480, py::arg("camera") = "top", py::arg("samples") = 2,
          py::arg("docking_view") = false, "H x W x 3 uint8 picture of the episode so far")
      .def("state", &EnvCore::state)
      .def("close", &EnvCore::close)
      .def("time_steps", &EnvCore::time_steps, py::arg("actions"))
      .def_property_readonly("observation_space", [](const EnvCore& e) { return box_tuple(e.env().observation_space()); })
      .def_property_readonly("action_space", [](const EnvCore& e) { return box_tuple(e.env().action_space()); })
      .def_property_readonly("scenario_file", [](const EnvCore& e) { return e.scenario().file; })
      .def_property_readonly("scenario_name", [](const EnvCore& e) { return e.scenario().name; })
      .def_property_readonly("scenario_seed", [](const EnvCore& e) { return e.scenario().seed; })
      .def_property_readonly("mode", [](const EnvCore& e) { return std::string(to_string(e.scenario().sim.mode)); })
      .def_property_readonly("control_step", [](const EnvCore& e) { return e.scenario().sim.control_step; })
      .def_property_readonly("max_steps", [](const EnvCore& e) { return e.scenario().task.max_steps; })
      .def_property_readonly("warnings", [](const EnvCore& e) { return e.scenario().warnings; });
}

}  // namespace docksim::python
