// docksim sweep — a word for a POSIX shell command line (job scripts, plotting commands), and
// running such a command with its output to a log.
#pragma once

#include <cstdlib>
#include <string>

#include <sys/wait.h>

namespace docksim::sweep {

// 'text' with every ' written as '\'' : the shell reads it back as exactly `s`.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs a command; its output goes to `log`. Returns the exit status (-1: did not run).
inline int run_command(const std::string& cmd, const std::string& log) {
  const int status = std::system((cmd + " > " + shell_quote(log) + " 2>&1").c_str());
  return status == -1 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace docksim::sweep
