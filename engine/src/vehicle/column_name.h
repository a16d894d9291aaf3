// Names a vehicle file gives to thrusters and sensors become observation entries, CSV column
// headers (rpm_<name>, cmd_<name>, the actions CSV of docksim simulate) and task.actuated
// entries: letters, digits and '_' only, so no name can tear a CSV header (a comma, a quote, a
// line break) or hide in white space.
#pragma once

#include <algorithm>
#include <string>

namespace docksim {

inline bool is_column_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace docksim
