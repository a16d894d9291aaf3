// libFuzzer harness: the scenario reader (load_scenario: YAML, every key's domain, the vehicle
// file it names, the cross-field checks). The scenario sits at scenarios/fuzz.yaml of the private
// input directory, so the shipped `../assets/...` paths resolve. Meshes are named but not
// imported by the reader (compile_scenario does that; the mesh harness covers the importer).
#include <cstddef>
#include <cstdint>

#include "docksim/error.h"
#include "docksim/scenario.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = docksim::fuzz::write_input("scenarios/fuzz.yaml", data, size);
  try {
    (void)docksim::load_scenario(path);
  } catch (const docksim::LoadError&) {
  }
  return 0;
}
