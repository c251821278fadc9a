"""drft.dem.map against `drft dem map` on the tiny 2 x 2 map of tests/data/dem_map (2 gravities x 2
positions, 16 cases): the same map.csv byte for byte (DEM runs are deterministic), the same map.json
up to times, array shapes and axis order read back from map.csv, cell codes recomputed from the
positions, progress, a bad config, and Ctrl-C with resume=True."""

import json
import shutil
import textwrap
import time

import numpy as np
import pytest

import drft
from conftest import SOURCE_DIR, run_cli, sigint_python

NAMES = ("ricochet", "roll_out", "full_stop", "unresolved", "failed", "mixed")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """The tiny map config copied with its bed config into a scratch directory."""
    d = tmp_path_factory.mktemp("dem_map")
    for name in ("tiny_map.json", "tiny_bed.json"):
        shutil.copy(SOURCE_DIR / "tests/data/dem_map" / name, d / name)
    return d


@pytest.fixture(scope="module")
def both(tiny):
    """The same map by the CLI and by drft.dem.map (progress recorded)."""
    run_cli("dem", "map", tiny / "tiny_map.json", "-o", tiny / "cli", "--threads", "2", "-q", "--no-html")
    seen = []
    result = drft.dem.map(tiny / "tiny_map.json", out=tiny / "py", threads=2,
                          progress=lambda phase, done, total: seen.append((phase, done, total)))
    return result, seen


def without_times(summary, out_dir):
    """map.json without what differs between two equal runs: times, the metadata, the output directory."""
    s = json.loads(json.dumps(summary).replace(str(out_dir), "OUT"))
    for key in ("metadata", "cost", "timings"):  # cost: CPU and wall time per case
        s.pop(key, None)
    return s


def test_the_files_equal_the_cli(both, tiny):
    result, _ = both
    assert (tiny / "py/map.csv").read_bytes() == (tiny / "cli/map.csv").read_bytes()
    assert without_times(result.summary, tiny / "py") == \
        without_times(json.loads((tiny / "cli/map.json").read_text()), tiny / "cli")
    for picture in ("map.png", "map.svg", "collapse.png"):
        assert (tiny / "py" / picture).stat().st_size > 1000
    case = "cases/moon/a60.00_fr12.000_p1/trajectory.csv"
    assert (tiny / "py" / case).read_bytes() == (tiny / "cli" / case).read_bytes()
    assert not list((tiny / "py").glob("map.checkpoint.rank*"))


def test_arrays_follow_map_csv(both):
    """Axis order (gravity, angle, Fr, position) checked against map.csv's rows, read independently."""
    r, _ = both
    assert r.case_codes.shape == (2, 2, 2, 2) and r.case_codes.dtype == np.uint8
    assert r.codes.shape == (2, 2, 2) and r.max_depth_over_radius.dtype == np.float64
    t = r.table
    assert len(t["outcome"]) == 16
    assert t["exit_froude"].dtype == np.float64 and t["outcome"].dtype.kind == "U"
    ricochets = t["outcome"] == "ricochet"
    assert np.all(np.isnan(t["exit_froude"][~ricochets])) and np.all(t["exit_froude"][ricochets] > 0)
    k = 0
    for g in range(2):
        for a in range(2):
            for f in range(2):
                for p in range(2):
                    assert t["gravity_mps2"][k] == pytest.approx(r.gravities_mps2[g], rel=1e-9)
                    assert t["angle_deg"][k] == pytest.approx(r.angle_deg[a], rel=1e-9)
                    assert t["froude"][k] == pytest.approx(r.froude[f], rel=1e-9)
                    assert t["position"][k] == p
                    assert t["outcome"][k] == NAMES[r.case_codes[g, a, f, p]] or t["status"][k] != "ok"
                    assert t["max_depth_over_radius"][k] == pytest.approx(r.max_depth_over_radius[g, a, f, p],
                                                                          rel=1e-7, nan_ok=True)  # %.8g
                    k += 1
    # Froude-scaled speeds: v = Fr sqrt(g R) at every gravity.
    assert r.speed_mps[1, 0] / r.speed_mps[0, 0] == pytest.approx(np.sqrt(r.gravities_mps2[1] / r.gravities_mps2[0]))


