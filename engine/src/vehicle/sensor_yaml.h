// docksim — reading `sensors:` lists of vehicle and scenario files (private to the engine).
#pragma once

#include <vector>

#include "docksim/sensor_def.h"
#include "io/yaml_reader.h"

namespace docksim {

// Reads a `sensors:` list into `into`. A sensor without `name` is called sonar<k>, k its index
// in `into`. A name used twice in the list is an error; a name already in `into` (read from
// another file: the vehicle's sensors, when reading a scenario) is replaced in place.
// uuv: the vehicle file's `convention: uuv` (z-up body frame; see assets/vehicles/README.md).
// Throws LoadError at the offending key.
void read_sensors(const YamlNode& list, bool uuv, std::vector<SensorDef>& into);

}  // namespace docksim
