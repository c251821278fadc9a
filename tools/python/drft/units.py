"""Gravity presets and Froude scaling (SI units; angles in degrees in configs)."""

import math

from . import _drft


def gravity(value):
    """Gravity [m/s^2] of a preset ('earth', 'moon', 'mars', 'bennu', 'ceres') or a positive number.

    >>> gravity("moon")
    1.62
    A bad value raises ConfigError naming `gravity`, as in a config.
    """
    return _drft.gravity(value)


def froude(speed_mps, g_mps2, radius_m):
    """Fr = v / sqrt(g R) [-]; g may be a preset name."""
    return _drft.froude(speed_mps, _g(g_mps2), radius_m)


def speed_from_froude(fr, g_mps2, radius_m):
    """Launch speed v = Fr sqrt(g R) [m/s]; g may be a preset name."""
    return _drft.speed_from_froude(fr, _g(g_mps2), radius_m)


def time_scale(g_mps2, radius_m):
    """sqrt(R / g) [s]: the unit of the *_scaled times."""
    return _drft.time_scale(_g(g_mps2), radius_m)


def velocity_scale(g_mps2, radius_m):
    """sqrt(g R) [m/s]: the unit of Froude numbers."""
    return _drft.velocity_scale(_g(g_mps2), radius_m)


def deg(rad_value):
    """Radians to degrees."""
    return math.degrees(rad_value)


def rad(deg_value):
    """Degrees to radians."""
    return math.radians(deg_value)


def _g(g):
    return gravity(g) if isinstance(g, str) else g
