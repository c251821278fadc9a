"""The 2D DEM from Python: drft.dem.bed, drft.dem.impact, drft.dem.intrude, drft.dem.map.

Each takes the config of the matching `drft dem` command (a dict, a JSON path or a drft.Config;
docs/dem.md lists the keys, SI units, angles in degrees) and the same overrides as drft.run, runs
it in the library without the GIL (Ctrl-C raises KeyboardInterrupt within a second; no summary is
written), writes the command's files into `out` (a new temporary directory when None) and returns
a DemResult. Keep runs small in a notebook: a few thousand grains run for seconds to minutes.
drft.dem.map runs a `drft dem map` campaign in the same way and returns a DemMapResult.
"""

import json
import os
import tempfile

import numpy as np

from . import _drft
from ._config import as_doc, override_lists
from ._map import plot_codes
from ._progress import progress_reporting


class DemResult:
    """A finished DEM job.

    summary   summary.json's content (dict)
    out       the directory of its files (bed file, trajectory.csv, force_log.csv, frames/)
    table     the job's CSV as numpy arrays by column name: trajectory.csv (impact: t_s, x_m, z_m, ...,
              z_over_radius, froude) or force_log.csv (intrude: t_s, depth_m, fx_npm, fz_npm, ...); None for bed
    bed_path  the bed file written (bed), else None
    outcome, max_depth_over_radius   (impact) as in summary.json
    """

    def __init__(self, summary, out, table_name=None):
        self.summary = summary
        self.out = out
        self.table = _read_csv(os.path.join(out, table_name)) if table_name else None
        self.bed_path = summary.get("bed", {}).get("file")
        self.outcome = summary.get("outcome")
        self.max_depth_over_radius = summary.get("max_depth_over_radius")

    def __repr__(self):
        what = self.outcome or self.summary.get("command", "dem")
        return f"DemResult({what}, {self.out})"


def _out_dir(out, kind):
    return os.fspath(out) if out else tempfile.mkdtemp(prefix=f"drft_dem_{kind}_")


def _job(native, kind, table, config, out, progress, set, unset, overrides):
    sets, unsets = override_lists(overrides, set, unset)
    out = _out_dir(out, kind)
    with progress_reporting(progress, f"dem {kind}") as callback:
        summary = json.loads(native(as_doc(config), sets, unsets, out, callback))
    return DemResult(summary, out, table)


def bed(config, out=None, progress=None, set=None, unset=(), **overrides):
    """Deposit (or import) and settle a bed, as `drft dem bed`: writes the bed file and summary.json.

    progress   True: a progress line on sys.stderr; a callable progress(phase, done_s, total_s) ("settle", "relax"; simulated time) about every
               0.1 s on the calling thread. Returns a DemResult (bed_path: the bed file for dem.impact).
    """
    return _job(_drft.dem_bed, "bed", None, config, out, progress, set, unset, overrides)


def impact(config, out=None, progress=None, set=None, unset=(), **overrides):
    """Launch the projectile into a bed, as `drft dem impact`: trajectory.csv and summary.json.

    The config's `bed` names a bed file (e.g. DemResult.bed_path of dem.bed: set={"bed": r.bed_path}).
    Returns a DemResult with outcome, max_depth_over_radius and the trajectory as `table`.
    Raises RuntimeFailure when the run's clock stopped advancing (the CLI's exit status 3).
    """
    return _job(_drft.dem_impact, "impact", "trajectory.csv", config, out, progress, set, unset, overrides)


def intrude(config, out=None, progress=None, set=None, unset=(), **overrides):
    """Drive a plate or disc through a bed, as `drft dem intrude`: force_log.csv and summary.json.

    Returns a DemResult with the force log as `table` (forces per metre of thickness: fx_npm, fz_npm)
    and, with a fit window, summary["fit"] (the slopes in N/m^3).
    """
    return _job(_drft.dem_intrude, "intrude", "force_log.csv", config, out, progress, set, unset, overrides)


