"""Ctrl-C during drft.map: SIGINT to a Python process running a slow map raises KeyboardInterrupt
within a second, the checkpoint keeps every finished case (complete lines), no map.csv or
map.json is written, and resume=True finishes the map with the files of an uninterrupted one."""

import json
import os
import textwrap

import drft
from conftest import sigint_python

CONFIG = {
    "gravity": ["earth", "bennu"],
    "projectile": {"radius_m": 0.00808, "density_kgpm3": 2500},
    "medium": "generic_li2013",
    "map": {"froude": {"min": 3.553, "max": 24.87, "count": 12}, "angle_deg": {"min": 20, "max": 70, "count": 10},
            "debug": {"delay_ms": 20}},
}

SCRIPT = textwrap.dedent("""
    import sys, time, drft
    try:
        drft.map(sys.argv[1], threads=2, out=sys.argv[2])
    except KeyboardInterrupt:
        print("KeyboardInterrupt at %.6f" % time.time(), flush=True)
        sys.exit(130)
    print("finished", flush=True)
""")


def checkpoint_rows(path):
    if not path.exists():
        return 0
    return max(0, path.read_text().count("\n") - 1)


def test_sigint_stops_the_map_keeps_the_checkpoint_and_resume_finishes(tmp_path):
    cfg = tmp_path / "map.json"
    cfg.write_text(json.dumps(CONFIG))
    out = tmp_path / "out"
    checkpoint = out / "map.checkpoint"
    code, stopped, stderr = sigint_python(SCRIPT, [cfg, out], lambda: checkpoint_rows(checkpoint) >= 40)
    assert code == 130, stderr
    assert stopped < 1.0
    kept = checkpoint_rows(checkpoint)
    assert 40 <= kept < 240
    assert checkpoint.read_text().endswith("\n")
    assert not (out / "map.csv").exists() and not (out / "map.json").exists()
    assert not [f for f in os.listdir(out) if ".tmp-" in f]

    resumed = drft.map(cfg, threads=2, out=out, resume=True)
    assert resumed.from_checkpoint == kept
    clean = drft.map(cfg, threads=2, out=tmp_path / "clean")
    assert (out / "map.csv").read_bytes() == (tmp_path / "clean/map.csv").read_bytes()
    assert (resumed.codes == clean.codes).all()
    assert not checkpoint.exists()
