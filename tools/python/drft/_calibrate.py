"""Calibration from grains: drft.calibrate."""

import json
import os

from . import _drft
from ._config import as_doc, override_lists
from ._medium import Medium
from ._progress import progress_reporting


class CalibrationResult:
    """A finished calibration, as `drft calibrate` leaves it.

    medium        the fitted drft.Medium (the file at medium_path, loadable by drft.run and drft.map)
    medium_path   the medium file written
    work          the work directory: beds, runs/, calibration.json, alpha_table.csv, force_depth.png,
                  alpha_fit.png
    calibration   calibration.json's content (runs, table, fits, checks, lambda)
    """

    def __init__(self, medium_path, work):
        self.medium_path = medium_path
        self.work = work
        self.medium = Medium.load(medium_path)
        with open(os.path.join(work, "calibration.json")) as f:
            self.calibration = json.load(f)

    def __repr__(self):
        return f"CalibrationResult({self.medium!r}, {self.medium_path})"


def calibrate(config, work=None, medium_out=None, threads=None, resume=False, progress=None, set=None, unset=(),
              **overrides):
    """Drive a plate through DEM beds and fit a medium, as `drft calibrate CONFIG --work WORK -o MEDIUM`.

    config      a calibrate config (data/configs/calibrate_*.json; docs/calibration.md), dict, path or Config
    work        the work directory (None: out/calibrate_<name>, as the CLI)
    medium_out  the medium file to write (None: WORK/medium.json)
    threads     plate runs in parallel (None: all cores)
    resume      reuse the beds and plate runs already in WORK with the same settings
    progress    True: a progress line on sys.stderr; a callable progress(done, total) (weights of the finished
                plate runs) about every 0.1 s
    set, unset, **overrides   as for drft.run

    Runs in the library without the GIL; Ctrl-C raises KeyboardInterrupt within a second (finished runs
    stay in WORK/runs for resume=True). The same functions as `drft calibrate`, so the same files.
    """
    sets, unsets = override_lists(overrides, set, unset)
    with progress_reporting(progress, "calibrate") as callback:
        medium_path, work_dir = _drft.calibrate(as_doc(config), sets, unsets, os.fspath(work) if work else "",
                                                os.fspath(medium_out) if medium_out else "", int(threads or 0),
                                                bool(resume), callback)
    return CalibrationResult(medium_path, work_dir)
