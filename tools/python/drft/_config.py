"""Configs from Python: a dict, a JSON file or a Config, with overrides in the CLI's --set syntax."""

import json
import os

from . import _drft


class Config:
    """A drft config: a JSON file or a dict, plus the folder its relative paths are relative to.

    ``Config.load(path)`` reads a file as the CLI does (relative paths in it, such as ``medium``,
    are relative to the file's folder); ``Config(dict)`` takes a dict (relative paths are relative
    to the working directory, or to ``base_dir``). ``cfg.set(key, value)`` returns a new Config
    with one key changed, in the --set syntax ("launch.froude"). A Config is parsed once, so
    running it many times costs no JSON parsing of the file.
    """

    def __init__(self, data, base_dir=""):
        if not isinstance(data, dict):
            raise TypeError("Config(data): data must be a dict (use Config.load for a file)")
        self._doc = _drft.ConfigDoc.parse(json.dumps(data), str(base_dir), "config")
        self._path = None

    @classmethod
    def load(cls, path):
        """Read a JSON config file; a bad file raises ConfigError naming it and the line."""
        self = cls.__new__(cls)
        self._doc = _drft.ConfigDoc.load(os.fspath(path))
        self._path = os.fspath(path)
        return self

    @property
    def path(self):
        """The file it was loaded from (None for a dict)."""
        return self._path

    @property
    def base_dir(self):
        """The folder relative paths in the config are relative to ('' : the working directory)."""
        return self._doc.dir

    def to_dict(self, **overrides):
        """The config as a dict, with overrides applied (as drft.run would apply them)."""
        sets, unsets = override_lists(overrides)
        return json.loads(self._doc.text(sets, unsets))

    def set(self, key=None, value=None, **overrides):
        """A new Config with overrides applied: cfg.set("gravity", "moon") or cfg.set(**{"a.b": 1})."""
        if key is not None:
            overrides[key] = value
        sets, unsets = override_lists(overrides)
        new = Config.__new__(Config)
        new._doc = _drft.ConfigDoc.parse(self._doc.text(sets, unsets), self._doc.dir, "config")
        new._path = self._path
        return new

    def __repr__(self):
        return f"Config({self._path or 'dict'})"


def as_doc(config):
    """The ConfigDoc of a dict, a path or a Config."""
    if isinstance(config, Config):
        return config._doc
    if isinstance(config, dict):
        return _drft.ConfigDoc.parse(json.dumps(config), "", "config")
    if isinstance(config, (str, os.PathLike)):
        return _drft.ConfigDoc.load(os.fspath(config))
    raise TypeError(f"config must be a dict, a JSON file path or a drft.Config, not {type(config).__name__}")


def _assignment(key, value):
    """KEY=VALUE as --set takes it: VALUE is JSON, except a string that would not read back as itself
    as JSON is given bare (so a relative path of a path key is resolved as the CLI resolves it)."""
    if isinstance(value, str):
        try:
            bare_is_other = json.loads(value) != value
        except ValueError:
            bare_is_other = False
        return f"{key}={json.dumps(value) if bare_is_other else value}"
    if isinstance(value, os.PathLike):
        return f"{key}={os.fspath(value)}"
    return f"{key}={json.dumps(value)}"


def override_lists(overrides, set=None, unset=()):
    """(sets, unsets) for the library: keyword overrides and a set={...} dict, values None unset."""
    merged = dict(set or {})
    merged.update(overrides)
    sets, unsets = [], list(unset)
    for key, value in merged.items():
        if value is None:
            unsets.append(key)
        else:
            sets.append(_assignment(key, value))
    return sets, unsets
