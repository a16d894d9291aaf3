// libFuzzer harness: the actions CSV reader (read_actions_csv: the numeric CSV reader and the
// column-to-thruster mapping), for the shipped DeepLeng (5 thrusters).
#include <cstddef>
#include <cstdint>
#include <string>

#include "docksim/actions_csv.h"
#include "docksim/error.h"
#include "docksim/vehicle.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const docksim::VehicleDef vehicle =
      docksim::load_vehicle(docksim::fuzz::source_dir() + "/assets/vehicles/deepleng.yaml");
  const std::string path = docksim::fuzz::write_input("inputs/actions.csv", data, size);
  try {
    (void)docksim::read_actions_csv(path, vehicle);
  } catch (const docksim::LoadError&) {
  }
  return 0;
}
