// docksim — reading an actions CSV (actions_csv.h).
#include "docksim/actions_csv.h"

#include <algorithm>

#include <fmt/format.h>

#include "docksim/csv_io.h"
#include "docksim/error.h"

namespace docksim {

// Maps the CSV columns to thrusters by name. Thrusters without a column get command 0.
std::vector<std::vector<double>> read_actions_csv(const std::string& path, const VehicleDef& v) {
  CsvTable t = read_numeric_csv(path);
  std::vector<std::string> names;
  for (const auto& th : v.thrusters) names.push_back(th.name);
  std::vector<int> column_of(names.size(), -1);
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    auto it = std::find(names.begin(), names.end(), t.header[c]);
    if (it == names.end()) {
      std::string hint = closest_match(t.header[c], names);
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw LoadError({path, 1, 0}, "header",
                      fmt::format("unknown thruster column '{}'{} (expected thruster names of {}: {})", t.header[c],
                                  hint.empty() ? "" : " (did you mean '" + hint + "'?)", v.name, list));
    }
    const auto i = static_cast<std::size_t>(it - names.begin());
    if (column_of[i] >= 0)
      throw LoadError({path, 1, 0}, "header",
                      fmt::format("thruster column '{}' given twice (columns {} and {}; expected each thruster at "
                                  "most once)", t.header[c], column_of[i] + 1, c + 1));
    column_of[i] = static_cast<int>(c);
  }
  if (t.rows.empty()) throw LoadError({path, 2, 1}, "", "no action rows (expected one row per control step)");
  std::vector<std::vector<double>> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> cmd(names.size(), 0.0);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (column_of[i] < 0) continue;
      double x = t.rows[r][static_cast<std::size_t>(column_of[i])];
      if (x < -1.0 || x > 1.0)
        throw LoadError({path, t.row_lines[r], 0}, names[i],
                        fmt::format("command out of range (got {:g}, expected a value in [-1, 1])", x));
      cmd[i] = x;
    }
    out.push_back(std::move(cmd));
  }
  return out;
}

}  // namespace docksim
