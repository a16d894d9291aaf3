// libFuzzer harness: the mesh importer (load_mesh: assimp, then docksim's merge, transforms and
// checks). The first byte chooses the format by the file's extension — OBJ, STL (ASCII or
// binary) or PLY —, the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "docksim/error.h"
#include "docksim/mesh.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {"obj", "stl", "ply"};
  const std::string name = std::string("inputs/mesh.") + kExtensions[data[0] % 3];
  docksim::MeshDef def = docksim::default_mesh_def();
  def.path = docksim::fuzz::write_input(name, data + 1, size - 1);
  def.where = {def.path, 0, 0};
  try {
    (void)docksim::load_mesh(def);
  } catch (const docksim::LoadError&) {
  }
  return 0;
}
