#include "data_dir.h"

#include <filesystem>
#include <system_error>

namespace docksim::cli {

namespace {

std::string find_data_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path prefix = exe.parent_path().parent_path();
    // cmake --install: <prefix>/bin/docksim; pip install: docksim/bin/docksim beside docksim/data.
    for (const fs::path& dir : {prefix / "share" / "docksim", prefix / "data"})
      if (fs::is_directory(dir / "scenarios", ec)) return dir.string();
  }
  return DOCKSIM_SOURCE_DIR;
}

}  // namespace

const std::string& data_dir() {
  static const std::string dir = find_data_dir();
  return dir;
}

std::string data_path(const std::string& rel) { return data_dir() + "/" + rel; }

}  // namespace docksim::cli
