"""One impact: drft.run and its Result."""

import functools
import json

from . import _drft
from ._config import as_doc, override_lists

TRAJECTORY_COLUMNS = ("t_s", "x_m", "z_m", "phi_rad", "vx_mps", "vz_mps", "omega_radps", "t_scaled",
                      "x_over_radius", "z_over_radius", "froude")


class Result:
    """One solved impact, as `drft run` writes it.

    outcome                 'ricochet', 'roll_out', 'full_stop' or 'unresolved' (then see .reason)
    max_depth_over_radius   largest depth of the lowest point / R [-]
    end_time_scaled         end time / sqrt(R/g) [-]
    summary                 the summary.json dict (inputs, depths, times, events, stats, config, metadata)
    events                  summary["events"]: launch, surface_entry, max_depth, surface_exit, rest, ...
    stats                   summary["solver_stats"]: steps, rhs_evaluations, ..., wall_seconds
    trajectory              dict of numpy float64 arrays named as trajectory.csv's columns:
                            t_s, x_m, z_m (depth of the centre, positive down), phi_rad, vx_mps, vz_mps,
                            omega_radps, t_scaled, x_over_radius, z_over_radius, froude
                            (empty arrays when output.trajectory is false)
    to_pandas()             the trajectory as a pandas DataFrame (pandas must be installed)
    """

    def __init__(self, run):
        self._run = run
        self.outcome = run.outcome
        self.reason = run.reason
        self.max_depth_over_radius = run.max_depth_over_radius
        self.end_time_scaled = run.end_time_scaled

    @functools.cached_property
    def summary(self):
        """summary.json's content as a dict (built on first use)."""
        return json.loads(self._run.summary_text())

    @property
    def events(self):
        """The event log: a list of dicts with name, t_s, t_scaled, x_m, z_m, ... (summary["events"])."""
        return self.summary["events"]

    @property
    def stats(self):
        """Solver statistics (summary["solver_stats"])."""
        return self.summary["solver_stats"]

    @functools.cached_property
    def trajectory(self):
        """trajectory.csv's columns as full-precision numpy arrays (dict, column name -> array)."""
        return self._run.trajectory()

    def to_pandas(self):
        """The trajectory as a pandas.DataFrame with trajectory.csv's columns."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Result.to_pandas needs pandas (Debian: python3-pandas)") from e
        return pandas.DataFrame({c: self.trajectory[c] for c in TRAJECTORY_COLUMNS})

    def __repr__(self):
        return f"Result({self.outcome}, max depth {self.max_depth_over_radius:.4f} R)"


def run(config, set=None, unset=(), **overrides):
    """Solve one impact, as `drft run CONFIG --set KEY=VALUE ...` does, and return a Result.

    config     a dict (the JSON config), a path to a JSON file, or a drft.Config
    set        {KEY: VALUE} overrides in --set syntax: {"launch.froude": 10, "gravity": "moon"};
               a value is given as JSON (a str that is not JSON stays a str; None unsets the key)
    unset      keys to remove first (--unset), e.g. ["launch.froude"] with set={"launch.speed_mps": 3}
    overrides  the same as set, as keywords: drft.run(cfg, **{"launch.angle_deg": 30}), gravity="moon"

    Keys and units (docs/physics.md): gravity (preset name or m/s^2), projectile.radius_m [m],
    projectile.density_kgpm3 [kg/m^3], medium (file path, preset name or object), launch.froude [-]
    or launch.speed_mps [m/s], launch.angle_deg [deg from the surface, 90 straight down],
    launch.height_over_radius [-], launch.spin_radps [rad/s], solver.* and outcome.* (dimensionless,
    scaled by R and sqrt(R/g)), output.trajectory (bool), output.sample_every_scaled.

    Raises ConfigError (naming the JSON path) for a bad config or override, RuntimeFailure when the
    run itself fails (the CLI's exit status 3; .result holds the unresolved Result). The GIL is
    released while solving.
    """
    sets, unsets = override_lists(overrides, set, unset)
    result = Result(_drft.run_impact(as_doc(config), sets, unsets))
    if result._run.run_failure:
        error = RuntimeFailure(f"run failed: {result.reason}")
        error.result = result
        raise error
    return result


RuntimeFailure = _drft.RuntimeFailure
