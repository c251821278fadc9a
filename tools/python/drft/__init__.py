"""drft: what a round projectile does when it hits a granular bed, from Python.

The same library as the ``drft`` command, with the same results to the last bit:

    import drft
    r = drft.run("data/configs/paper_example.json", set={"gravity": "moon"})
    r.outcome, r.max_depth_over_radius, r.trajectory["z_over_radius"]
    m = drft.map("data/configs/paper_map.json", set={"map.froude.count": 11})
    m.codes.shape          # (gravity, angle, Fr)
    m.plot()
    b = drft.dem.bed("data/configs/dem_bed.json", set={"grains.count": 300})
    cal = drft.calibrate("data/configs/calibrate_quick.json", work="out/cal")

Units are SI, angles in degrees (as in the JSON configs); names carry their unit (``_m``, ``_s``,
``_mps``, ``_deg``, ``_over_radius``, ``_scaled`` for multiples of sqrt(R/g)). Config keys and the
override syntax are those of the CLI (README.md, docs/physics.md); see docs/python.md.

Errors: a bad config raises ConfigError (a ValueError naming the JSON path, as the CLI's
"error: ..." line); a run that fails at run time raises RuntimeFailure (a RuntimeError).
Ctrl-C during a map raises KeyboardInterrupt within a second (an output directory keeps its
checkpoint). The GIL is released while solving: calls from several threads run in parallel.
"""

from . import _drft, dem
from ._calibrate import CalibrationResult, calibrate
from ._config import Config
from ._drft import ConfigError, RuntimeFailure
from ._impact import Result, run
from ._map import MapResult, map
from ._medium import Medium
from .units import gravity, froude, speed_from_froude, time_scale, velocity_scale, deg, rad

__all__ = [
    "dem", "calibrate", "CalibrationResult", "Config", "ConfigError", "RuntimeFailure", "Result", "run", "MapResult", "map", "Medium",
    "gravity", "froude", "speed_from_froude", "time_scale", "velocity_scale", "deg", "rad",
]
