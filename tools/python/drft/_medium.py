"""Media: the files of data/media/ (alpha model, lambda, bulk density, provenance)."""

import json
import os

from . import _drft


class Medium:
    """A granular medium as the solver uses it.

    Medium.load(path)      read a medium file (errors name the file and key)
    Medium.from_dict(d)    a medium from a dict (a medium file's content)
    m.save(path)           write it as `drft calibrate` writes medium files
    m.to_dict()            the file's content as a dict
    name, lambda_ [-], lambda_exponent and lambda_reference_froude [-] (speed-dependent lambda), bulk_density_kgpm3 [kg/m^3], zeta0_kgpm3 [kg/m^3], source (file or '')
    """

    def __init__(self, native):
        self._m = native

    @classmethod
    def load(cls, path):
        return cls(_drft.Medium.load(os.fspath(path)))

    @classmethod
    def from_dict(cls, data, base_dir=""):
        return cls(_drft.Medium.parse(json.dumps(data), str(base_dir)))

    def save(self, path):
        self._m.save(os.fspath(path))

    def to_dict(self):
        return json.loads(self._m.text())

    name = property(lambda self: self._m.name)
    lambda_ = property(lambda self: self._m.lambda_, doc="inertial coefficient lambda [-]")
    lambda_exponent = property(lambda self: self._m.lambda_exponent,
                               doc="speed-dependent lambda: lambda_ (u / lambda_reference_froude)^-exponent (0: constant)")
    lambda_reference_froude = property(lambda self: self._m.lambda_reference_froude,
                                       doc="u = v_n / sqrt(g R) at which the speed-dependent lambda equals lambda_")
    bulk_density_kgpm3 = property(lambda self: self._m.bulk_density_kgpm3, doc="bulk density [kg/m^3]")
    zeta0_kgpm3 = property(lambda self: self._m.zeta0_kgpm3, doc="alpha0_z(0, 90 deg) [kg/m^3]")
    source = property(lambda self: self._m.source, doc="the file it was loaded from ('' when inline)")

    def __repr__(self):
        return f"Medium({self.name!r}, lambda {self.lambda_:g}, rho {self.bulk_density_kgpm3:g} kg/m^3)"
