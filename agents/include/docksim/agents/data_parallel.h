// docksim agents — what data-parallel training needs of a group of processes (ranks), without
// naming MPI: agents/include/docksim/agents/mpi/mpi_world.h implements it with MPI, the trainer and PPO use it
// (trainer.h, ppo.h), and a single process passes none. Every call is collective: all ranks
// make the same calls in the same order with the same sizes.
//
// Data-parallel PPO (as OpenAI Spinning Up's ppo with MPI): each rank steps its own
// environments; the parameters start as rank 0's (broadcast) and every minibatch's gradient is
// averaged over the ranks (allreduce), so they stay identical on every rank (checked after
// every update). See trainer.h for the rest of the scheme.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace docksim::agents {

class DataParallel {
 public:
  virtual ~DataParallel() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // In place: the element-wise sum over the ranks (the same result on every rank).
  virtual void allreduce_sum(std::span<float> x) = 0;
  virtual void allreduce_sum(std::span<double> x) = 0;
  // `all` (size() × mine.size()) receives every rank's `mine`, in rank order.
  virtual void allgather(std::span<const double> mine, std::span<double> all) = 0;
  virtual void allgather(std::span<const std::uint64_t> mine, std::span<std::uint64_t> all) = 0;
  // Rank `root`'s x on every rank.
  virtual void broadcast(std::span<float> x, int root) = 0;
  // Rank 0 receives every rank's bytes (its own included), in rank order; the others get {}.
  virtual std::vector<std::vector<std::uint8_t>> gather_bytes(std::span<const std::uint8_t> mine) = 0;
  // True on every rank if it is true on any.
  virtual bool any(bool flag) = 0;
};

// FNV-1a over bytes: the parameter fingerprint ranks compare.
std::uint64_t fingerprint(std::span<const std::uint8_t> bytes, std::uint64_t h = 14695981039346656037ull);

}  // namespace docksim::agents
