#include "convert.h"

#include <cmath>

#include <fmt/format.h>

namespace docksim::python {

namespace {

using Actions = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The input as a C-contiguous float64 array, or a ValueError saying it is not numbers.
Actions as_numbers(py::handle x, const char* what) {
  Actions a = Actions::ensure(x);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(fmt::format("docksim: {} must be an array of numbers (got {})", what,
                                      py::str(py::type::of(x).attr("__name__")).cast<std::string>()));
  }
  return a;
}

std::string names_text(const Box& space) {
  std::string s;
  for (const auto& n : space.names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

[[noreturn]] void non_finite(const std::string& where, double v) {
  throw py::value_error(fmt::format(
      "docksim: {} is {} (actions must be finite numbers; values outside [-1, 1] are clipped)", where,
      std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")));
}

}  // namespace

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array_t<float> float_array(std::span<const float> x) {
  py::array_t<float> a(static_cast<py::ssize_t>(x.size()));
  std::copy(x.begin(), x.end(), a.mutable_data());
  return a;
}

py::tuple box_tuple(const Box& box) {
  py::list names;
  for (const auto& n : box.names) names.append(n);
  return py::make_tuple(float_array(box.low), float_array(box.high), names);
}

void read_action(py::handle action, const Box& space, std::vector<double>& out) {
  const Actions a = as_numbers(action, "the action");
  const auto n = static_cast<py::ssize_t>(space.size());
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(fmt::format("docksim: the action has shape {} (expected ({},): one value in [-1, 1] per "
                                      "actuated thruster: {})",
                                      shape_text(a), n, names_text(space)));
  const double* p = a.data();
  out.assign(p, p + n);
  for (py::ssize_t j = 0; j < n; ++j)
    if (!std::isfinite(p[j])) non_finite(fmt::format("action[{}]", j), p[j]);
}

void read_actions(py::handle actions, int n, const Box& space, std::vector<std::vector<double>>& out) {
  const Actions a = as_numbers(actions, "the actions");
  const auto m = static_cast<py::ssize_t>(space.size());
  if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != m)
    throw py::value_error(fmt::format("docksim: the actions have shape {} (expected ({}, {}): one row per "
                                      "environment, one value in [-1, 1] per actuated thruster: {})",
                                      shape_text(a), n, m, names_text(space)));
  const double* p = a.data();
  out.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double* row = p + static_cast<py::ssize_t>(i) * m;
    for (py::ssize_t j = 0; j < m; ++j)
      if (!std::isfinite(row[j])) non_finite(fmt::format("actions[{}, {}]", i, j), row[j]);
    out[static_cast<std::size_t>(i)].assign(row, row + m);
  }
}

py::dict info_dict(const StepInfo& info) {
  py::dict d;
  d["success"] = info.success;
  const char* reason = to_string(info.reason);
  d["reason"] = *reason ? reason : "none";  // the episode goes on
  d["steps"] = info.steps;
  d["distance"] = info.distance;
  d["inside_region"] = info.inside_region;
  d["inside_capture"] = info.inside_capture;
  d["held_steps"] = info.held_steps;
  if (std::isfinite(info.arrival_speed) && info.held_steps > 0) d["arrival_speed"] = info.arrival_speed;
  d["thrust_impulse"] = info.thrust_impulse;  // [N s]
  d["thrust_energy"] = info.thrust_energy;    // [J]
  py::dict contact;
  contact["onsets"] = info.contact.onsets;
  contact["time_s"] = info.contact.time_s;
  contact["max_impulse"] = info.contact.max_impulse;
  if (std::isfinite(info.contact.first_speed)) contact["first_speed"] = info.contact.first_speed;
  py::dict zones;
  for (int z = 0; z < kContactZones; ++z)
    zones[to_string(static_cast<ContactZone>(z))] = info.contact.by_zone[static_cast<std::size_t>(z)];
  contact["by_zone"] = zones;
  d["contact"] = contact;
  py::dict terms;
  for (const auto& t : info.reward_terms) terms[py::str(t.name)] = t.value;
  d["reward_terms"] = terms;
  return d;
}

}  // namespace docksim::python
