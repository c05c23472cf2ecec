"""haff.Result: the outcome of haff.run or haff.read, laid out as the HDF5 file (docs/output.md)."""
import os as _os

from . import _haff

__all__ = ["Result", "Series"]


class Series:
    """One group of the result file (e.g. /observables/temperature) with its datasets as numpy
    arrays, read as attributes: for a one-time observable ``tau``, ``time``, ``step``,
    ``value``, ``error``, ``count``, ``value_per_realisation`` ([realisation, sample, ...]),
    ``time_per_realisation`` (or ``tau_per_realisation`` on the t grid) and ``realisation``, plus
    constants such as ``bin_edges``; for a two-time function (/dynamics/all/...) ``waiting_time``,
    ``lag_time`` and ``value``/``error``/``count`` of shape [waiting time, lag, ...].
    ``attributes`` holds the group's attributes (clock, description, ...)."""

    def __init__(self, path, datasets, attributes):
        self.path = path
        self.datasets = datasets
        self.attributes = attributes

    def __getattr__(self, name):
        try:
            return self.__dict__["datasets"][name]
        except KeyError:
            raise AttributeError(f"{self.__dict__.get('path')} has no dataset {name!r}; it has "
                                 f"{sorted(self.__dict__.get('datasets', {}))}") from None

    def __getitem__(self, name):
        return self.datasets[name]

    def __contains__(self, name):
        return name in self.datasets

    def keys(self):
        return self.datasets.keys()

    def __dir__(self):
        return list(super().__dir__()) + list(self.datasets)

    def __repr__(self):
        return f"haff.Series({self.path!r}, datasets={sorted(self.datasets)})"


class Result:
    """Everything `haff run` writes to its file, in memory.

    ``result.observables["temperature"].value`` (and ``.error``, ``.tau``,
    ``.value_per_realisation``, ...), ``result.dynamics["velocity_autocorrelation_normalised"]``,
    ``result.particles`` (the snapshots of the first realisation, or None) are numpy arrays in the
    file's layout; ``result["observables/temperature/value"]`` looks up a dataset by its path in
    the file. ``result.write(path)`` writes the file `haff run` would have written for the same
    configuration (identical datasets; only the provenance differs). ``result.config`` is the
    resolved configuration.
    """

    def __init__(self, native):
        self._r = native
        self._groups = None

    def _all(self):
        if self._groups is None:
            self._groups = {path: Series(path, g["datasets"], g["attributes"])
                            for path, g in self._r.groups().items()}
        return self._groups

    @property
    def observables(self):
        """One-time observables by their name below /observables (e.g. "temperature",
        "t_grid/temperature")."""
        return {p[len("observables/"):]: s for p, s in self._all().items() if p.startswith("observables/")}

    @property
    def dynamics(self):
        """Two-time functions by their name below /dynamics/all."""
        return {p[len("dynamics/all/"):]: s for p, s in self._all().items() if p.startswith("dynamics/all/")}

    @property
    def particles(self):
        """/particles/all: position/value and velocity/value [frame, particle, dimension],
        position/step, position/time, position/tau, box/edges/value; None without snapshots."""
        return self._all().get("particles/all")

    def datasets(self):
        """Every dataset as {path in the file: numpy array}."""
        return {f"{p}/{name}": a for p, s in self._all().items() for name, a in s.datasets.items()}

    def __getitem__(self, path):
        path = path.strip("/")
        for group, s in self._all().items():
            if path.startswith(group + "/") and path[len(group) + 1:] in s.datasets:
                return s.datasets[path[len(group) + 1:]]
        raise KeyError(f"{path}: no such dataset; groups are {sorted(self._all())}")

    @property
    def config(self):
        """The resolved configuration of the run (haff.Config)."""
        from .config import Config
        return Config.from_string(self._r.config_toml, "<result>")

    @property
    def realisations(self):
        """The realisation indices in the result, ascending."""
        return list(self._r.realisations)

    @property
    def totals(self):
        """Per realisation run in this process: collisions, events, tau, time, T at the end and
        wall seconds (empty for a result read from a file)."""
        return dict(self._r.totals)

    @property
    def provenance(self):
        """The provenance record of a file read back (None for a run in this process)."""
        return self._r.provenance

    @property
    def path(self):
        """The file a result was read from, else None."""
        p = self._r.path
        return None if p is None else _os.fspath(p)

    def write(self, path, force=False):
        """Writes the result file `haff run` writes (H5MD layout, docs/output.md) to `path`,
        atomically; an existing file is replaced only with force=True. Returns the path."""
        return _os.fspath(self._r.write(_os.fspath(path), force))

    def __repr__(self):
        return (f"haff.Result({len(self.realisations)} realisations, observables={sorted(self.observables)}, "
                f"dynamics={sorted(self.dynamics)})")
