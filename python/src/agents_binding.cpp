// docksim Python extension — the C++ controllers: a trained policy file (agents/include/docksim/agents/policy_file.h
// PolicyNet, what `docksim run --controller POLICY.npz` runs) and the classical baseline
// (agents/include/docksim/agents/baseline/los_pid.h). Both give exactly the commands the CLI would.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include <fmt/format.h>

#include "docksim/agents/baseline/los_pid.h"
#include "bindings.h"
#include "convert.h"
#include "docksim/agents/policy_file.h"

namespace docksim::python {

namespace {

using Observations = py::array_t<float, py::array::c_style | py::array::forcecast>;

// obs of shape (d,) or (B, d) as float32, finite; returns B (0 for a single observation).
Observations read_obs(py::handle obs, std::size_t d, py::ssize_t& batch) {
  Observations a = Observations::ensure(obs);
  if (!a) {
    PyErr_Clear();
    throw py::value_error("docksim: the observation must be an array of numbers");
  }
  const auto n = static_cast<py::ssize_t>(d);
  if (!((a.ndim() == 1 && a.shape(0) == n) || (a.ndim() == 2 && a.shape(1) == n)))
    throw py::value_error(fmt::format("docksim: the observation has shape {} (expected ({},) or (batch, {}))",
                                      shape_text(a), n, n));
  batch = a.ndim() == 2 ? a.shape(0) : 0;
  const float* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i])) throw py::value_error(fmt::format("docksim: the observation has a non-finite value at flat index {}", i));
  return a;
}

// Runs act(obs row) for each row (one at a time: the same float32 arithmetic as the CLI).
template <class Act>
py::array_t<double> act_rows(py::handle obs, std::size_t d, std::size_t a_size, Act act) {
  py::ssize_t batch = 0;
  const Observations o = read_obs(obs, d, batch);
  const py::ssize_t rows = batch == 0 ? 1 : batch;
  py::array_t<double> out = batch == 0 ? py::array_t<double>(static_cast<py::ssize_t>(a_size))
                                      : py::array_t<double>({batch, static_cast<py::ssize_t>(a_size)});
  double* y = out.mutable_data();
  for (py::ssize_t i = 0; i < rows; ++i) {
    const std::vector<double> a = act(std::span<const float>(o.data() + i * static_cast<py::ssize_t>(d), d));
    for (std::size_t j = 0; j < a_size; ++j) y[i * static_cast<py::ssize_t>(a_size) + static_cast<py::ssize_t>(j)] = a[j];
  }
  return out;
}

struct PolicyCore {
  explicit PolicyCore(const std::string& path) : file(path), net(agents::load_policy(path)) {}
  std::string file;
  agents::PolicyNet net;
  std::mutex mu;
};

struct BaselineCore {
  explicit BaselineCore(const DockingEnv& env) : ctl(env), obs_size(env.observation_space().size()),
                                                  act_size(env.action_space().size()) {}
  agents::BaselineController ctl;
  std::size_t obs_size, act_size;
  std::mutex mu;
};

}  // namespace

void bind_agents(py::module_& m) {
  py::class_<PolicyCore>(m, "Policy", "A trained policy file (.npz from docksim train), run in C++ (float32).")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("__call__",
           [](PolicyCore& p, py::handle obs) {
             Busy busy(p.mu);
             const auto& f = p.net.file();
             return act_rows(obs, f.observation_space.size(), static_cast<std::size_t>(f.action_take),
                             [&](std::span<const float> x) { return p.net.act(x); });
           },
           py::arg("obs"), "action(s) in [-1, 1] as float64 (the float32 network outputs, exactly as the CLI uses them): (A,) for one observation, (B, A) for a batch")
      .def("check", [](const PolicyCore& p, py::handle env_core) {
             const DockingEnv& env = docking_env(env_core);
             return agents::check_policy_fits(p.net.file(), env.observation_space(), env.action_space(),
                                              env.scenario().file, p.file);
           },
           py::arg("env"), "LoadError if the policy does not fit the environment; returns warnings")
      .def_property_readonly("path", [](const PolicyCore& p) { return p.file; })
      .def_property_readonly("algorithm", [](const PolicyCore& p) { return p.net.file().algorithm; })
      .def_property_readonly("observation_space", [](const PolicyCore& p) { return box_tuple(p.net.file().observation_space); })
      .def_property_readonly("action_space", [](const PolicyCore& p) { return box_tuple(p.net.file().action_space); })
      .def_property_readonly("scenario_file", [](const PolicyCore& p) { return p.net.file().scenario_file; });

  py::class_<BaselineCore>(m, "Baseline", "The classical LOS + PID baseline controller of `docksim run`.")
      .def(py::init([](py::handle env_core) { return std::make_unique<BaselineCore>(docking_env(env_core)); }),
           py::arg("env"), py::keep_alive<1, 2>())
      .def("reset", [](BaselineCore& b) { Busy busy(b.mu); b.ctl.reset(); }, "call at the start of every episode")
      .def("__call__",
           [](BaselineCore& b, py::handle obs) {
             Busy busy(b.mu);
             if (py::array::ensure(obs) && py::array::ensure(obs).ndim() != 1)
               throw py::value_error("docksim: the baseline keeps state per episode: give it one observation of shape "
                                     "(d,) at a time (one Baseline per environment)");
             return act_rows(obs, b.obs_size, b.act_size, [&](std::span<const float> x) { return b.ctl.act(x); });
           },
           py::arg("obs"));
}

}  // namespace docksim::python
