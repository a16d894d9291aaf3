#include "docksim/trajectory_io.h"

#include "docksim/csv_io.h"

namespace docksim {

std::vector<std::string> trajectory_columns(const VehicleDef& v) {
  std::vector<std::string> c = {"t", "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"};
  for (const auto& t : v.thrusters) c.push_back("rpm_" + t.name);
  return c;
}

void write_csv_header(std::ostream& out, const std::vector<std::string>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
}

void write_trajectory_values(std::ostream& out, const Model& m, const State& s) {
  const Vec6 e = eta(s), n = nu(m, s);
  out << format_double(s.t);
  for (int i = 0; i < 6; ++i) out << ',' << format_double(e(i));
  for (int i = 0; i < 6; ++i) out << ',' << format_double(n(i));
  for (double r : s.rpm) out << ',' << format_double(r);
}

}  // namespace docksim
