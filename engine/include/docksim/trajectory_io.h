// docksim — trajectory rows: t,x,y,z,phi,theta,psi,u,v,w,p,q,r,rpm_<thruster>...
// Pose of the body origin in NED [m, rad], body velocities (SNAME) [m/s, rad/s], rotor
// speeds [rpm]. Numbers are written with the shortest text that reads back bit-identically.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "docksim/state.h"
#include "docksim/vehicle.h"

namespace docksim {

std::vector<std::string> trajectory_columns(const VehicleDef& v);
void write_csv_header(std::ostream& out, const std::vector<std::string>& columns);
// Writes the trajectory_columns() values of s, without the newline.
void write_trajectory_values(std::ostream& out, const Model& m, const State& s);

}  // namespace docksim
