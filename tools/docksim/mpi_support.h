// docksim CLI — MPI where this docksim was built with it (agents/mpi/, option DOCKSIM_MPI),
// and a clear message naming the packages to install where it was not.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "docksim/agents/data_parallel.h"

namespace docksim::cli {

bool built_with_mpi();

// The MPI world of a process started by mpirun with more than one rank (MPI initialised
// here, finalised when the pointer goes); null when not started by mpirun or with one rank.
// Started by mpirun without MPI in the build: std::invalid_argument.
std::unique_ptr<agents::DataParallel> data_parallel_world();
// MPI_Abort: every rank of the job ends with `code`.
[[noreturn]] void abort_world(agents::DataParallel& world, int code);

// The ranks that share out a sweep's cells (tools/docksim/sweep_pool.cpp).
class SweepRanks {
 public:
  virtual ~SweepRanks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual std::string host() const = 0;
  // Waits for every rank, running poll() about every interval_s meanwhile.
  virtual void barrier_while(const std::function<void()>& poll, double interval_s) = 0;
  // Every rank's flag, or-ed (true on every rank if true on any).
  virtual bool any(bool flag) = 0;
};
// MPI_COMM_WORLD's ranks (also a single process that was not started by mpirun: MPI's
// singleton). Without MPI in the build: std::invalid_argument naming what to install.
std::unique_ptr<SweepRanks> mpi_sweep_ranks();

// The message for a docksim built without MPI.
std::string no_mpi_message(const std::string& what);

}  // namespace docksim::cli
