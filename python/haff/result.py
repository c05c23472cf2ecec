"""haff.Result: the outcome of haff.run or haff.read, laid out as the HDF5 file (docs/output.md),
with labelled views (xarray, pandas) of its series."""
from __future__ import annotations

import errno as _errno
import html as _html
import os as _os
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Union

import numpy as _np

from . import _haff
from ._names import NamedDict as _NamedDict, key_error as _key_error

if TYPE_CHECKING:  # pragma: no cover
    import pandas
    import xarray

    from .config import Config

__all__ = ["Result", "Series"]

PathLike = Union[str, "_os.PathLike[str]"]


def _text(value: Any) -> Any:
    return value.decode() if isinstance(value, bytes) else value


def _components(attributes: Dict[str, Any], count: int) -> Optional[List[str]]:
    """The labels of a vector value's components from the `components` attribute
    ("<c^2>, <c^4>, a2 = ..."), when it names exactly `count` of them."""
    text = _text(attributes.get("components", ""))
    if not text:
        return None
    labels = [c.strip().split(" = ")[0] for c in text.split(", ")]
    return labels if len(labels) == count else None


class Series:
    """One group of the result file (e.g. /observables/temperature) with its datasets as numpy
    arrays, read as attributes: for a one-time observable ``tau``, ``time``, ``step``,
    ``value``, ``error``, ``count``, ``value_per_realisation`` ([realisation, sample, ...]),
    ``time_per_realisation`` (or ``tau_per_realisation`` on the t grid) and ``realisation``, plus
    constants such as ``bin_edges``; for a two-time function (/dynamics/all/...) ``waiting_time``,
    ``lag_time`` and ``value``/``error``/``count`` of shape [waiting time, lag, ...].
    ``attributes`` holds the group's attributes (clock, description, units, ...).
    ``to_xarray()`` and ``to_pandas()`` give the same numbers with labelled axes."""

    def __init__(self, path: str, datasets: Dict[str, _np.ndarray], attributes: Dict[str, Any]) -> None:
        self.path = path
        self.datasets = datasets
        self.attributes = attributes

    def __getattr__(self, name: str) -> _np.ndarray:
        try:
            return self.__dict__["datasets"][name]
        except KeyError:
            raise AttributeError(f"{self.__dict__.get('path')} has no dataset {name!r}; it has "
                                 f"{sorted(self.__dict__.get('datasets', {}))}") from None

    def __getitem__(self, name: str) -> _np.ndarray:
        try:
            return self.datasets[name]
        except KeyError:
            raise _key_error(name, self.datasets, f"dataset of {self.path}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.datasets

    def keys(self):
        return self.datasets.keys()

    def __dir__(self):
        return list(super().__dir__()) + list(self.datasets)

    @property
    def name(self) -> str:
        """The series' name: its path below /observables, /dynamics/all or /particles."""
        for prefix in ("observables/", "dynamics/all/", "particles/"):
            if self.path.startswith(prefix):
                return self.path[len(prefix):]
        return self.path

    @property
    def clock(self) -> Optional[str]:
        """"tau" or "t" (the grid's clock), None for particle snapshots."""
        c = _text(self.attributes.get("clock"))
        return c if c in ("tau", "t") else None

    def _attrs(self) -> Dict[str, Any]:
        out = {"series": self.path}
        for k, v in self.attributes.items():
            out[k] = _text(v)
        return out

    def to_xarray(self) -> "xarray.Dataset":
        """The series as an xarray.Dataset: ``value``, ``error``, ``count`` on the grid (dimension
        "tau" or "t", with the other clock's ensemble mean as a coordinate) and the trailing
        value dimensions ("component", with the components' names as coordinate where the
        series names them; "bin" for histograms, with the bin centres); ``value_per_realisation``
        (and the per-realisation other clock) with the dimension "realisation". Two-time
        functions have the dimensions "waiting_time" and "lag_time"; particle snapshots "frame",
        "particle" and "dimension". The group's attributes (description, units, components,
        clock) are the Dataset's attributes, and each variable carries units and description."""
        import xarray as xr

        d = self.datasets
        attrs = self._attrs()
        units = attrs.get("units", "")
        description = attrs.get("description", "")
        if "position/value" in d:
            return self._particles_to_xarray(xr, attrs)
        if "waiting_time" in d:
            leading = ["waiting_time", "lag_time"]
            coords: Dict[str, Any] = {"waiting_time": d["waiting_time"], "lag_time": d["lag_time"]}
        else:
            clock = self.clock or "tau"
            grid = d["tau"] if clock == "tau" else d["time"]
            other = "time" if clock == "tau" else "tau"
            leading = [clock]
            coords = {clock: grid, other: (clock, d[other]), "step": (clock, d["step"])}
        value = d["value"]
        extra = value.shape[len(leading):]
        trailing = self._trailing_dims(extra, coords)
        dims = leading + trailing
        variables: Dict[str, Any] = {
            "value": (dims, value, {"units": units, "description": description, "statistic": "ensemble mean"}),
            "error": (dims, d["error"], {"units": units, "description": "standard error of the mean"}),
            "count": (dims, d["count"], {"description": "realisations that contributed"}),
        }
        if "value_per_realisation" in d:
            coords["realisation"] = d["realisation"]
            variables["value_per_realisation"] = (["realisation"] + dims, d["value_per_realisation"],
                                                  {"units": units, "description": description})
            for name in ("time_per_realisation", "tau_per_realisation"):
                if name in d:
                    variables[name] = (["realisation"] + leading, d[name],
                                       {"description": "each realisation's other clock at the sample"})
        return xr.Dataset(variables, coords=coords, attrs=attrs)

    def _trailing_dims(self, extra, coords) -> List[str]:
        d = self.datasets
        if not extra:
            return []
        if "bin_edges" in d and len(extra) == 1 and len(d["bin_edges"]) == extra[0] + 1:
            edges = d["bin_edges"]
            coords["bin"] = 0.5 * (edges[1:] + edges[:-1])
            coords["bin_edges"] = (("bin_edge",), edges)
            return ["bin"]
        names = []
        for axis, size in enumerate(extra):
            name = "component" if axis == len(extra) - 1 else ("shell" if axis == 0 else f"axis{axis}")
            if axis == 0 and len(extra) > 1 and self.name.startswith("species_"):
                name = "species"  # a mixture's [species][component] series
            names.append(name)
            if name == "component":
                labels = _components(self.attributes, size)
                if labels is not None:
                    coords["component"] = labels
            elif name == "shell" and "k" in d and len(d["k"]) == size:
                coords["k"] = ("shell", d["k"])
        return names

    def _particles_to_xarray(self, xr, attrs) -> "xarray.Dataset":
        d = self.datasets
        frame = {"tau": ("frame", d["position/tau"]), "time": ("frame", d["position/time"]),
                 "step": ("frame", d["position/step"])}
        dims = ["frame", "particle", "dimension"]
        return xr.Dataset({"position": (dims, d["position/value"]), "velocity": (dims, d["velocity/value"]),
                           "box_edges": (["frame", "dimension"], d["box/edges/value"])},
                          coords=frame, attrs=attrs)

    def to_pandas(self) -> "pandas.DataFrame":
        """value, error and count as a pandas.DataFrame indexed by the grid (and by the
        component for vector values), with the other clock as a column."""
        ds = self.to_xarray()
        keep = [v for v in ("value", "error", "count") if v in ds]
        frame = ds[keep].to_dataframe()
        frame.attrs = dict(ds.attrs)
        return frame

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><td><code>{_html.escape(k)}</code></td><td>{v.shape}</td><td>{v.dtype}</td></tr>"
                       for k, v in sorted(self.datasets.items()))
        about = _html.escape(str(_text(self.attributes.get("description", ""))))
        units = _html.escape(str(_text(self.attributes.get("units", ""))))
        return (f"<div><b>haff.Series</b> <code>{_html.escape(self.path)}</code>"
                f"{' &middot; ' + about if about else ''}{' [' + units + ']' if units else ''}"
                f"<table><tr><th>dataset</th><th>shape</th><th>type</th></tr>{rows}</table></div>")

    def __repr__(self) -> str:
        return f"haff.Series({self.path!r}, datasets={sorted(self.datasets)})"


