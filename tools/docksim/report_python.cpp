#include "report_python.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "data_dir.h"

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
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("report: cannot start " + cmd);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = ::pclose(pipe);
  if (status != 0)
    throw std::runtime_error(fmt::format("report: {} failed (exit status {}): {}", script,
                                         WIFEXITED(status) ? WEXITSTATUS(status) : status, cmd));
  return out;
}

}  // namespace docksim::cli
