// docksim MPI — the one place that includes <mpi.h>: MPI_COMM_WORLD as docksim's
// DataParallel (agents/include/docksim/agents/data_parallel.h: data-parallel PPO) and the few collectives the sweep's
// MPI executor needs (tools/docksim/mpi_support.cpp, sweep_pool.cpp). Built only when CMake
// finds MPI (OpenMPI: Debian's libopenmpi-dev); no MPI type leaves this file pair.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "docksim/agents/data_parallel.h"

namespace docksim::mpi {

class MpiWorld final : public agents::DataParallel {
 public:
  MpiWorld();   // MPI_Init_thread (funneled: only this thread calls MPI); once per process
  ~MpiWorld() override;  // MPI_Finalize
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void allreduce_sum(std::span<float> x) override;
  void allreduce_sum(std::span<double> x) override;
  void allgather(std::span<const double> mine, std::span<double> all) override;
  void allgather(std::span<const std::uint64_t> mine, std::span<std::uint64_t> all) override;
  void broadcast(std::span<float> x, int root) override;
  std::vector<std::vector<std::uint8_t>> gather_bytes(std::span<const std::uint8_t> mine) override;
  bool any(bool flag) override;

  // A barrier that keeps this rank busy: poll() runs every interval_s until every rank has
  // arrived (MPI_Ibarrier + MPI_Test), so rank 0 can keep printing progress while it waits.
  void barrier_while(const std::function<void()>& poll, double interval_s);
  // Rank 0's text on every rank.
  std::string broadcast_text(const std::string& text);
  // Ends every rank of the job (MPI_Abort): after an error on one rank, the others would wait
  // in a collective forever.
  [[noreturn]] void abort(int code);
  std::string processor_name() const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace docksim::mpi
