"""haff.Config: one run configuration, with the schema, defaults and error messages of
`haff run` (docs/config.md)."""
import copy as _copy
import json as _json
import os as _os

from . import _haff
from ._toml import document as _document, value_text as _value_text

__all__ = ["Config", "ConfigError"]

ConfigError = _haff.ConfigError
ConfigError.__doc__ = """A configuration that does not load. str(error) lists every problem, one per
line, as `haff run` prints them (each names its full key); error.errors holds them as a list."""


class Config:
    """A run configuration, loaded and checked by the same C++ code as `haff run FILE`.

    Config(dict) takes the TOML tables as nested dicts::

        cfg = haff.Config({"system": {"d": 3, "N": 1000, "n": 0.02},
                           "production": {"r": 0.9, "tau_max": 20.0}})

    Config.from_toml(path) reads a TOML file. Either way every key is checked against the schema
    at once, derived defaults are filled in, and a bad configuration raises haff.ConfigError
    naming each bad key. ``cfg.set("production.r", 0.85)`` overrides one key as
    ``haff run --set production.r=0.85`` does. ``cfg["production.r"]`` reads a resolved value,
    ``cfg.to_dict()`` gives all of them, ``cfg.to_toml()`` the resolved TOML (which loads back to
    the same configuration), ``cfg.warnings`` the keys set without effect.
    """

    def __init__(self, tables=None, *, _native=None):
        if _native is not None:
            self._c = _native
            return
        if tables is None:
            tables = {}
        self._c = _haff.Config.from_text(_document(tables), "<dict>")

    @classmethod
    def from_toml(cls, path):
        """Loads the TOML file at `path` (str or os.PathLike) as `haff run path` does."""
        return cls(_native=_haff.Config.from_file(_os.fspath(path)))

    @classmethod
    def from_string(cls, text, source="<string>"):
        """Loads TOML text; `source` names it in error messages."""
        return cls(_native=_haff.Config.from_text(text, source))

    def set(self, key, value):
        """Overrides the dotted `key` (e.g. "production.r") with a Python value (bool, int,
        float, str or a list of them), as ``haff run --set key=value``. The whole configuration
        is checked again; on an error (ConfigError naming the key) it is left unchanged.
        Returns the configuration, so that calls chain."""
        if not isinstance(key, str) or "=" in key:
            raise ValueError(f"set(): key must be a dotted name such as 'production.r', got {key!r}")
        self._c.set(key, _value_text(value, key))
        return self

    def copy(self):
        """An independent copy (set() on it leaves this one unchanged)."""
        return Config(_native=_copy.copy(self._c))

    def to_dict(self):
        """The resolved configuration as nested dicts, every key with an effect and its value."""
        return _json.loads(self._c.json())

    def to_toml(self):
        """The resolved configuration as TOML text (what the output file stores)."""
        return self._c.toml()

    def __getitem__(self, key):
        node = self.to_dict()
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                raise KeyError(f"{key}: not a key of the resolved configuration (docs/config.md)")
            node = node[part]
        return node

    @property
    def warnings(self):
        """Keys that were set but have no effect (e.g. thermostat.A without a thermostat)."""
        return list(self._c.warnings)

    @property
    def overrides(self):
        """The set() calls so far, as key=value strings in TOML syntax."""
        return list(self._c.overrides)

    @property
    def source(self):
        """Where the configuration came from: a path, "<dict>" or "<string>"."""
        return self._c.source

    def __repr__(self):
        s = self.to_dict().get("system", {})
        p = self.to_dict().get("production", {})
        return (f"haff.Config(source={self.source!r}, d={s.get('d')}, N={s.get('N')}, "
                f"r={p.get('r')}, overrides={self.overrides})")
