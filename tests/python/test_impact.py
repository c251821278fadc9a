"""drft.run against `drft run`: the same config and overrides give the same summary (outcome and
max depth bit for bit) and the same trajectory, and the arrays have the CSV's names and dtypes."""

import json

import numpy as np
import pytest

import drft
from conftest import cli_run_summary

EXAMPLE = "data/configs/paper_example.json"

# (config, --set list, --unset list): gravities, media, a speed launch, another integrator.
CASES = [
    (EXAMPLE, [], []),
    (EXAMPLE, ["gravity=moon"], []),
    (EXAMPLE, ["gravity=bennu", "medium=paper_fit"], []),
    (EXAMPLE, ["launch.froude=10", "launch.angle_deg=30"], []),
    (EXAMPLE, ["launch.speed_mps=3"], ["launch.froude"]),
    ("data/configs/paper_method_rk4.json", [], []),
    ("data/configs/lunar_grazing.json", [], []),
]


def parse_set(assignment):
    key, _, text = assignment.partition("=")
    try:
        return key, json.loads(text)
    except ValueError:
        return key, text


def comparable(summary):
    """The summary without what differs between any two runs (wall time, build metadata)."""
    s = json.loads(json.dumps(summary))
    s.pop("metadata", None)
    s["solver_stats"].pop("wall_seconds", None)
    return s


@pytest.mark.parametrize("config,sets,unsets", CASES)
def test_run_equals_cli_bit_for_bit(src, tmp_path, monkeypatch, config, sets, unsets):
    monkeypatch.chdir(src)
    cli, csv = cli_run_summary(config, tmp_path / "cli", sets, unsets, cwd=src)
    r = drft.run(config, set=dict(parse_set(s) for s in sets), unset=unsets)
    assert r.outcome == cli["outcome"]
    assert r.max_depth_over_radius == cli["max_depth_over_radius"]  # exact, not approximate
    assert comparable(r.summary) == comparable(cli)
    # trajectory.csv prints %.10g: the arrays printed the same way give the same text.
    rows = csv.strip().split("\n")
    assert rows[0].split(",") == list(r.trajectory)
    cols = [r.trajectory[c] for c in rows[0].split(",")]
    ours = [",".join("%.10g" % c[i] for c in cols) for i in range(len(cols[0]))]
    assert ours == rows[1:]


def test_keyword_and_set_overrides_agree(src, monkeypatch):
    monkeypatch.chdir(src)
    a = drft.run(EXAMPLE, **{"launch.froude": 10, "gravity": "moon"})
    b = drft.run(EXAMPLE, set={"launch.froude": 10, "gravity": "moon"})
    c = drft.run(drft.Config.load(EXAMPLE).set("launch.froude", 10).set(gravity="moon"))
    assert a.max_depth_over_radius == b.max_depth_over_radius == c.max_depth_over_radius
    assert a.summary["inputs"]["gravity_mps2"] == drft.gravity("moon")


def test_dict_config_equals_file(src, monkeypatch):
    monkeypatch.chdir(src)
    cfg = json.loads((src / EXAMPLE).read_text())
    cfg["medium"] = "data/media/generic_li2013.json"  # relative to the working directory for a dict
    assert drft.run(cfg).max_depth_over_radius == drft.run(EXAMPLE).max_depth_over_radius


def test_trajectory_arrays(src, monkeypatch):
    monkeypatch.chdir(src)
    r = drft.run(EXAMPLE)
    names = "t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude"
    assert list(r.trajectory) == names.split(",")
    n = len(r.trajectory["t_s"])
    assert n > 10
    for name, a in r.trajectory.items():
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (n,), name
    assert np.all(np.diff(r.trajectory["t_s"]) > 0)
    # z is the depth of the centre (positive down); the deepest centre is at max depth - 1 R of the lowest point.
    assert r.trajectory["z_over_radius"].max() <= r.max_depth_over_radius - 1 + 1e-9
    off = drft.run(EXAMPLE, **{"output.trajectory": False})
    assert off.trajectory["t_s"].shape == (0,)
    assert off.max_depth_over_radius == r.max_depth_over_radius


def test_result_fields(src, monkeypatch):
    monkeypatch.chdir(src)
    r = drft.run(EXAMPLE, medium="paper_fit")
    assert r.outcome == "ricochet"
    assert [e["name"] for e in r.events][0] == "launch"
    assert r.stats["rhs_evaluations"] > 0
    assert "Result(ricochet" in repr(r)
    help_text = drft.run.__doc__
    for word in ("launch.angle_deg", "[deg", "ConfigError", "RuntimeFailure", "GIL"):
        assert word in help_text


def test_to_pandas(src, monkeypatch):
    pandas = pytest.importorskip("pandas")
    monkeypatch.chdir(src)
    df = drft.run(EXAMPLE).to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns)[0] == "t_s"


def test_units_and_medium(src, tmp_path):
    assert drft.gravity("earth") == pytest.approx(9.81, rel=1e-3)
    assert drft.gravity(3.7) == 3.7
    assert drft.speed_from_froude(drft.froude(7.0, "earth", 0.00808), "earth", 0.00808) == pytest.approx(7.0)
    assert drft.time_scale(9.81, 1.0) == pytest.approx(1 / 9.81 ** 0.5)
    m = drft.Medium.load(src / "data/media/paper_fit.json")
    assert m.lambda_ > 0 and m.bulk_density_kgpm3 > 0 and m.zeta0_kgpm3 > 0
    m.save(tmp_path / "m.json")
    again = drft.Medium.load(tmp_path / "m.json")
    assert again.to_dict() == m.to_dict()
    assert drft.Medium.from_dict(m.to_dict()).zeta0_kgpm3 == m.zeta0_kgpm3


def test_speed_dependent_lambda_medium(src, tmp_path):
    """The shipped lambda(u) medium: its exponent and reference survive a save/load round trip, and
    drft.run with it equals the CLI bit for bit."""
    m = drft.Medium.load(src / "data/media/dem2d_paper_lambda_speed.json")
    assert 0 < m.lambda_exponent <= 1 and m.lambda_reference_froude > 0
    m.save(tmp_path / "m.json")
    again = drft.Medium.load(tmp_path / "m.json")
    assert (again.lambda_exponent, again.lambda_reference_froude) == (m.lambda_exponent, m.lambda_reference_froude)
    assert drft.Medium.load(src / "data/media/paper_fit.json").lambda_exponent == 0.0
    medium = str(src / "data/media/dem2d_paper_lambda_speed.json")
    r = drft.run(src / "data/configs/paper_example.json", medium=medium)
    cli, _ = cli_run_summary(src / "data/configs/paper_example.json", tmp_path / "cli", sets=[f"medium={medium}"])
    assert r.outcome == cli["outcome"] and r.max_depth_over_radius == cli["max_depth_over_radius"]
