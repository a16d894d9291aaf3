#include "docksim/agents/sweep/cell_claim.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include "docksim/csv_io.h"

namespace docksim::sweep {

namespace fs = std::filesystem;

namespace {

int open_lock(const std::string& run_dir) {
  fs::create_directories(run_dir);
  const std::string path = (fs::path(run_dir) / "claim.lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);  // no O_CLOEXEC: the trainer inherits it
  if (fd < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", path, std::strerror(errno)));
  return fd;
}

}  // namespace

std::string utc_timestamp() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::optional<CellClaim> CellClaim::try_claim(const std::string& run_dir, const std::string& executor) {
  const int fd = open_lock(run_dir);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) return std::nullopt;
    throw std::runtime_error(fmt::format("cannot lock {}/claim.lock: {}", run_dir, std::strerror(err)));
  }
  AtomicFile f((fs::path(run_dir) / "claim.json").string());
  f.out() << nlohmann::json{{"host", host_name()}, {"pid", ::getpid()}, {"executor", executor}, {"since", utc_timestamp()}}.dump()
          << "\n";
  f.commit();
  return CellClaim(run_dir, fd);
}

CellClaim::~CellClaim() {
  if (fd_ < 0) return;
  std::error_code ec;
  fs::remove(fs::path(dir_) / "claim.json", ec);
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

std::optional<nlohmann::json> claim_holder(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / "claim.lock").string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;  // never claimed
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the probe's shared lock
  if (!held) return std::nullopt;
  std::ifstream in(fs::path(run_dir) / "claim.json");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json{{"host", "?"}, {"pid", 0}, {"executor", "?"}};  // claim.json not written yet
  }
}

bool cell_done(const std::string& run_dir, const EvalSpec& eval) {
  std::ifstream in(fs::path(run_dir) / eval.json_name());
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& runs = j.at("runs");
    return runs.size() == 1 && runs[0].at("episodes").get<int>() == eval.expected_episodes() &&
           runs[0].at("success_rate").is_number();
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace docksim::sweep
