// Long jobs (maps) from Python: the work runs on a worker thread without the GIL, with a cancel
// token; the calling thread waits in steps of 0.1 s, and between steps takes the GIL, runs
// Python's signal handlers (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt there) and calls
// `poll` (progress). A Python exception requests the token; the job stops at its next check
// (a map keeps its checkpoint) and the exception is raised once the worker has finished. A job
// that finished calls `poll` once more, so progress always ends on the final state.
#pragma once

#include <functional>

#include "bindings.hpp"
#include "drft/common/cancel.hpp"

namespace drft::python {

void run_cancellable(const std::function<void(const CancelToken*)>& work, const std::function<void()>& poll);

}  // namespace drft::python
