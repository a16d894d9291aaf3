#include "docksim/agents/mpi/mpi_world.h"

#include <mpi.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace docksim::mpi {

namespace {

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int n = 0;
  MPI_Error_string(code, text, &n);
  throw std::runtime_error(fmt::format("MPI: {} failed: {}", what, std::string(text, static_cast<std::size_t>(n))));
}

int count_of(std::size_t n) {
  if (n > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error("MPI: message larger than 2^31 elements");
  return static_cast<int>(n);
}

}  // namespace

MpiWorld::MpiWorld() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) throw std::logic_error("MpiWorld: MPI is already initialised in this process");
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  // Errors come back as codes (check() turns them into exceptions) instead of aborting.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

void MpiWorld::allreduce_sum(std::span<float> x) {
  check(MPI_Allreduce(MPI_IN_PLACE, x.data(), count_of(x.size()), MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
}

void MpiWorld::allreduce_sum(std::span<double> x) {
  check(MPI_Allreduce(MPI_IN_PLACE, x.data(), count_of(x.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce");
}

void MpiWorld::allgather(std::span<const double> mine, std::span<double> all) {
  if (all.size() != mine.size() * static_cast<std::size_t>(size_)) throw std::logic_error("allgather: wrong size");
  check(MPI_Allgather(mine.data(), count_of(mine.size()), MPI_DOUBLE, all.data(), count_of(mine.size()), MPI_DOUBLE,
                      MPI_COMM_WORLD), "MPI_Allgather");
}

void MpiWorld::allgather(std::span<const std::uint64_t> mine, std::span<std::uint64_t> all) {
  if (all.size() != mine.size() * static_cast<std::size_t>(size_)) throw std::logic_error("allgather: wrong size");
  check(MPI_Allgather(mine.data(), count_of(mine.size()), MPI_UINT64_T, all.data(), count_of(mine.size()),
                      MPI_UINT64_T, MPI_COMM_WORLD), "MPI_Allgather");
}

void MpiWorld::broadcast(std::span<float> x, int root) {
  check(MPI_Bcast(x.data(), count_of(x.size()), MPI_FLOAT, root, MPI_COMM_WORLD), "MPI_Bcast");
}

std::vector<std::vector<std::uint8_t>> MpiWorld::gather_bytes(std::span<const std::uint8_t> mine) {
  int n = count_of(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<std::uint8_t> all;
  if (rank_ == 0) {
    std::size_t total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<std::size_t>(r)] = count_of(total);
      total += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
    }
    all.resize(total);
  }
  check(MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  std::vector<std::vector<std::uint8_t>> out;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r) {
      const auto* p = all.data() + offsets[static_cast<std::size_t>(r)];
      out.emplace_back(p, p + counts[static_cast<std::size_t>(r)]);
    }
  return out;
}

bool MpiWorld::any(bool flag) {
  int mine = flag ? 1 : 0, all = 0;
  check(MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
  return all != 0;
}

void MpiWorld::barrier_while(const std::function<void()>& poll, double interval_s) {
  MPI_Request request;
  check(MPI_Ibarrier(MPI_COMM_WORLD, &request), "MPI_Ibarrier");
  auto next = std::chrono::steady_clock::now();
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    if (std::chrono::steady_clock::now() >= next) {
      poll();
      next = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                    std::chrono::duration<double>(interval_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string MpiWorld::broadcast_text(const std::string& text) {
  int n = rank_ == 0 ? count_of(text.size()) : 0;
  check(MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(n), '\0');
  check(MPI_Bcast(out.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return out;
}

void MpiWorld::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // not reached
}

std::string MpiWorld::processor_name() const {
  char name[MPI_MAX_PROCESSOR_NAME];
  int n = 0;
  MPI_Get_processor_name(name, &n);
  return std::string(name, static_cast<std::size_t>(n));
}

}  // namespace docksim::mpi
