#include "map_mpi.hpp"

#include <cstdlib>
#include <string>
#include <unordered_map>

#ifdef DRFT_WITH_MPI
#include <mpi.h>
#endif

#include "drft/common/error.hpp"
#include "drft/campaign/map_row.hpp"

namespace drft::cli {
namespace {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

#ifdef DRFT_WITH_MPI
class MpiRunner : public CaseRunner {
 public:
  MpiRunner(std::unique_ptr<CaseRunner> local, int rank, int size, RowCallback local_finished)
      : local_(std::move(local)), rank_(rank), size_(size), local_finished_(std::move(local_finished)) {}

  std::vector<MapRow> run(const std::vector<MapCase>& cases, const RowCallback& on_row) override {
    std::vector<MapCase> mine;
    for (std::size_t k = static_cast<std::size_t>(rank_); k < cases.size(); k += static_cast<std::size_t>(size_)) {
      mine.push_back(cases[k]);
    }
    const std::vector<MapRow> local_rows = local_->run(mine, local_finished_);
    std::string text;
    for (std::size_t k = 0; k < mine.size(); ++k) text += checkpoint_line(mine[k].cell, local_rows[k]);
    const std::string all = all_gather(text);
    std::unordered_map<CellIndex, MapRow> by_cell = parse(all);
    std::vector<MapRow> rows(cases.size());
    for (std::size_t k = 0; k < cases.size(); ++k) {
      auto it = by_cell.find(cases[k].cell);
      rows[k] = it != by_cell.end() ? std::move(it->second) : failed_row("row lost in MPI exchange");
      if (on_row) on_row(cases[k], rows[k]);
    }
    return rows;
  }

  std::size_t workers() const override { return local_->workers() * static_cast<std::size_t>(size_); }

 private:
  std::string all_gather(const std::string& text) const {
    const int n = static_cast<int>(text.size());
    std::vector<int> counts(static_cast<std::size_t>(size_)), displs(static_cast<std::size_t>(size_));
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size_; ++r) displs[static_cast<std::size_t>(r)] = total, total += counts[static_cast<std::size_t>(r)];
    std::string all(static_cast<std::size_t>(total), '\0');
    MPI_Allgatherv(text.data(), n, MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, MPI_COMM_WORLD);
    return all;
  }

  static std::unordered_map<CellIndex, MapRow> parse(const std::string& all) {
    std::unordered_map<CellIndex, MapRow> by_cell;
    std::size_t pos = 0;
    while (pos < all.size()) {
      const std::size_t end = all.find('\n', pos);
      if (end == std::string::npos) break;
      CellIndex cell = 0;
      MapRow row;
      if (parse_checkpoint_line(all.substr(pos, end - pos), cell, row)) by_cell[cell] = std::move(row);
      pos = end + 1;
    }
    return by_cell;
  }

  std::unique_ptr<CaseRunner> local_;
  int rank_, size_;
  RowCallback local_finished_;
};
#endif

}  // namespace

MpiSession::MpiSession() {
#ifdef DRFT_WITH_MPI
  if (!launched_by_mpi()) return;
  int already = 0;
  MPI_Initialized(&already);
  if (!already) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    initialised_here_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  (void)launched_by_mpi;
#endif
}

MpiSession::~MpiSession() {
#ifdef DRFT_WITH_MPI
  if (initialised_here_) MPI_Finalize();
#endif
}

void MpiSession::abort(int code) const {
#ifdef DRFT_WITH_MPI
  if (active()) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

void MpiSession::barrier() const {
#ifdef DRFT_WITH_MPI
  if (active()) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

std::unique_ptr<CaseRunner> make_distributed_runner(std::unique_ptr<CaseRunner> local, const MpiSession& session,
                                                    RowCallback local_finished) {
#ifdef DRFT_WITH_MPI
  if (session.active()) {
    return std::make_unique<MpiRunner>(std::move(local), session.rank(), session.size(), std::move(local_finished));
  }
#else
  (void)session;
  (void)local_finished;
#endif
  return local;
}

}  // namespace drft::cli
