// libFuzzer harness: the .npz readers — a policy file (load_policy: zip, .npy headers, the JSON
// header, the networks' shapes, the spaces) and a training checkpoint (Archive::load: the same zip
// and .npy layer, the JSON meta), both from the same bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "docksim/agents/archive.h"
#include "docksim/error.h"
#include "docksim/agents/policy_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = docksim::fuzz::write_input("inputs/file.npz", data, size);
  try {
    (void)docksim::agents::load_policy(path);
  } catch (const docksim::LoadError&) {
  }
  try {
    (void)docksim::agents::Archive::load(path);
  } catch (const docksim::LoadError&) {
  }
  return 0;
}
