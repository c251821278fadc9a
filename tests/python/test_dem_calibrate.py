"""drft.dem and drft.calibrate against the CLI: the same config gives the same summary (DEM runs are
deterministic) and the same medium file; Ctrl-C of a DEM run leaves no summary."""

import json
import textwrap
import time

import pytest

import drft
from conftest import run_cli, sigint_python

SMALL_BED = {"grains.count": 250, "box.width_m": 0.07, "settle.max_time_s": 0.5, "output.frames": "none"}


def comparable(summary):
    s = json.loads(json.dumps(summary))
    s.pop("metadata", None)
    for key in ("stats", "settle"):
        if isinstance(s.get(key), dict):
            s[key].pop("wall_seconds", None)
    s.pop("wall_seconds", None)
    return s


def cli_sets(overrides):
    args = []
    for k, v in overrides.items():
        args += ["--set", f"{k}={v if isinstance(v, str) else json.dumps(v)}"]
    return args


def test_dem_bed_and_impact_equal_the_cli(src, tmp_path, monkeypatch):
    monkeypatch.chdir(src)
    run_cli("dem", "bed", "data/configs/dem_bed.json", "-o", tmp_path / "cli_bed", "-q", *cli_sets(SMALL_BED))
    bed = drft.dem.bed("data/configs/dem_bed.json", out=tmp_path / "py_bed", **SMALL_BED)
    assert (tmp_path / "py_bed/bed.bed").read_bytes() == (tmp_path / "cli_bed/bed.bed").read_bytes()
    cli_bed = json.loads((tmp_path / "cli_bed/summary.json").read_text())
    assert comparable(bed.summary)["bed"]["packing_fraction"] == comparable(cli_bed)["bed"]["packing_fraction"]

    launch = {"bed": bed.bed_path, "output.frames": "none", "outcome.t_max_scaled": 8, "launch.froude": 6,
              "projectile.radius_m": 0.004}
    run_cli("dem", "impact", "data/configs/dem_impact.json", "-o", tmp_path / "cli_imp", "-q", *cli_sets(launch))
    r = drft.dem.impact("data/configs/dem_impact.json", out=tmp_path / "py_imp", **launch)
    cli = json.loads((tmp_path / "cli_imp/summary.json").read_text())
    assert r.outcome == cli["outcome"] and r.max_depth_over_radius == cli["max_depth_over_radius"]
    assert (tmp_path / "py_imp/trajectory.csv").read_bytes() == (tmp_path / "cli_imp/trajectory.csv").read_bytes()
    assert list(r.table)[:3] == ["t_s", "x_m", "z_m"] and r.table["t_s"].ndim == 1


def test_dem_config_error_names_the_path(src, monkeypatch, tmp_path):
    monkeypatch.chdir(src)
    with pytest.raises(drft.ConfigError) as info:
        drft.dem.bed("data/configs/dem_bed.json", out=tmp_path, **{"grains.count": 0})
    assert info.value.path == "grains.count"


def test_calibrate_equals_the_cli(src, tmp_path, monkeypatch):
    monkeypatch.chdir(src)
    cfg = "data/configs/calibrate_quick.json"
    run_cli("calibrate", cfg, "--work", tmp_path / "cli", "-o", tmp_path / "cli/m.json", "-q", "-j", "2")
    cal = drft.calibrate(cfg, work=tmp_path / "py", medium_out=tmp_path / "py/m.json", threads=2)
    ours = json.loads((tmp_path / "py/m.json").read_text())
    theirs = json.loads((tmp_path / "cli/m.json").read_text())
    for m in (ours, theirs):
        m["provenance"].pop("metadata", None)
        m["provenance"].pop("wall_seconds", None)
    assert ours == theirs
    assert cal.medium.zeta0_kgpm3 > 0 and cal.calibration["runs"]
    assert (tmp_path / "py/force_depth.png").stat().st_size > 1000


SCRIPT = textwrap.dedent("""
    import sys, time, drft
    try:
        drft.dem.intrude(sys.argv[1], out=sys.argv[2], **{"bed": sys.argv[3], "plate.speed_mps": 0.01,
                                                          "plate.travel_m": 0.03})
    except KeyboardInterrupt:
        print("KeyboardInterrupt at %.6f" % time.time(), flush=True)
        sys.exit(130)
""")


def test_sigint_stops_a_dem_run_without_a_summary(src, tmp_path):
    out = tmp_path / "out"
    started = []

    def ready():  # the output directory appears just before the run starts; then let it run a little
        if out.exists() and not started:
            started.append(time.time())
        return bool(started) and time.time() - started[0] > 0.5

    code, stopped, stderr = sigint_python(SCRIPT, [src / "data/configs/dem_intrude.json", out,
                                                   src / "data/beds/dem_small.bed"], ready)
    assert code == 130, stderr
    assert stopped < 1.0
    assert not (out / "summary.json").exists() and not (out / "force_log.csv").exists()
