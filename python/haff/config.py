"""haff.Config: one run configuration, with the schema, defaults and error messages of
`haff run` (docs/config.md)."""
from __future__ import annotations

import copy as _copy
import errno as _errno
import json as _json
import os as _os
from typing import Any, Dict, List, Mapping, Optional, Union

from . import _haff
from ._names import key_error as _key_error
from ._toml import document as _document, value_text as _value_text

__all__ = ["Config", "ConfigError"]

ConfigError = _haff.ConfigError
ConfigError.__doc__ = """A configuration that does not load. str(error) lists every problem, one per
line, as `haff run` prints them (each names its full key); error.errors holds them as a list."""

PathLike = Union[str, "_os.PathLike[str]"]


def _flatten(values: Mapping[str, Any], prefix: str = "") -> Dict[str, Any]:
    """{"production": {"r": 0.8}} and {"production.r": 0.8} both as {"production.r": 0.8}."""
    out: Dict[str, Any] = {}
    for k, v in values.items():
        if not isinstance(k, str) or "=" in k:
            raise ValueError(f"keys must be dotted names such as 'production.r', got {k!r}")
        if isinstance(v, Mapping):
            out.update(_flatten(v, prefix + k + "."))
        else:
            out[prefix + k] = v
    return out


class Config:
    """A run configuration, loaded and checked by the same C++ code as `haff run FILE`.

    Config(dict) takes the TOML tables as nested dicts::

        cfg = haff.Config({"system": {"d": 3, "N": 1000, "n": 0.02},
                           "production": {"r": 0.9, "tau_max": 20.0}})

    Config.from_toml(path) reads a TOML file. Either way every key is checked against the schema
    at once, derived defaults are filled in, and a bad configuration raises haff.ConfigError
    naming each bad key. ``cfg.set("production.r", 0.85)`` overrides one key as
    ``haff run --set production.r=0.85`` does, and like the command line's ``--set`` the
    overrides are checked together, when the configuration is next read or run (``cfg.check()``
    checks now; ``cfg.update({...})`` sets several and checks them at once), so the order of two
    sets never matters. ``cfg["production.r"]`` reads a resolved value, ``cfg.to_dict()`` gives
    all of them (``Config(cfg.to_dict())`` is the same configuration), ``cfg.to_toml()`` the
    resolved TOML, ``cfg.warnings`` the keys set without effect.
    """

    def __init__(self, tables: Optional[Mapping[str, Any]] = None, *, _native: Any = None) -> None:
        if _native is not None:
            self._c = _native
            return
        if tables is None:
            tables = {}
        self._c = _haff.Config.from_text(_document(dict(tables)), "<dict>")

    @classmethod
    def from_toml(cls, path: PathLike) -> "Config":
        """Loads the TOML file at `path` (str or os.PathLike) as `haff run path` does;
        FileNotFoundError when there is no such file."""
        path = _os.fspath(path)
        if not _os.path.exists(path):
            raise FileNotFoundError(_errno.ENOENT, f"cannot read the configuration file {path}: no such file", path)
        return cls(_native=_haff.Config.from_file(path))

    @classmethod
    def from_string(cls, text: str, source: str = "<string>") -> "Config":
        """Loads TOML text; `source` names it in error messages."""
        return cls(_native=_haff.Config.from_text(text, source))

    def set(self, key: str, value: Any) -> "Config":
        """Overrides the dotted `key` (e.g. "production.r") with a Python value (bool, int,
        float, str or a list of them), as ``haff run --set key=value``; a later set of the same
        key replaces it. The value is checked with every other override when the configuration
        is next read, checked or run (haff.ConfigError naming the key, marked "(--set)"); a value
        that cannot be written as TOML raises TypeError at once. Returns the configuration, so
        that calls chain."""
        if not isinstance(key, str) or "=" in key:
            raise ValueError(f"set(): key must be a dotted name such as 'production.r', got {key!r}")
        self._c.set(key, _value_text(value, key))
        return self

    def update(self, values: Mapping[str, Any]) -> "Config":
        """Sets several keys, given as {"production.r": 0.85, ...} or as nested tables
        ({"production": {"r": 0.85}}), and checks the whole configuration once: on an error
        (haff.ConfigError) it is left unchanged. Returns the configuration."""
        flat = _flatten(values)
        self._c.update([(k, _value_text(v, k)) for k, v in flat.items()])
        return self

    def check(self) -> "Config":
        """Checks the configuration with its overrides now (haff.ConfigError naming each bad
        key). Returns the configuration."""
        self._c.check()
        return self

    def copy(self) -> "Config":
        """An independent copy (set() on it leaves this one unchanged)."""
        return Config(_native=_copy.copy(self._c))

    def to_dict(self) -> Dict[str, Any]:
        """The resolved configuration as nested dicts, every key with an effect and its value;
        Config(cfg.to_dict()) loads it back to the same configuration."""
        return _json.loads(self._c.json())

    def to_toml(self) -> str:
        """The resolved configuration as TOML text (what the output file stores)."""
        return self._c.toml()

    def __getitem__(self, key: str) -> Any:
        node: Any = self.to_dict()
        path = ""
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                names = [path + k for k in node] if isinstance(node, dict) else []
                raise _key_error(key, names, "key of the resolved configuration (docs/config.md)")
            node = node[part]
            path += part + "."
        return node

    @property
    def warnings(self) -> List[str]:
        """Keys that were set but have no effect (e.g. thermostat.A without a thermostat)."""
        return list(self._c.warnings)

    @property
    def overrides(self) -> List[str]:
        """The set() calls so far, as key=value strings in TOML syntax (one per key)."""
        return list(self._c.overrides)

    @property
    def source(self) -> str:
        """Where the configuration came from: a path, "<dict>" or "<string>"."""
        return self._c.source

    def __repr__(self) -> str:
        try:
            d = self.to_dict()
        except ConfigError as e:
            return f"haff.Config(source={self.source!r}, overrides={self.overrides}, invalid: {e.errors[0]})"
        s, p = d.get("system", {}), d.get("production", {})
        return (f"haff.Config(source={self.source!r}, d={s.get('d')}, N={s.get('N')}, "
                f"r={p.get('r')}, overrides={self.overrides})")
