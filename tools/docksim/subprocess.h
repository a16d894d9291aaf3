// docksim CLI — child processes for sweeps: this docksim binary run again (a sweep cell, its
// train and eval), with its output appended to a log file, in its own process group, told to
// stop (SIGTERM) when its parent dies, and without the MPI launcher's environment (a cell
// started by an MPI rank is not part of the MPI job).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace docksim::cli {

// The running docksim binary's path, for another program to start it (mpirun, sbatch); throws if the
// file was deleted or replaced since this process started (a rebuild during a sweep).
std::string self_exe();
// The running docksim binary for this machine's own children: "/proc/self/exe", which execve opens
// as the very file this process runs even after a rebuild replaced it, so every cell of a sweep runs
// the binary the sweep started with.
std::string own_binary();
// Searches PATH; "" when not found.
std::string find_program(const std::string& name);

struct SpawnOptions {
  std::string log;            // append stdout and stderr here ("": inherit)
  bool strip_mpi_env = true;  // drop OMPI_*, PMIX_*, PMI_* ... (agents/include/docksim/agents/mpi/mpi_launch.h)
};
// Starts `exe args...`; throws std::runtime_error if it cannot.
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const SpawnOptions& o);
// The exit status of a finished child (128 + signal for a signalled one), or nullopt while it runs.
std::optional<int> poll_child(pid_t pid);
int wait_child(pid_t pid);
// SIGTERM to the child's process group (it and its own children).
void terminate_child(pid_t pid);

}  // namespace docksim::cli
