"""drft.map against `drft map`: the same config gives the same map.csv byte for byte (outcome and
max depth of every cell) and the same map.json statistics; the arrays have the documented
shapes, dtypes and axis order (gravity, angle, Fr)."""

import csv
import io
import json

import signal
import subprocess
import time

import numpy as np
import pytest

import drft
from conftest import DRFT_BINARY, run_cli

SMALL = {
    "gravity": ["earth", "moon", "bennu"],
    "projectile": {"radius_m": 0.00808, "density_kgpm3": 2500},
    "medium": "generic_li2013",
    "map": {"froude": {"min": 3.553, "max": 24.87, "count": 7}, "angle_deg": {"min": 20, "max": 70, "count": 5}},
}


def write(path, config):
    path.write_text(json.dumps(config, indent=2))
    return path


def without_timings(j):
    j = json.loads(json.dumps(j))
    for key in ("metadata", "timing", "timings", "run"):
        j.pop(key, None)
    return j


@pytest.fixture
def small(tmp_path):
    return write(tmp_path / "map.json", SMALL)


def test_map_equals_cli_bit_for_bit(small, tmp_path):
    run_cli("map", small, "-o", tmp_path / "cli", "--threads", "2", "-q", "--no-pictures", "--no-html")
    m = drft.map(small, threads=2, out=tmp_path / "py")
    assert (tmp_path / "py/map.csv").read_bytes() == (tmp_path / "cli/map.csv").read_bytes()
    assert not (tmp_path / "py/map.checkpoint").exists()
    cli_json = json.loads((tmp_path / "cli/map.json").read_text())
    assert without_timings(m.summary)["gravities"] == without_timings(cli_json)["gravities"]
    assert m.summary["config"] == cli_json["config"]
    # Every cell of map.csv: its outcome and max depth at the array position of its gravity, angle, Fr.
    rows = list(csv.DictReader(io.StringIO((tmp_path / "cli/map.csv").read_text())))
    assert len(rows) == m.codes.size
    g_index = {g: k for k, g in enumerate(m.gravities_mps2)}
    for row in rows:
        g = g_index[float(row["gravity_mps2"])]
        a = int(np.argmin(abs(m.angle_deg - float(row["angle_deg"]))))
        f = int(np.argmin(abs(m.froude - float(row["froude"]))))
        assert drft._map.CODE_NAMES[m.codes[g, a, f]] == row["outcome"]
        assert "%.8g" % m.max_depth_over_radius[g, a, f] == row["max_depth_over_radius"]  # map.csv's format


def test_map_equals_the_cli_checkpoint_to_the_last_bit(small, tmp_path):
    """The CLI's checkpoint keeps every finished case at full precision (%.17g): a CLI map stopped
    half-way by SIGINT gives exact references for the cases it finished."""
    out = tmp_path / "cli"
    p = subprocess.Popen([DRFT_BINARY, "map", str(small), "-o", str(out), "--threads", "2", "-q",
                          "--set", "map.debug.delay_ms=10"], stderr=subprocess.PIPE)
    checkpoint = out / "map.checkpoint"
    deadline = time.time() + 120
    while time.time() < deadline and p.poll() is None and (
            not checkpoint.exists() or checkpoint.read_text().count("\n") < 30):
        time.sleep(0.02)
    p.send_signal(signal.SIGINT)
    p.communicate(timeout=60)
    lines = checkpoint.read_text().splitlines()[1:]
    assert len(lines) >= 29
    m = drft.map(small, threads=2)
    depth, codes = m.max_depth_over_radius.reshape(-1), m.codes.reshape(-1)
    for line in lines:
        cell, outcome, status, steps, max_depth = line.split()[:5]
        assert depth[int(cell)] == float(max_depth)  # exact
        assert drft._map.CODE_NAMES[codes[int(cell)]] == ("ricochet", "roll_out", "full_stop", "unresolved")[int(outcome)]


def test_map_without_files_equals_map_with_files(small, tmp_path):
    a = drft.map(small, threads=1)
    b = drft.map(small, threads=2, out=tmp_path / "py")
    assert np.array_equal(a.codes, b.codes)
    assert np.array_equal(a.max_depth_over_radius, b.max_depth_over_radius)
    assert a.agreement == b.agreement


def test_shapes_dtypes_and_axis_order(small):
    m = drft.map(small, threads=2, **{"map.froude.count": 6, "map.angle_deg.count": 4})
    assert m.codes.shape == (3, 4, 6) and m.codes.dtype == np.uint8
    assert m.max_depth_over_radius.shape == (3, 4, 6) and m.max_depth_over_radius.dtype == np.float64
    assert m.end_time_scaled.shape == (3, 4, 6)
    assert m.gravity_labels == ["earth", "moon", "bennu"]
    assert m.gravities_mps2.tolist() == [drft.gravity(g) for g in ("earth", "moon", "bennu")]
    assert m.angle_deg.tolist() == pytest.approx(np.linspace(20, 70, 4).tolist())
    assert m.froude.tolist() == pytest.approx(np.linspace(3.553, 24.87, 6).tolist())
    assert m.axis_keys == []
    # The map is Froude-exact: every gravity panel is the same, and the cell at (angle, Fr) is drft.run's.
    assert m.agreement == 1.0 and np.array_equal(m.codes[0], m.codes[2])
    cell = drft.run({k: v for k, v in SMALL.items() if k != "map"} | {"gravity": "moon", "launch": {
        "froude": float(m.froude[4]), "angle_deg": float(m.angle_deg[1])}}, **{"output.trajectory": False})
    assert drft._map.CODE_NAMES[m.codes[1, 1, 4]] == cell.outcome
    assert m.max_depth_over_radius[1, 1, 4] == cell.max_depth_over_radius
    for label, fractions in m.fractions.items():
        assert sum(fractions.values()) == pytest.approx(1.0)


def test_generic_axes_map(src, tmp_path, monkeypatch):
    monkeypatch.chdir(src)
    m = drft.map("data/configs/lambda_map.json", threads=2,
                 **{"map.axes": [{"key": "launch.froude", "min": 5, "max": 20, "count": 3},
                                 {"key": "medium.lambda", "min": 0.5, "max": 1.5, "count": 2}]})
    assert m.axis_keys == ["launch.froude", "medium.lambda"]
    assert m.codes.shape[1:] == (2, 3)


def test_progress_callback_and_plot(small, tmp_path):
    seen = []
    m = drft.map(small, threads=1, progress=lambda done, total: seen.append((done, total)),
                 **{"map.debug.delay_ms": 5})
    assert seen and all(0 <= d <= t for d, t in seen)
    import matplotlib
    matplotlib.use("Agg")
    fig = m.plot()
    assert len(fig.axes) == 3
    fig.savefig(tmp_path / "map.png")
    assert (tmp_path / "map.png").stat().st_size > 1000
