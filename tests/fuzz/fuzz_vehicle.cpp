// libFuzzer harness: the vehicle reader (load_vehicle: YAML, masses, inertia, added mass, damping,
// thrusters, sensors and their cross-checks).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "docksim/error.h"
#include "docksim/vehicle.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = docksim::fuzz::write_input("inputs/vehicle.yaml", data, size);
  try {
    std::vector<std::string> warnings;
    (void)docksim::load_vehicle(path, &warnings);
  } catch (const docksim::LoadError&) {
  }
  return 0;
}
