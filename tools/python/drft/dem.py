"""The 2D DEM from Python: drft.dem.bed, drft.dem.impact, drft.dem.intrude.

Each takes the config of the matching `drft dem` command (a dict, a JSON path or a drft.Config;
docs/dem.md lists the keys, SI units, angles in degrees) and the same overrides as drft.run, runs
it in the library without the GIL (Ctrl-C raises KeyboardInterrupt within a second; no summary is
written), writes the command's files into `out` (a new temporary directory when None) and returns
a DemResult. Keep runs small in a notebook: a few thousand grains run for seconds to minutes.
(`drft dem map` is not available from Python yet: run it with the CLI.)
"""

import json
import os
import tempfile

import numpy as np

from . import _drft
from ._config import as_doc, override_lists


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


def _read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=float)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def _out_dir(out, kind):
    return os.fspath(out) if out else tempfile.mkdtemp(prefix=f"drft_dem_{kind}_")


def _job(native, kind, table, config, out, progress, set, unset, overrides):
    sets, unsets = override_lists(overrides, set, unset)
    out = _out_dir(out, kind)
    summary = json.loads(native(as_doc(config), sets, unsets, out, progress))
    return DemResult(summary, out, table)


def bed(config, out=None, progress=None, set=None, unset=(), **overrides):
    """Deposit (or import) and settle a bed, as `drft dem bed`: writes the bed file and summary.json.

    progress   a callable progress(phase, done_s, total_s) ("settle", "relax"; simulated time) about every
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
