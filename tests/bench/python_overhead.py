"""Per-call overhead of drft.run beyond the C++ work (docs/benchmarks.md, "Python module").

    PYTHONPATH=build/python python3 tests/bench/python_overhead.py [CALLS]

For the paper's example with the trajectory off, each call is timed in thread CPU time (robust on a
shared machine) around drft.run(Config), and the binding reports the thread CPU time of its C++ work
inside the same call (reading the parsed config with its medium file, solving:
ImpactRun.work_cpu_seconds). The overhead of a call is the difference, measured call by call; the
script prints its median and quartiles, for the public call drft.run and for the compiled call
_drft.run_impact alone, and the C++ work itself. build/bench/bench_python_call (Google Benchmark) times
the same C++ work outside Python (BM_RunFromConfig) and the solve alone (BM_SolveOnly).
"""

import statistics
import sys
import time
from pathlib import Path

import drft
from drft import _drft

ROOT = Path(__file__).resolve().parents[2]


def overheads(call, calls):
    """Per-call (total thread CPU time - C++ work) and the C++ work [s]."""
    over, work = [], []
    for _ in range(calls):
        t0 = time.thread_time()
        run = call()
        total = time.thread_time() - t0
        over.append(total - run.work_cpu_seconds)
        work.append(run.work_cpu_seconds)
    return over, work


def quartiles(values):
    q = statistics.quantiles(values, n=4)
    return q[1] * 1e6, q[0] * 1e6, q[2] * 1e6


def main(calls):
    cfg = drft.Config.load(ROOT / "data/configs/paper_example.json").set(**{"output.trajectory": False})
    doc = cfg._doc
    overheads(lambda: drft.run(cfg)._run, 50)  # warm-up
    public, work = overheads(lambda: drft.run(cfg)._run, calls)
    binding, _ = overheads(lambda: _drft.run_impact(doc, [], []), calls)
    print(f"C++ work per call (config + solve): median {quartiles(work)[0]:.1f} us")
    print("overhead per call [us]: median (quartiles)")
    print("  drft.run(Config)      %.2f (%.2f .. %.2f)" % quartiles(public))
    print("  _drft.run_impact      %.2f (%.2f .. %.2f)" % quartiles(binding))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5000)
