// docksim sweep — who runs a cell, and whether it is done.
//
// A claim is an exclusive lock (flock) on RUN/claim.lock, taken without waiting and held for
// the cell's whole train + eval; RUN/claim.json (written atomically) says by whom. The kernel
// releases the lock when every process holding it has ended, so a killed sweep leaves no stale
// claim: nothing to clean up before restarting, and two executors (local processes, MPI ranks,
// Slurm tasks; on NFS the lock is an NFS byte-range lock) never run the same cell at once. The
// lock's descriptor is inherited by the training process, which therefore keeps the cell
// claimed even if the process that claimed it is killed first.
//
// Done: RUN/<eval json> (EvalSpec::json_name) parses and holds one run with the protocol's
// number of episodes. A half-written file cannot exist (docksim eval writes it atomically).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "docksim/agents/sweep/sweep_spec.h"

namespace docksim::sweep {

class CellClaim {
 public:
  // Claims run_dir (created if needed) for `executor` (e.g. "local", "mpi rank 1", "slurm 12_3");
  // nullopt when another process holds it.
  static std::optional<CellClaim> try_claim(const std::string& run_dir, const std::string& executor);
  CellClaim(CellClaim&& o) noexcept : dir_(std::move(o.dir_)), fd_(o.fd_) { o.fd_ = -1; }
  CellClaim& operator=(CellClaim&&) = delete;
  CellClaim(const CellClaim&) = delete;
  ~CellClaim();  // removes claim.json and releases the lock

 private:
  CellClaim(std::string dir, int fd) : dir_(std::move(dir)), fd_(fd) {}
  std::string dir_;
  int fd_ = -1;
};

// The claim.json of a held claim; nullopt when nobody holds the cell. (It probes the lock for a
// moment: a claim attempt at that very moment fails and is retried by the executors.)
std::optional<nlohmann::json> claim_holder(const std::string& run_dir);

bool cell_done(const std::string& run_dir, const EvalSpec& eval);

// This machine's name, for claims and events.
std::string host_name();
// The time now, UTC, as 2026-12-16T11:25:48Z.
std::string utc_timestamp();

}  // namespace docksim::sweep