def test_cell_codes_combine_the_positions(both):
    r, _ = both
    for g, a, f in np.ndindex(r.codes.shape):
        p0, p1 = r.case_codes[g, a, f]
        if p0 == p1:
            expected = p0
        elif 4 in (p0, p1):
            expected = 4
        elif 3 in (p0, p1):
            expected = 3
        else:
            expected = 5
        assert r.codes[g, a, f] == expected
    assert r.gravity_labels == ["earth", "moon"]
    fractions = r.fractions["earth"]
    assert sum(fractions.values()) == pytest.approx(1.0)
    assert fractions["mixed"] == pytest.approx(np.mean(r.codes[0] == 5))
    assert 0.0 <= r.agreement <= 1.0


def test_progress_reaches_every_case(both):
    _, seen = both
    cases = [s for s in seen if s[0] == "cases"]
    assert cases and cases[-1][1] == cases[-1][2] == 16
    assert any(s[0] != "cases" for s in seen)  # the beds were built (settle or relax phases)


def test_plot_draws_one_panel_per_gravity(both):
    fig = both[0].plot()
    assert len(fig.axes) == 2


def test_a_bad_config_names_its_path(tiny):
    with pytest.raises(drft.ConfigError) as info:
        drft.dem.map(tiny / "tiny_map.json", out=tiny / "bad", **{"map.positions.count": 0})
    assert info.value.path.startswith("map.positions")
    with pytest.raises(drft.ConfigError) as info:
        drft.dem.map(tiny / "tiny_map.json", out=tiny / "bad", **{"map.position": 3})
    assert "did you mean" in str(info.value)


SCRIPT = textwrap.dedent("""
    import sys, time, drft
    try:
        drft.dem.map(sys.argv[1], out=sys.argv[2], threads=2, **{"map.debug.delay_ms": 300})
    except KeyboardInterrupt:
        print("KeyboardInterrupt at %.6f" % time.time(), flush=True)
        sys.exit(130)
""")


def checkpoint_rows(path):
    return max(0, len(path.read_text().splitlines()) - 1) if path.exists() else 0


def test_ctrl_c_keeps_the_checkpoint_and_resume_finishes_the_map(both, tiny):
    out = tiny / "interrupted"
    checkpoint = out / "map.checkpoint"
    code, stopped, stderr = sigint_python(SCRIPT, [tiny / "tiny_map.json", out],
                                          lambda: checkpoint_rows(checkpoint) >= 4)
    assert code == 130, stderr
    assert stopped is not None and stopped < 1.0
    kept = checkpoint_rows(checkpoint)
    assert 4 <= kept < 16 and not (out / "map.csv").exists()
    r = drft.dem.map(tiny / "tiny_map.json", out=out, threads=2, resume=True, pictures=False)
    assert r.from_checkpoint >= kept
    assert (out / "map.csv").read_bytes() == (tiny / "cli/map.csv").read_bytes()


def test_progress_true_writes_a_python_line(monkeypatch):
    """progress=True draws with Python's sys.stderr (what a notebook shows), not the process's stderr."""
    import io

    from drft._progress import ProgressLine, progress_callback

    stream = io.StringIO()
    monkeypatch.setattr("sys.stderr", stream)
    callback, line = progress_callback(True, "dem map cases")
    assert callback is line
    line.every_s = 0.0
    line("relax", 1.5, 70.0)
    line("cases", 0, 4)
    line("cases", 2, 4)
    line("cases", 4, 4)
    line.finish()
    text = stream.getvalue()
    assert "relax  sim time 1.5 s (limit 70 s)" in text
    assert "dem map cases  2/4 (50.0%)  ETA" in text and "dem map cases  4/4 (100.0%)" in text
    assert text.count("\n") == 2 and text.endswith("\n")  # one line per phase
    assert progress_callback(None, "x") == (None, None)
    # The line is ended when the job returns and when it raises.
    from drft._progress import progress_reporting
    failed = io.StringIO()
    monkeypatch.setattr("sys.stderr", failed)
    with pytest.raises(KeyboardInterrupt):
        with progress_reporting(True, "map") as report:
            report(10, 40)
            raise KeyboardInterrupt
    assert failed.getvalue().startswith("\rmap  10/40 (25.0%)") and failed.getvalue().endswith("\n")
    f = lambda *a: None  # noqa: E731
    assert progress_callback(f, "x") == (f, None)
