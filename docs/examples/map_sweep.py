"""A behaviour map, and a sweep of the medium's inertial coefficient lambda as a grid of small
maps (one per lambda and gravity), drawn in map.png's colours.

    PYTHONPATH=build/python python3 docs/examples/map_sweep.py [OUT_DIR]

Writes OUT_DIR/map.png and OUT_DIR/lambda_sweep.png (default: the working directory).
"""

import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import drft

ROOT = Path(__file__).resolve().parents[2]
MAP = drft.Config.load(ROOT / "data/configs/paper_map.json").set(**{"map.froude.count": 21, "map.angle_deg.count": 15})
LAMBDAS = (0.5, 1.0, 2.0)


def main(out_dir):
    out = Path(out_dir)
    m = drft.map(MAP)
    print(m, {g: {k: round(v, 3) for k, v in f.items() if v} for g, f in m.fractions.items()})
    m.plot().savefig(out / "map.png", dpi=110)

    medium = drft.Medium.load(ROOT / "data/media/paper_fit.json").to_dict()
    small = MAP.set(**{"map.froude.count": 13, "map.angle_deg.count": 9, "gravity": ["earth", "moon"]})
    fig, axes = plt.subplots(len(LAMBDAS), 2, figsize=(8, 2.6 * len(LAMBDAS)), constrained_layout=True,
                             sharex=True, sharey=True)
    for row, lam in zip(axes, LAMBDAS):
        sweep = drft.map(small, medium=dict(medium, **{"lambda": lam}))
        sweep.plot(ax=row, title=False)
        row[0].set_title(f"lambda = {lam:g}, earth", fontsize=9)
        row[1].set_title(f"lambda = {lam:g}, moon", fontsize=9)
        f = sweep.fractions["earth"]
        print(f"lambda {lam:g}: ricochet {f['ricochet']:.3f}, roll_out {f['roll_out']:.3f}, "
              f"full_stop {f['full_stop']:.3f}; agreement across gravities {100 * sweep.agreement:.1f} %")
    fig.savefig(out / "lambda_sweep.png", dpi=110)
    print(f"wrote {out / 'map.png'} and {out / 'lambda_sweep.png'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.getcwd())
