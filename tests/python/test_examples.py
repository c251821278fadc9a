"""The examples of docs/examples run (each in its own interpreter, figures into a temporary
directory) and write their figures; each is meant to run in under a minute (docs/python.md)."""

import subprocess
import sys
import time

import pytest

from conftest import SOURCE_DIR

EXAMPLES = sorted((SOURCE_DIR / "docs/examples").glob("*.py"))
FIGURES = {"froude_collapse.py": ["froude_collapse.png"], "map_sweep.py": ["map.png", "lambda_sweep.png"],
           "dem_vs_drft.py": ["dem_vs_drft.png"]}


def test_every_example_is_listed():
    assert sorted(p.name for p in EXAMPLES) == sorted(FIGURES)


@pytest.mark.parametrize("example", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_example_runs_and_writes_its_figures(example, tmp_path):
    start = time.time()
    p = subprocess.run([sys.executable, str(example), str(tmp_path)], capture_output=True, text=True, timeout=300)
    took = time.time() - start
    assert p.returncode == 0, p.stderr
    for name in FIGURES[example.name]:
        assert (tmp_path / name).stat().st_size > 5000, name
    print(f"{example.name}: {took:.1f} s")
