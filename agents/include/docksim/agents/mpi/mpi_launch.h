// docksim MPI — was this process started by an MPI launcher, and as which rank? Read from the
// environment the launchers set (OpenMPI's mpirun: OMPI_COMM_WORLD_SIZE / _RANK; MPICH's and
// Slurm's PMI: PMI_SIZE / PMI_RANK), so it works without MPI and before MPI_Init.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <string>

namespace docksim::mpi {

namespace detail {
inline int env_int(const char* a, const char* b) {
  for (const char* name : {a, b})
    if (const char* v = std::getenv(name); v && *v) return std::atoi(v);
  return -1;
}
}  // namespace detail

// The number of processes the launcher started (0: not started by one).
inline int launched_size() { return std::max(0, detail::env_int("OMPI_COMM_WORLD_SIZE", "PMI_SIZE")); }
// This process's rank (0 when not started by a launcher).
inline int launched_rank() { return std::max(0, detail::env_int("OMPI_COMM_WORLD_RANK", "PMI_RANK")); }

// The prefixes of the variables a launcher gives its processes: a child process that must not
// join the MPI job (a sweep cell started by an MPI rank) gets an environment without them.
inline bool is_launcher_variable(const std::string& name) {
  for (const char* p : {"OMPI_", "PMIX_", "PMI_", "OPAL_", "PRTE_", "HYDRA_", "MPI_LOCALRANKID", "MPI_LOCALNRANKS"})
    if (name.rfind(p, 0) == 0) return true;
  return false;
}

}  // namespace docksim::mpi
