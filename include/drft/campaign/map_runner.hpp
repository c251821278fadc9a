// Evaluating a batch of map cases: the abstract case evaluator and the thread pool.
//
// The builder never calls the solver directly: it hands batches of cases to a
// CaseRunner, which returns one row per case in batch order. Evaluators are made
// by a factory, once per worker, so each worker owns its integrator.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "drft/campaign/map_grid.hpp"
#include "drft/campaign/map_row.hpp"
#include "drft/common/cancel.hpp"

namespace drft {

using CaseEvaluator = std::function<MapRow(const MapCase&)>;
using EvaluatorFactory = std::function<CaseEvaluator()>;
// Called once per finished case, never concurrently.
using RowCallback = std::function<void(const MapCase&, const MapRow&)>;

// Evaluate one case; any exception becomes a failed row with the exception's message.
MapRow evaluate_isolated(const CaseEvaluator& evaluator, const MapCase& c);

class CaseRunner {
 public:
  virtual ~CaseRunner() = default;
  // rows[k] belongs to cases[k]; on_row (may be empty) sees every case once.
  virtual std::vector<MapRow> run(const std::vector<MapCase>& cases, const RowCallback& on_row) = 0;
  // Workers in the whole job (threads x ranks), for per-core rates.
  virtual std::size_t workers() const = 0;
};

// std::thread pool; one evaluator per thread, cases handed out one at a time. When `cancel` (may be
// null; it must outlive the runner) is requested, no new case starts, a case cut short is not
// reported, and run() throws InterruptedError once the workers stopped.
class ThreadRunner : public CaseRunner {
 public:
  ThreadRunner(const EvaluatorFactory& factory, std::size_t threads, const CancelToken* cancel = nullptr);
  std::vector<MapRow> run(const std::vector<MapCase>& cases, const RowCallback& on_row) override;
  std::size_t workers() const override { return evaluators_.size(); }

 private:
  std::vector<CaseEvaluator> evaluators_;
  const CancelToken* cancel_ = nullptr;
};

// Default thread count: hardware concurrency (at least 1).
std::size_t default_thread_count();

}  // namespace drft
