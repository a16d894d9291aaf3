// docksim — an actions CSV: one row of thruster commands per control step, for open-loop runs
// (`docksim simulate --actions`). The header names the columns after the vehicle's thrusters, in
// any order (a thruster without a column gets command 0); every command is in [-1, 1].
//   surge,lat_rear,lat_front
//   0.5,0,0
#pragma once

#include <string>
#include <vector>

#include "docksim/vehicle.h"

namespace docksim {

// The commands per control step, one value per thruster of `v` in the vehicle's order. Throws
// LoadError (file:line: column: problem) for an unknown or repeated column, no rows, a value out of
// [-1, 1], or anything read_numeric_csv refuses (size limit, non-numeric or non-finite cells,
// ragged rows).
std::vector<std::vector<double>> read_actions_csv(const std::string& path, const VehicleDef& v);

}  // namespace docksim
