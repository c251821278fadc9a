#include "drft/campaign/map_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>


namespace drft {

namespace {
constexpr const char* kStopped = "finished cases are in the checkpoint; rerun with --resume";
}  // namespace

MapRow evaluate_isolated(const CaseEvaluator& evaluator, const MapCase& c) {
  try {
    return evaluator(c);
  } catch (const std::exception& e) {
    return failed_row(e.what());
  } catch (...) {
    return failed_row("unknown exception");
  }
}

ThreadRunner::ThreadRunner(const EvaluatorFactory& factory, std::size_t threads, const CancelToken* cancel)
    : cancel_(cancel) {
  const std::size_t n = threads == 0 ? 1 : threads;
  evaluators_.reserve(n);
  for (std::size_t k = 0; k < n; ++k) evaluators_.push_back(factory());
}

std::vector<MapRow> ThreadRunner::run(const std::vector<MapCase>& cases, const RowCallback& on_row) {
  std::vector<MapRow> rows(cases.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  std::exception_ptr report_error;  // a failing on_row (e.g. a full disk) stops the batch
  auto work = [&](const CaseEvaluator& evaluator) {
    for (std::size_t k = next++; k < cases.size(); k = next++) {
      if (cancelled(cancel_)) return;  // take no new case; run() throws below (cancel.hpp)
      rows[k] = evaluate_isolated(evaluator, cases[k]);
      if (cancelled(cancel_)) return;  // a case cut short by the cancellation is not a result: not reported
      if (!on_row) continue;
      std::lock_guard<std::mutex> lock(report_mutex);
      if (report_error) return;
      try {
        on_row(cases[k], rows[k]);
      } catch (...) {
        report_error = std::current_exception();
        next = cases.size();
        return;
      }
    }
  };
  const std::size_t n = std::min(evaluators_.size(), cases.size());
  if (n <= 1) {
    if (!cases.empty()) work(evaluators_.front());
    if (report_error) std::rethrow_exception(report_error);
    throw_if_cancelled(cancel_, kStopped);
    return rows;
  }
  std::vector<std::thread> pool;
  pool.reserve(n);
  for (std::size_t w = 0; w < n; ++w) pool.emplace_back(work, std::cref(evaluators_[w]));
  for (auto& t : pool) t.join();
  if (report_error) std::rethrow_exception(report_error);
  throw_if_cancelled(cancel_, kStopped);
  return rows;
}

std::size_t default_thread_count() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

}  // namespace drft
