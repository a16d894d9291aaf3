// docksim fuzzing — the private input directory (fuzz_input.h).
#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace docksim::fuzz {

namespace {

namespace fs = std::filesystem;

struct InputDir {
  fs::path root;

  InputDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/docksim-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot create " + pattern);
    root = pattern;
    fs::create_directories(root / "scenarios");
    fs::create_directories(root / "sweeps");
    fs::create_directories(root / "inputs");
    fs::create_symlink(fs::path(DOCKSIM_SOURCE_DIR) / "assets", root / "assets");
    fs::create_symlink(fs::path(DOCKSIM_SOURCE_DIR) / "configs", root / "configs");
  }
  ~InputDir() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

InputDir& input_dir() {
  static InputDir dir;
  return dir;
}

}  // namespace

std::string write_input(const std::string& relative_path, const std::uint8_t* data, std::size_t size) {
  const fs::path p = input_dir().root / relative_path;
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz: cannot write " + p.string());
  if (size > 0 && std::fwrite(data, 1, size, f) != size) {
    std::fclose(f);
    throw std::runtime_error("fuzz: short write to " + p.string());
  }
  std::fclose(f);
  return p.string();
}

std::string source_dir() { return DOCKSIM_SOURCE_DIR; }

}  // namespace docksim::fuzz
