#include "subprocess.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "docksim/agents/mpi/mpi_launch.h"

extern char** environ;

namespace docksim::cli {

namespace fs = std::filesystem;

std::string self_exe() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the docksim binary (/proc/self/exe): " + ec.message());
  const std::string s = p.string();
  constexpr std::string_view kDeleted = " (deleted)";
  if (s.size() > kDeleted.size() && s.compare(s.size() - kDeleted.size(), kDeleted.size(), kDeleted) == 0)
    throw std::runtime_error(fmt::format(
        "the docksim binary {} was replaced or deleted after this process started (rebuilt?): "
        "start the command again", s.substr(0, s.size() - kDeleted.size())));
  return s;
}

std::string own_binary() { return "/proc/self/exe"; }

std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const fs::path p = fs::path(dirs.substr(at, end - at).empty() ? "." : dirs.substr(at, end - at)) / name;
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
    at = end + 1;
  }
  return "";
}

pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const SpawnOptions& o) {
  // Everything the child needs is prepared before fork (no allocation after it).
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    if (o.strip_mpi_env && mpi::is_launcher_variable(kv.substr(0, kv.find('=')))) continue;
    env_strings.push_back(kv);
  }
  std::vector<char*> envp, argv;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe_copy = exe;
  std::vector<std::string> args_copy = args;
  // argv[0] for ps and top: the binary's name even when it is started through /proc/self/exe.
  std::error_code ec;
  std::string argv0 = exe == own_binary() ? fs::read_symlink(exe, ec).string() : exe;
  if (argv0.empty()) argv0 = exe;
  argv.push_back(argv0.data());
  for (auto& a : args_copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  int log_fd = -1;
  if (!o.log.empty()) {
    fs::create_directories(fs::path(o.log).parent_path());
    log_fd = ::open(o.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", o.log, std::strerror(errno)));
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    ::setpgid(0, 0);                      // its own group: signals reach its children too
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);   // the parent died: stop (checkpointing) as well
    if (::getppid() != parent) ::_exit(143);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    if (log_fd >= 0) {
      ::dup2(log_fd, 1);
      ::dup2(log_fd, 2);
    }
    ::execve(exe_copy.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  if (log_fd >= 0) ::close(log_fd);
  return pid;
}

namespace {
int decode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }
}  // namespace

std::optional<int> poll_child(pid_t pid) {
  int status = 0;
  const pid_t r = ::waitpid(pid, &status, WNOHANG);
  if (r == 0) return std::nullopt;
  if (r < 0) return 255;
  return decode(status);
}

int wait_child(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 255;
  return decode(status);
}

void terminate_child(pid_t pid) { ::kill(-pid, SIGTERM); }

}  // namespace docksim::cli
