"""The same impact in grains (2D DEM) and in the continuum (DRFT with the medium calibrated from
that DEM material, data/media/dem2d_sphere.json): outcome, depth and path side by side.

    PYTHONPATH=build/python python3 docs/examples/dem_vs_drft.py [OUT_DIR]

The bed is the calibration's material (soft Hertz contacts, sphere masses, d = 2.41 mm) but small:
1500 grains, 12 R wide and about 10 R deep, settled here in seconds (docs/validation.md compares on
the calibration's own bed). The DRFT projectile takes the DEM projectile's mass in the medium's
convention. Writes OUT_DIR/dem_vs_drft.png (default: the working directory).
"""

import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import drft

ROOT = Path(__file__).resolve().parents[2]
CONFIGS = ROOT / "data/configs"
LAUNCH = {"launch.froude": 5, "launch.angle_deg": 45}


def main(out_dir):
    out = Path(out_dir)
    bed = drft.dem.bed(CONFIGS / "dem_bed_paper_sphere.json", out=out / "dem_bed",
                       **{"grains.count": 1500, "box.width_m": 0.1, "settle.max_time_s": 1.0, "output.frames": "none"})
    print(f"bed: {bed.summary['bed']['grains']} grains, {bed.summary['bed']['depth_m'] * 1e3:.1f} mm deep")
    dem = drft.dem.impact(CONFIGS / "dem_impact_paper.json", out=out / "dem_impact", bed=bed.bed_path, **LAUNCH)
    given = dem.summary["inputs"]
    continuum = drft.run(CONFIGS / "paper_example.json", medium=str(ROOT / "data/media/dem2d_sphere.json"),
                         unset=["projectile.density_kgpm3"], **LAUNCH,
                         **{"projectile.radius_m": given["radius_m"],
                            "projectile.mass_per_length_kgpm": given["mass_per_length_kgpm"],
                            "projectile.mass_convention": given["mass_convention"],
                            "projectile.inertia_factor": dem.summary["config"]["projectile"]["inertia_factor"]})
    print(f"DEM : {dem.outcome:9s} max depth {dem.max_depth_over_radius:.2f} R ({dem.summary['reason']})")
    print(f"DRFT: {continuum.outcome:9s} max depth {continuum.max_depth_over_radius:.2f} R")
    fig, ax = plt.subplots(figsize=(6, 3.5), constrained_layout=True)
    t = dem.table
    ax.plot(t["x_over_radius"] - t["x_over_radius"][0], t["z_over_radius"], label="DEM (grains)")
    ax.plot(continuum.trajectory["x_over_radius"], continuum.trajectory["z_over_radius"], label="DRFT (continuum)")
    ax.invert_yaxis()
    ax.set(xlabel="x / R from the launch", ylabel="depth of the centre z / R", title="Fr 5, 45 deg, Earth")
    ax.legend()
    fig.savefig(out / "dem_vs_drft.png", dpi=120)
    print(f"wrote {out / 'dem_vs_drft.png'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.getcwd())
