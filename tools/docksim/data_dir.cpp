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
    const fs::path installed = exe.parent_path().parent_path() / "share" / "docksim";
    if (fs::is_directory(installed / "scenarios", ec)) return installed.string();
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