class DemMapResult:
    """A DEM behaviour map, as `drft dem map` writes it (docs/dem_maps.md).

    codes                  cell outcome of every cell, numpy uint8, shape (gravity, angle, Fr): the agreed
                           outcome of the impactor positions, else 5 mixed (CODE_NAMES: 0 ricochet,
                           1 roll_out, 2 full_stop, 3 unresolved, 4 failed, 5 mixed)
    case_codes             uint8, shape (gravity, angle, Fr, position): each case's own code
    max_depth_over_radius, end_time_scaled, exit_froude, exit_angle_deg
                           float64, shape (gravity, angle, Fr, position) (NaN where none; exit values for
                           ricochets only, exit angle above the horizontal in degrees)
    gravities_mps2, gravity_labels   the panels (axis 0; labels "earth", "moon", ... as in drft.map);
                           speed_mps[g][k]: launch speed of Fr k at gravity g
    angle_deg, froude      axes 1 and 2
    fractions              {label: {code name: area fraction of the cells}} per gravity (map.json)
    agreement              fraction of cells with the same outcome at every gravity (map.json)
    summary                map.json's content as a dict
    table                  map.csv as numpy arrays by column (numeric columns; outcome and status as str)
    out                    the directory of its files (map.csv, map.json, beds/, cases/, pictures)
    plot(ax=None)          the cells in map.png's colours (matplotlib), one panel per gravity
    """

    def __init__(self, run, out):
        self.out = out
        self.codes = run.cell_codes()
        self.case_codes = run.case_codes()
        self.max_depth_over_radius = run.max_depth_over_radius()
        self.end_time_scaled = run.end_time_scaled()
        self.exit_froude = run.exit_froude()
        self.exit_angle_deg = run.exit_angle_deg()
        self.gravities_mps2 = np.array(run.gravities_mps2)
        self.angle_deg = np.array(run.angle_deg)
        self.froude = np.array(run.froude)
        self.speed_mps = np.array(run.speed_mps)
        self.summary = json.loads(run.summary_text)
        # "earth", "moon", ... as in drft.map (the value in m/s^2 for a gravity given as a number)
        names = self.summary["grid"].get("gravity_labels") or [""] * len(self.gravities_mps2)
        self.gravity_labels = [n or f"{g:g}" for n, g in zip(names, self.gravities_mps2)]
        self._panel_titles = list(run.gravity_labels)  # "Earth   g = 9.81 m/s^2", as map.png
        self.wall_seconds = run.wall_seconds
        self.from_checkpoint = run.from_checkpoint
        self.fractions = {label: g["area_fractions"] for label, g in zip(self.gravity_labels, self.summary["gravities"])}
        self.agreement = self.summary.get("cross_gravity_agreement", {}).get("all", 1.0)
        self.table = _read_csv(os.path.join(out, "map.csv"))

    def plot(self, ax=None, title=True):
        """Draw the cells in map.png's colours with matplotlib (mixed cells grey); returns the figure."""
        return plot_codes(self.codes, self.froude, self.angle_deg, self._panel_titles if title else None,
                          "Froude number Fr", "launch angle [deg]", ax)

    def __repr__(self):
        shape = "x".join(str(s) for s in self.case_codes.shape)
        return f"DemMapResult({shape} (gravity, angle, Fr, position), {self.out})"


def _read_csv(path):
    """A CSV file by column, as numpy arrays: float where every value of a column parses (an empty field
    is NaN: map.csv's exit columns of cases that did not ricochet), else str (outcome, status)."""
    import csv

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    table = {}
    for k, name in enumerate(header):
        column = [r[k] for r in body]
        try:
            table[name] = np.array([float(v) if v else np.nan for v in column])
        except ValueError:
            table[name] = np.array(column)
    return table


def map(config, out=None, threads=None, progress=None, resume=False, force=False, pictures=True, set=None, unset=(),
        **overrides):
    """Run a DEM behaviour map, as `drft dem map CONFIG -o OUT --set KEY=VALUE ...`; returns a DemMapResult.

    config     a dict, a JSON file path or a drft.Config (a `drft dem map` config: bed, contact,
               projectile, gravity list, map.speed_mps or map.froude, map.angle_deg, map.positions, ...)
    out        the output directory: beds/ (the bed per gravity, cached), cases/ (summary and trajectory
               per case), map.checkpoint, map.csv, map.json and, with pictures, map.png, map.svg,
               collapse.png (None: a new temporary directory)
    threads    worker threads (None: all cores)
    progress   True: a progress line on sys.stderr (a notebook shows it); a callable: progress(phase, done, total) about
               every 0.1 s on the calling thread (phase "settle", "relax", ... with simulated seconds
               while a bed is prepared, then "cases" with cases finished / to run)
    resume     continue from out/map.checkpoint left by an interrupted map (same config)
    force      allow maps of more than 1e7 cells
    set, unset, **overrides   as for drft.run ({"map.angle_deg.count": 3})

    A DEM map is heavy (the paper's grid: 286 cases of tens of seconds each per gravity); keep
    notebook runs small. Ctrl-C raises KeyboardInterrupt within a second and keeps the checkpoint;
    resume=True finishes the map with the same rows as an uninterrupted run. Raises ConfigError for a
    bad config.
    """
    sets, unsets = override_lists(overrides, set, unset)
    out = _out_dir(out, "map")
    with progress_reporting(progress, "dem map cases") as callback:
        run = _drft.dem_map(as_doc(config), sets, unsets, int(threads or 0), out, bool(resume), bool(force),
                            bool(pictures), callback)
    return DemMapResult(run, out)
