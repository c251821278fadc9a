// MPI distribution of map cases (build option DRFT_WITH_MPI).
//
// Under `mpirun -np K drft map ...` every rank reads the same config and runs the same
// builder; each batch of cases is split over the ranks (case k goes to rank k mod K, each
// rank uses its threads), the rows are all-gathered so every rank sees the whole batch in
// order, and only rank 0 writes files. Without mpirun (or without MPI) the session is
// inactive and the plain thread runner is used.
#pragma once

#include <memory>

#include "drft/campaign/map_runner.hpp"

namespace drft::cli {

class MpiSession {
 public:
  MpiSession();   // initialises MPI only when started by mpirun / srun and built with MPI
  ~MpiSession();  // finalises what it initialised
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Stop every rank after an error on this one (no-op when inactive).
  [[noreturn]] void abort(int code) const;
  // Wait until every rank has arrived (no-op when inactive).
  void barrier() const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialised_here_ = false;
};

// A runner that splits each batch over the session's ranks, each rank running `local`.
// Returns `local` itself when the session is inactive. `local_finished` (optional) sees each of
// this rank's cases as it finishes, before the batch's rows are exchanged (a per-rank checkpoint
// for batches of long cases).
std::unique_ptr<CaseRunner> make_distributed_runner(std::unique_ptr<CaseRunner> local, const MpiSession& session,
                                                    RowCallback local_finished = {});

}  // namespace drft::cli
