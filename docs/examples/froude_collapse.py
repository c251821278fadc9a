"""The paper's claim in one figure: at the same Froude number, impacts at Earth, Moon and Bennu
gravity follow the same path in radii and end the same way; only time stretches (by sqrt(g/g*)).

    PYTHONPATH=build/python python3 docs/examples/froude_collapse.py [OUT_DIR]

Writes OUT_DIR/froude_collapse.png (default: the working directory) and prints each run.
"""

import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import drft

ROOT = Path(__file__).resolve().parents[2]
CONFIG = drft.Config.load(ROOT / "data/configs/paper_example.json").set(medium="paper_fit")
GRAVITIES = ("earth", "moon", "bennu")


def main(out_dir):
    runs = {g: drft.run(CONFIG, gravity=g) for g in GRAVITIES}
    fig, (path_ax, time_ax) = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    for g, r in runs.items():
        t = r.trajectory
        print(f"{g:6s} g = {drft.gravity(g):8.5g} m/s^2: {r.outcome:9s} max depth {r.max_depth_over_radius:.12f} R, "
              f"end t {t['t_s'][-1]:.4g} s")
        path_ax.plot(t["x_over_radius"], t["z_over_radius"], label=g, lw=2.5 if g == "earth" else 1.2)
        time_ax.plot(t["t_s"], t["z_over_radius"], label=g)
    path_ax.invert_yaxis()
    path_ax.set(xlabel="x / R", ylabel="depth of the centre z / R", title="Fr 24.87, 45 deg: one path at every g")
    time_ax.invert_yaxis()
    time_ax.set(xscale="log", xlabel="t [s]", ylabel="z / R", title="time stretches by sqrt(g_earth / g)")
    path_ax.legend()
    depths = [r.max_depth_over_radius for r in runs.values()]
    outcomes = {r.outcome for r in runs.values()}
    print(f"one outcome at every gravity: {outcomes}; max depths agree to {max(depths) - min(depths):.2e} R")
    path = Path(out_dir) / "froude_collapse.png"
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")
    assert len(outcomes) == 1 and max(depths) - min(depths) < 1e-6


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.getcwd())
