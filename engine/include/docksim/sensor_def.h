// docksim — a named range sensor as the vehicle or scenario file lists it (`sensors:`).
// The format (keys, units, defaults) is in assets/vehicles/README.md and scenarios/README.md.
#pragma once

#include <cstdio>
#include <string>

#include "docksim/sonar.h"

namespace docksim {

struct SensorDef {
  std::string name;  // unique in the scenario; letters, digits, '_' (observation and CSV names)
  SonarDef sonar;    // type, mount on the body, beams, fov, range, noise, rate
};

// Beam b of a sensor with `beams` beams as names write it: zero-padded to two digits ("03"),
// or to the digits of beams - 1 beyond 100 beams. Observation: <name>_beam03; run CSV:
// range_<name>_03.
inline std::string beam_index_text(int beam, int beams) {
  const int width = beams > 100 ? static_cast<int>(std::to_string(beams - 1).size()) : 2;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%0*d", width, beam);
  return buf;
}

}  // namespace docksim
