// docksim — the temporaries a process has open (AtomicFile's "<path>.tmp.<pid>.<n>", StagedDir's
// staging directory, the PNG and video writers' temporaries), so that a command stopped by
// SIGINT/SIGTERM can remove them before it exits (tools/docksim/interrupt.h) instead of leaving
// them behind. Header-only (function-local statics of inline functions: one registry per
// program), so the renderer and the video writers, which sit below libdocksim, share it.
//
// A writer registers the temporary's name when it creates it and forgets it once the name is gone
// (renamed into place or removed). Renames into place hold temp_files_lock(), and the remover
// takes it too, so a stop never falls between the two renames of StagedDir::commit.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <system_error>

namespace docksim {

inline std::mutex& temp_files_lock() {
  static std::mutex m;
  return m;
}

namespace detail {
inline std::set<std::string>& temp_files() {
  static std::set<std::string> names;
  return names;
}
}  // namespace detail

inline void register_temp(const std::string& name) {
  std::lock_guard<std::mutex> g(temp_files_lock());
  detail::temp_files().insert(name);
}

inline void forget_temp_locked(const std::string& name) { detail::temp_files().erase(name); }

inline void forget_temp(const std::string& name) {
  std::lock_guard<std::mutex> g(temp_files_lock());
  forget_temp_locked(name);
}

// "<path>.tmp.<pid>.<n>": a temporary name no other process or writer of this process uses,
// registered (removed if the command is stopped).
inline std::string unique_temp_name(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  std::string name = path + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
                     std::to_string(counter.fetch_add(1));
  register_temp(name);
  return name;
}

// Renames the temporary tmp into place at path under the registry's lock (a stop never tears
// it) and forgets it once renamed; ec as std::filesystem::rename sets it.
inline void rename_temp(const std::string& tmp, const std::string& path, std::error_code& ec) {
  std::lock_guard<std::mutex> g(temp_files_lock());
  std::filesystem::rename(tmp, path, ec);
  if (!ec) forget_temp_locked(tmp);
}

// Removes every registered temporary that still exists (files and directory trees); returns how
// many it removed. The caller holds temp_files_lock() (and keeps it: the process is ending).
inline int remove_registered_temps_locked() {
  int removed = 0;
  for (const std::string& name : detail::temp_files()) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(name, ec)) && std::filesystem::remove_all(name, ec) > 0)
      ++removed;
  }
  detail::temp_files().clear();
  return removed;
}

}  // namespace docksim
