// libFuzzer harness: the sweep-file reader (load_sweep: YAML, the grid's keys and domains, the
// scenario and config files it names; expand: the cells; check_cells: every scenario loads, every
// config file and `set` override applies to its algorithm's configuration with its domain
// checks — what `docksim sweep` does before anything runs). The file sits at sweeps/fuzz.yaml of the private input
// directory, whose configs/ is the source tree's; bare scenario names are the shipped ones.
#include <cstddef>
#include <cstdint>
#include <string>

#include "docksim/error.h"
#include "fuzz_input.h"
#include "docksim/agents/sweep/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = docksim::fuzz::write_input("sweeps/fuzz.yaml", data, size);
  try {
    const docksim::sweep::SweepSpec spec = docksim::sweep::load_sweep(path, docksim::fuzz::source_dir() + "/scenarios");
    (void)docksim::sweep::expand(spec);
    docksim::sweep::check_cells(spec);
  } catch (const docksim::LoadError&) {
  }
  return 0;
}