class Result:
    """Everything `haff run` writes to its file, in memory.

    ``result.observables["temperature"].value`` (and ``.error``, ``.tau``,
    ``.value_per_realisation``, ...), ``result.dynamics["velocity_autocorrelation_normalised"]``,
    ``result.particles`` (the snapshots of the first realisation, or None) are numpy arrays in the
    file's layout; ``result["observables/temperature/value"]`` looks up a dataset by its path in
    the file. A name that is not there raises a KeyError naming the nearest one.
    ``result.to_xarray()`` labels everything (dimensions tau, t, realisation, ...);
    ``result.to_pandas()`` gives the scalar observables on the tau grid as one table.
    ``result.write(path)`` writes the file `haff run` would have written for the same
    configuration (identical datasets; only the provenance differs). ``result.config`` is the
    resolved configuration.
    """

    def __init__(self, native: Any) -> None:
        self._r = native
        self._groups: Optional[Dict[str, Series]] = None

    def _all(self) -> Dict[str, Series]:
        if self._groups is None:
            self._groups = {path: Series(path, g["datasets"], g["attributes"])
                            for path, g in self._r.groups().items()}
        return self._groups

    @property
    def observables(self) -> Dict[str, Series]:
        """One-time observables by their name below /observables (e.g. "temperature",
        "t_grid/temperature")."""
        return _NamedDict({p[len("observables/"):]: s for p, s in self._all().items() if p.startswith("observables/")},
                          "one-time observable of this result (sampling.observables)")

    @property
    def dynamics(self) -> Dict[str, Series]:
        """Two-time functions by their name below /dynamics/all."""
        return _NamedDict({p[len("dynamics/all/"):]: s for p, s in self._all().items()
                           if p.startswith("dynamics/all/")},
                          "two-time function of this result (sampling.two_time)")

    @property
    def particles(self) -> Optional[Series]:
        """/particles/all: position/value and velocity/value [frame, particle, dimension],
        position/step, position/time, position/tau, box/edges/value; None without snapshots."""
        return self._all().get("particles/all")

    def datasets(self) -> Dict[str, _np.ndarray]:
        """Every dataset as {path in the file: numpy array}."""
        return {f"{p}/{name}": a for p, s in self._all().items() for name, a in s.datasets.items()}

    def __getitem__(self, path: str) -> _np.ndarray:
        path = path.strip("/")
        for group, s in self._all().items():
            if path.startswith(group + "/") and path[len(group) + 1:] in s.datasets:
                return s.datasets[path[len(group) + 1:]]
        raise _key_error(path, self.datasets(), "dataset of this result")

    @property
    def config(self) -> "Config":
        """The resolved configuration of the run (haff.Config)."""
        from .config import Config
        return Config.from_string(self._r.config_toml, "<result>")

    @property
    def realisations(self) -> List[int]:
        """The realisation indices in the result, ascending."""
        return list(self._r.realisations)

    @property
    def totals(self) -> Dict[str, Any]:
        """Per realisation run in this process: collisions, events, tau, time, T at the end and
        wall seconds (empty for a result read from a file)."""
        return dict(self._r.totals)

    @property
    def provenance(self) -> Optional[Dict[str, Any]]:
        """The provenance record of a file read back (None for a run in this process)."""
        return self._r.provenance

    @property
    def path(self) -> Optional[str]:
        """The file a result was read from, else None."""
        p = self._r.path
        return None if p is None else _os.fspath(p)

    def write(self, path: PathLike, force: bool = False) -> str:
        """Writes the result file `haff run` writes (H5MD layout, docs/output.md) to `path`,
        atomically; an existing file is replaced only with force=True (FileExistsError
        otherwise). Returns the path."""
        path = _os.fspath(path)
        check_output_path(path, force)
        return _os.fspath(self._r.write(path, force))

    def to_xarray(self) -> "xarray.Dataset":
        """Every series in one xarray.Dataset. One-time observables on the tau grid share the
        dimension "tau" (with the ensemble-mean time and the step as coordinates), those on the
        t grid (named "t_grid/<name>") the dimension "t" (with the mean tau as the coordinate
        "t/tau"). Each series gives the variables <name> (the mean), <name>/error,
        <name>/count and <name>/per_realisation (dimension "realisation"); every other dimension
        and coordinate of a series is prefixed with its name ("velocity_moments/component",
        "velocity_autocorrelation/waiting_time", "velocity_histogram/component/tau" for a
        histogram's own grid). Every variable carries its series' units and description; the
        Dataset's attributes hold the configuration (TOML)."""
        import xarray as xr

        grids: Dict[str, Any] = {}
        for name, s in sorted(self.observables.items()):
            if s.clock == "tau" and "tau" not in grids and "/" not in name:
                grids["tau"] = s.tau
            if s.clock == "t" and "t" not in grids and name.startswith("t_grid/"):
                grids["t"] = s.time
        variables: Dict[str, Any] = {}
        coords: Dict[str, Any] = {}
        for name, s in sorted(self.observables.items()):
            self._add_series(xr, name, s, grids, variables, coords)
        for name, s in sorted(self.dynamics.items()):
            self._add_series(xr, name, s, {}, variables, coords)
        return xr.Dataset(variables, coords=coords,
                          attrs={"config_toml": self._r.config_toml, "realisations": len(self.realisations)})

    @staticmethod
    def _add_series(xr, name, s, grids, variables, coords) -> None:
        ds = s.to_xarray()
        clock = s.clock if s.clock in ds.dims else None
        shared = clock in grids and _np.array_equal(ds[clock].values, grids[clock])
        renames = {}
        for c in set(ds.coords) | set(ds.dims):
            if c == "realisation" or (shared and c == clock):
                continue
            if shared and clock == "tau" and c in ("time", "step"):
                continue
            renames[c] = f"t/{c}" if shared and clock == "t" and c in ("tau", "step") else f"{name}/{c}"
        ds = ds.rename(renames)
        for c in ds.coords:
            coords.setdefault(c, ds[c].variable)
        attrs = {k: v for k, v in ds.attrs.items() if k in ("units", "description", "components", "clock")}
        if name in coords:  # the observables "time" and "tau" are also the grids' coordinates
            name = name + "/value"
        for var, suffix in (("value", ""), ("error", "/error"), ("count", "/count"),
                            ("value_per_realisation", "/per_realisation")):
            if var in ds:
                v = ds[var]
                variables[name + suffix] = xr.Variable(v.dims, v.values, dict(attrs, **v.attrs))

    def to_pandas(self) -> "pandas.DataFrame":
        """The scalar one-time observables on the tau grid as one pandas.DataFrame indexed by tau:
        a column per observable (the mean) and one per error (<name>_error), with the mean
        time."""
        import pandas as pd

        columns: Dict[str, Any] = {}
        index = None
        for name, s in sorted(self.observables.items()):
            if s.clock != "tau" or s.value.ndim != 1 or "/" in name:
                continue
            if index is None:
                index = s.tau
                columns["time"] = s.time
            if len(s.tau) != len(index) or not _np.array_equal(s.tau, index):
                continue
            columns[name] = s.value
            columns[name + "_error"] = s.error
        return pd.DataFrame(columns, index=pd.Index([] if index is None else index, name="tau"))

    def _repr_html_(self) -> str:
        rows = []
        for kind, group in (("observable", self.observables), ("two-time", self.dynamics)):
            for name, s in sorted(group.items()):
                v = s.datasets.get("value")
                rows.append(f"<tr><td>{kind}</td><td><code>{_html.escape(name)}</code></td>"
                            f"<td>{'' if v is None else v.shape}</td>"
                            f"<td>{_html.escape(str(_text(s.attributes.get('units', ''))))}</td>"
                            f"<td>{_html.escape(str(_text(s.attributes.get('description', ''))))}</td></tr>")
        if self.particles is not None:
            rows.append(f"<tr><td>snapshots</td><td><code>particles/all</code></td>"
                        f"<td>{self.particles.datasets['position/value'].shape}</td><td>length</td>"
                        f"<td>positions and velocities of realisation {self.realisations[0]}</td></tr>")
        try:
            cfg = self.config.to_dict()
            summary = (f"d = {cfg['system']['d']}, N = {cfg['system']['N']}, r = {cfg['production']['r']}, "
                       f"thermostat {cfg.get('thermostat', {}).get('kind', 'none')}")
        except Exception:  # noqa: BLE001 - the summary line is a courtesy
            summary = ""
        source = f" from <code>{_html.escape(self.path)}</code>" if self.path else ""
        return (f"<div><b>haff.Result</b>{source}: {len(self.realisations)} realisations, "
                f"{_html.escape(summary)}<table><tr><th>kind</th><th>name</th><th>value shape</th>"
                f"<th>units</th><th>description</th></tr>{''.join(rows)}</table></div>")

    def __repr__(self) -> str:
        return (f"haff.Result({len(self.realisations)} realisations, observables={sorted(self.observables)}, "
                f"dynamics={sorted(self.dynamics)})")


def check_output_path(path: str, force: bool) -> None:
    """The checks `haff run` makes of -o before it runs: a file name (not a folder) whose folder
    can be written, no existing file unless `force`. Missing folders are created, as the
    command line does. Raises FileExistsError, IsADirectoryError or PermissionError."""
    if not path or path.endswith(_os.sep):
        raise IsADirectoryError(_errno.EISDIR, "the output must name a file", path)
    if _os.path.isdir(path):
        raise IsADirectoryError(_errno.EISDIR, "the output is a folder; name a file in it", path)
    if _os.path.lexists(path) and not force:
        raise FileExistsError(_errno.EEXIST, "the output exists: pass force=True to replace it", path)
    folder = _os.path.dirname(_os.path.abspath(path))
    _os.makedirs(folder, exist_ok=True)
    if not _os.access(folder, _os.W_OK | _os.X_OK):
        raise PermissionError(_errno.EACCES, "the output's folder cannot be written", folder)
