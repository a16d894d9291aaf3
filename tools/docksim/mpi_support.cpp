#include "mpi_support.h"

#include <stdexcept>

#include <fmt/format.h>

#include "docksim/agents/mpi/mpi_launch.h"
#ifdef DOCKSIM_HAVE_MPI
#include "docksim/agents/mpi/mpi_world.h"
#endif

namespace docksim::cli {

std::string no_mpi_message(const std::string& what) {
  return fmt::format("{}: this docksim was built without MPI: install OpenMPI (Debian: apt-get install openmpi-bin "
                     "libopenmpi-dev), then configure and build again (cmake --preset default; the DOCKSIM_MPI "
                     "option turns on when MPI is found)", what);
}

#ifdef DOCKSIM_HAVE_MPI

bool built_with_mpi() { return true; }

std::unique_ptr<agents::DataParallel> data_parallel_world() {
  if (mpi::launched_size() <= 1) return nullptr;
  return std::make_unique<mpi::MpiWorld>();
}

void abort_world(agents::DataParallel& world, int code) {
  auto* w = dynamic_cast<mpi::MpiWorld*>(&world);
  if (w) w->abort(code);
  std::exit(code);
}

namespace {
class MpiSweepRanks final : public SweepRanks {
 public:
  int rank() const override { return world_.rank(); }
  int size() const override { return world_.size(); }
  std::string host() const override { return world_.processor_name(); }
  void barrier_while(const std::function<void()>& poll, double interval_s) override {
    world_.barrier_while(poll, interval_s);
  }
  bool any(bool flag) override { return world_.any(flag); }

 private:
  mpi::MpiWorld world_;
};
}  // namespace

std::unique_ptr<SweepRanks> mpi_sweep_ranks() { return std::make_unique<MpiSweepRanks>(); }

#else

bool built_with_mpi() { return false; }

std::unique_ptr<agents::DataParallel> data_parallel_world() {
  if (mpi::launched_size() > 1)
    throw std::invalid_argument(no_mpi_message(fmt::format("started by mpirun with {} ranks", mpi::launched_size())));
  return nullptr;
}

void abort_world(agents::DataParallel&, int code) { std::exit(code); }

std::unique_ptr<SweepRanks> mpi_sweep_ranks() { throw std::invalid_argument(no_mpi_message("--executor mpi")); }

#endif

}  // namespace docksim::cli
