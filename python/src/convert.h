// docksim Python extension — conversions between the C++ environment and numpy / Python:
// checked actions, observations, spaces and the info dictionary.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <vector>

#include "docksim/env.h"

namespace docksim::python {

namespace py = pybind11;

// A float32 numpy array copy of x.
py::array_t<float> float_array(std::span<const float> x);

// (low, high, names) of a Box: float32 arrays and a list of str.
py::tuple box_tuple(const Box& box);

// Reads one action of `size` values (any array-like of numbers, shape (size,)) into out.
// Throws py::value_error, naming the problem: not numbers, the wrong shape, a NaN or infinite
// value (its index). Values outside [-1, 1] are left to the environment, which clips them.
void read_action(py::handle action, const Box& space, std::vector<double>& out);

// Reads a batch of actions, shape (n, size), row-major, into out[i]. Same checks, naming
// actions[i, j].
void read_actions(py::handle actions, int n, const Box& space, std::vector<std::vector<double>>& out);

// The info dictionary of one step (env.h StepInfo): success, reason ("none" while the episode
// goes on, else docked, left_workspace, surfaced, collision, diverged, time_limit), steps, distance,
// inside_region, inside_capture, held_steps, arrival_speed (only in the success pose),
// thrust_impulse [N s] and thrust_energy [J] (docs/outputs.md),
// contact {onsets, time_s, max_impulse, first_speed (only after a contact), by_zone {...}},
// reward_terms {name: value}. No NaN values: a value that is not defined is left out.
py::dict info_dict(const StepInfo& info);

// "(3,)", "(2, 3)": a shape as numpy prints it.
std::string shape_text(const py::array& a);

}  // namespace docksim::python
