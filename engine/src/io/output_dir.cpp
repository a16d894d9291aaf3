#include "docksim/output_dir.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include "docksim/temp_files.h"

namespace docksim {

namespace fs = std::filesystem;

namespace {

bool is_kept(const fs::path& entry, const OutputDirRules& rules) {
  const std::string name = entry.filename().string();
  return std::find(rules.kept.begin(), rules.kept.end(), name) != rules.kept.end();
}

// "/", the home directory, the working directory and its parents: never replaced.
std::string protected_reason(const fs::path& dir) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) return "";
  if (d == d.root_path()) return "the root directory";
  if (const char* home = std::getenv("HOME"); home && *home && d == fs::weakly_canonical(home, ec))
    return "the home directory";
  for (fs::path p = fs::weakly_canonical(fs::current_path(), ec); !ec && !p.empty(); p = p.parent_path()) {
    if (p == d) return "the working directory or one of its parents";
    if (p == p.parent_path()) break;
  }
  return "";
}

}  // namespace

bool output_dir_occupied(const std::string& dir, const OutputDirRules& rules) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fs::exists(dir, ec);
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (!is_kept(e.path(), rules)) return true;
  return false;
}

void check_output_dir(const std::string& dir, const OutputDirRules& rules, bool force, const std::string& also) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::invalid_argument(fmt::format("{} {}: exists and is not a directory", rules.option, dir));
  if (!output_dir_occupied(dir, rules)) return;
  if (!force)
    throw std::invalid_argument(fmt::format("{} {}: the directory exists and is not empty: give --force to replace it "
                                            "whole{}, or choose another {}",
                                            rules.option, dir, also.empty() ? "" : ", " + also, rules.option));
  if (const std::string why = protected_reason(dir); !why.empty())
    throw std::invalid_argument(fmt::format("{} {}: --force does not replace {}", rules.option, dir, why));
  const bool marked = std::any_of(rules.markers.begin(), rules.markers.end(),
                                  [&](const std::string& m) { return fs::exists(fs::path(dir) / m, ec); });
  if (!marked) {
    std::string names;
    for (const auto& m : rules.markers) names += (names.empty() ? "" : ", ") + m;
    throw std::invalid_argument(fmt::format("{} {}: --force replaces only a docksim output directory, and this one "
                                            "holds none of {}: remove it yourself or choose another {}",
                                            rules.option, dir, names, rules.option));
  }
}

void clear_output_dir(const std::string& dir, const OutputDirRules& rules) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(dir))
    if (!is_kept(e.path(), rules)) doomed.push_back(e.path());
  for (const auto& p : doomed) fs::remove_all(p);
}

StagedDir::StagedDir(std::string dir) {
  const fs::path clean = fs::path(dir).lexically_normal();
  dir_ = (clean.has_filename() ? clean : clean.parent_path()).string();  // "a/b/" -> "a/b"
  path_ = unique_temp_name(dir_);
  fs::create_directories(path_);
}

StagedDir::~StagedDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  forget_temp(path_);
}

void StagedDir::commit() {
  const std::string old = unique_temp_name(path_ + ".old");  // (registers it: before taking the lock)
  std::unique_lock<std::mutex> g(temp_files_lock());  // both renames, or neither, before a stop (temp_files.h)
  std::error_code ec;
  const bool existed = fs::exists(dir_, ec);
  if (existed) {
    fs::rename(dir_, old, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot move {} aside to {}: {}", dir_, old, ec.message()));
  }
  fs::rename(path_, dir_, ec);
  if (ec) {
    std::error_code back;
    if (existed) fs::rename(old, dir_, back);
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", path_, dir_, ec.message()));
  }
  committed_ = true;
  g.unlock();
  if (!existed) return;
  fs::remove_all(old, ec);
  forget_temp(old);
  if (ec) throw std::runtime_error(fmt::format("replaced {}, but cannot remove the old one left in {}: {}", dir_, old,
                                               ec.message()));
}

void check_can_create(const std::string& path, const std::string& option) {
  const std::string what = option.empty() ? path : option + " " + path;
  const fs::path target = fs::absolute(fs::path(path)).lexically_normal();
  fs::path dir = target.has_filename() ? target.parent_path() : target.parent_path().parent_path();
  std::error_code ec;
  while (!fs::exists(dir, ec) && dir.has_relative_path()) dir = dir.parent_path();  // a symlink is followed
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error(fmt::format("{}: cannot create it: {} is not a directory", what, dir.string()));
  const std::string probe = unique_temp_name((dir / ".docksim-write-probe").string());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const int err = errno;
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
  forget_temp(probe);
  if (fd < 0)
    throw std::runtime_error(
        fmt::format("{}: cannot write in {}: {}", what, dir.string(), std::strerror(err)));
}

DirLock::DirLock(const std::string& dir, const std::string& option) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("{} {}: cannot create it: {}", option, dir, ec.message()));
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", dir, std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw std::invalid_argument(fmt::format("{} {}: another docksim process is writing this directory (it holds "
                                              "its lock); wait for it to end, or choose another {}", option, dir,
                                              option));
    throw std::runtime_error(fmt::format("cannot lock {}: {}", dir, std::strerror(err)));
  }
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

}  // namespace docksim
