#include "report_python.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "data_dir.h"

extern char** environ;

namespace docksim::cli {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  const char* py = std::getenv("DOCKSIM_PYTHON");
  const char* override_script = std::getenv("DOCKSIM_PLOT_SCRIPT");
  const std::string path = override_script && script == "plot_learning_curves.py"
                               ? std::string(override_script)
                               : data_dir() + "/tools/" + script;
  std::string cmd = "MPLBACKEND=Agg " + shell_quote(py ? py : "/usr/bin/python3") + " " + shell_quote(path);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  // /bin/sh -c CMD with stdout to a pipe, like popen, but with an empty signal mask: the CLI
  // blocks SIGINT/SIGTERM in its own threads (interrupt.h), and a child would inherit that.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("report: cannot start " + cmd + ": " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  const char* argv[] = {"sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, "/bin/sh", &actions, &attr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    throw std::runtime_error("report: cannot start " + cmd + ": " + std::strerror(rc));
  }
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (status != 0)
    throw std::runtime_error(fmt::format("report: {} failed (exit status {}): {}", script,
                                         WIFEXITED(status) ? WEXITSTATUS(status) : status, cmd));
  return out;
}

}  // namespace docksim::cli
