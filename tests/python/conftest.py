"""Shared fixtures of the Python tests: the source tree, the CLI binary (the independent reference
the module is compared with) and a runner for it. ctest sets DRFT_SOURCE_DIR, DRFT_BINARY and
PYTHONPATH (tests/python/tests.cmake)."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("DRFT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DRFT_BINARY = os.environ.get("DRFT_BINARY", str(SOURCE_DIR / "build" / "drft"))


@pytest.fixture
def src():
    return SOURCE_DIR


def run_cli(*args, cwd=None, check=True):
    """Run the drft binary; returns the CompletedProcess (text)."""
    p = subprocess.run([DRFT_BINARY, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"drft {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p


def cli_run_summary(config, out_dir, sets=(), unsets=(), cwd=None):
    """`drft run CONFIG -o OUT --set ... -q`; returns (summary dict, trajectory.csv text)."""
    args = ["run", config, "-o", out_dir, "-q"]
    for u in unsets:
        args += ["--unset", u]
    for s in sets:
        args += ["--set", s]
    run_cli(*args, cwd=cwd)
    out = Path(out_dir)
    return json.loads((out / "summary.json").read_text()), (out / "trajectory.csv").read_text()


def sigint_python(script, args, ready, timeout_s=120):
    """Run `python3 -c script *args`, send SIGINT once ready() is true; the script prints
    "KeyboardInterrupt at <time.time()>" when it catches it. Returns (exit status, seconds from the
    signal to that line or None, stderr)."""
    p = subprocess.Popen([sys.executable, "-c", script, *map(str, args)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    deadline = time.time() + timeout_s
    while not ready() and time.time() < deadline and p.poll() is None:
        time.sleep(0.02)
    if p.poll() is not None:
        stdout, stderr = p.communicate()
        raise AssertionError(f"finished before the signal (exit {p.returncode}): {stdout}\n{stderr}")
    sent = time.time()
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    mark = "KeyboardInterrupt at "
    stopped = float(stdout.split(mark)[1]) - sent if mark in stdout else None
    return p.returncode, stopped, stderr
