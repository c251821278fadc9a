"""Behaviour maps: drft.map and its MapResult."""

import functools
import json
import os

import numpy as np

from . import _drft
from ._config import as_doc, override_lists
from ._progress import progress_reporting

CODE_NAMES = ("ricochet", "roll_out", "full_stop", "unresolved", "failed", "mixed")
# The colours of map.png (tools/map_render.cpp): ricochet white, roll-out orange, full-stop black,
# unresolved / failed red, mixed grey.
CODE_COLOURS = ("#ffffff", "#ff8c00", "#000000", "#dc1414", "#dc1414", "#969696")


class MapResult:
    """One behaviour map, as `drft map` computes it.

    codes                  outcome code of every cell, numpy uint8, shape (gravity, angle, Fr):
                           0 ricochet, 1 roll_out, 2 full_stop, 3 unresolved, 4 failed (CODE_NAMES)
    max_depth_over_radius  float64, same shape: largest depth of the lowest point / R (NaN where none)
    end_time_scaled        float64, same shape: end time / sqrt(R/g)
    gravities_mps2, gravity_labels   the panels (axis 0)
    angle_deg              axis 1 [deg] (a map over map.axes: the values of axis_keys[1])
    froude                 axis 2 [-]   (a map over map.axes: the values of axis_keys[0])
    axis_keys              [] for a Fr x angle map, else [x key, y key]
    fractions              {label: {code name: area fraction}} per gravity
    agreement              fraction of cells with the same outcome at every gravity
    stats                  the statistics of map.json ("gravities": fractions, intercepts, ...)
    summary                map.json's content as a dict
    plot(ax=None)          the map in map.png's colours (matplotlib), one panel per gravity
    """

    def __init__(self, run):
        self._run = run
        self.codes = run.codes()
        self.max_depth_over_radius = run.max_depth_over_radius()
        self.end_time_scaled = run.end_time_scaled()
        self.gravities_mps2 = np.array(run.gravities_mps2)
        self.gravity_labels = list(run.gravity_labels)
        self.angle_deg = np.array(run.angle_deg)
        self.froude = np.array(run.froude)
        self.axis_keys = list(run.axis_keys)
        self.agreement = run.agreement
        self.wall_seconds = run.wall_seconds
        self.impacts = run.impacts
        self.from_checkpoint = run.from_checkpoint

    @functools.cached_property
    def fractions(self):
        """{gravity label: {code name: area fraction}}."""
        return {label: dict(zip(CODE_NAMES, f)) for label, f in zip(self.gravity_labels, self._run.fractions())}

    @functools.cached_property
    def stats(self):
        return json.loads(self._run.stats_text())

    @functools.cached_property
    def summary(self):
        """map.json's content as a dict."""
        return json.loads(self._run.summary_text())

    def plot(self, ax=None, title=True):
        """Draw the map in map.png's colours with matplotlib; returns the figure.

        One panel per gravity (x: Fr or axis_keys[0], y: angle or axis_keys[1]); with `ax` (one Axes
        or a sequence of them, one per gravity) draws there instead of a new figure.
        """
        titles = [f"{label}  g = {g:.4g} m/s^2" for label, g in zip(self.gravity_labels, self.gravities_mps2)]
        return plot_codes(self.codes, self.froude, self.angle_deg, titles if title else None,
                          self.axis_keys[0] if self.axis_keys else "Froude number Fr",
                          self.axis_keys[1] if self.axis_keys else "launch angle [deg]", ax)

    def __repr__(self):
        shape = "x".join(str(s) for s in self.codes.shape)
        return f"MapResult({shape} (gravity, angle, Fr), agreement {100 * self.agreement:.2f} %)"


def plot_codes(codes, x, y, titles, x_label, y_label, ax=None):
    """Cell codes (panel, y, x) in map.png's colours, one matplotlib panel each; returns the figure."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap

    n = codes.shape[0]
    if ax is None:
        fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), squeeze=False, constrained_layout=True)
        axes = list(axes[0])
    else:
        axes = list(ax) if hasattr(ax, "__len__") else [ax]
        fig = axes[0].figure
    cmap = ListedColormap(CODE_COLOURS)
    norm = BoundaryNorm(np.arange(-0.5, len(CODE_COLOURS) + 0.5), cmap.N)
    for g, a in enumerate(axes[:n]):
        a.pcolormesh(_edges(x), _edges(y), codes[g], cmap=cmap, norm=norm)
        a.set_xlabel(x_label)
        a.set_ylabel(y_label)
        if titles:
            a.set_title(titles[g], fontsize=9)
    return fig


def _edges(centres):
    """Cell edges of an axis of cell centres (for pcolormesh)."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])


def map(config, threads=None, progress=False, out=None, resume=False, force=False, set=None, unset=(),
        **overrides):
    """Solve a behaviour map, as `drft map CONFIG --set KEY=VALUE ...` does, and return a MapResult.

    config     a dict, a JSON file path or a drft.Config (a `drft map` config: map.froude,
               map.angle_deg {min, max, count}, or map.axes; gravity a name, number or list)
    threads    worker threads (None: all cores)
    progress   True: a progress line on sys.stderr (a notebook shows it); a callable: progress(done, total) about every
               0.1 s on the calling thread
    out        a directory for map.checkpoint (while running), map.csv and map.json (None: no files)
    resume     continue from out/map.checkpoint left by an interrupted map
    force      allow maps of more than 1e7 cells
    set, unset, **overrides   as for drft.run ({"map.froude.count": 21})

    Ctrl-C raises KeyboardInterrupt within a second; with `out`, the checkpoint keeps every finished
    case and resume=True finishes the map. Raises ConfigError for a bad config.
    """
    sets, unsets = override_lists(overrides, set, unset)
    with progress_reporting(progress, "map") as callback:
        run = _drft.run_map(as_doc(config), sets, unsets, int(threads or 0), os.fspath(out) if out else "",
                            bool(resume), bool(force), callback)
    return MapResult(run)
