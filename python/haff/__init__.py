"""haff from Python: granular-gas simulations (EDMD and DSMC), kinetic theory and validation,
through the same C++ library as the command-line tool ``haff``::

    import haff
    cfg = haff.example("free_cooling_quick")     # data/configs/free_cooling_quick.toml
    cfg.set("production.r", 0.85)
    result = haff.run(cfg, threads=2, progress=True, output="run.h5")   # the file `haff run` writes
    T = result.observables["temperature"]          # T.tau, T.value, T.error, T.value_per_realisation
    T.to_xarray(), result.to_pandas()              # labelled: dims tau (or t), realisation
    again = haff.read("run.h5")                    # the same Result from the file
    haff.theory.haff(config=cfg, tau=T.tau)["T"]   # Haff's law for this run's gas, r and T0
    haff.plot.temperature(result)                  # T/T0 against the theory, with error bands
    checks = haff.validate(tier="quick")

docs/python.md describes the module; docs/config.md the configuration keys; docs/output.md the
layout of results.
"""
from __future__ import annotations

import numbers as _numbers
import os as _os
from typing import Any, Callable, Dict, Mapping, Optional, Union

from . import _haff
from . import theory
from .config import Config, ConfigError
from .result import Result, Series, check_output_path as _check_output_path
from .validation import Checks, validate
from ._progress import reporter as _reporter
from . import plot

__all__ = ["Config", "ConfigError", "Result", "Series", "Checks", "run", "read", "validate", "theory", "plot",
           "example", "__version__"]
__version__ = _haff.version

PathLike = Union[str, "_os.PathLike[str]"]


def run(config: Union[Config, Mapping[str, Any], PathLike], *, threads: Optional[int] = None,
        progress: Union[bool, Callable[[Dict[str, Any]], Any], None] = False, progress_interval: float = 0.5,
        output: Optional[PathLike] = None, force: bool = False) -> Result:
    """Runs the ensemble of `config` (haff.Config, a dict of TOML tables, or a path to a TOML
    file) through the same library code as ``haff run`` and returns a haff.Result.

    threads: ensemble threads, as ``--set ensemble.threads=K`` (None: the configuration's;
    0: one per hardware thread); the results do not depend on it. progress: True for a tqdm bar
    (a widget in Jupyter, text on stderr elsewhere), or a callable receiving a dict (fraction,
    finished, realisations, running, eta_s, collisions_per_s, ...) every `progress_interval`
    seconds. output: also write the result file there (as ``haff run -o``); its path is checked
    before the run (FileExistsError unless force=True, IsADirectoryError, PermissionError), so
    that a finished run is never lost to a bad path. No checkpoints are written.

    The configuration, with every set() on it, is checked before anything runs (haff.ConfigError
    naming each bad key). Ctrl-C (KeyboardInterrupt) stops every running realisation at its next
    chunk of events and re-raises; an exception raised by the progress callback stops the run the
    same way.
    """
    if isinstance(config, Mapping):
        config = Config(config)
    elif isinstance(config, (str, _os.PathLike)):
        config = Config.from_toml(config)
    elif not isinstance(config, Config):
        raise TypeError("config must be a haff.Config, a dict of TOML tables, or a path to a TOML file")
    if threads is not None:
        # int() would take 1.5 as 1 without a word.
        if isinstance(threads, bool) or not isinstance(threads, _numbers.Integral):
            raise TypeError(f"threads must be an integer (0: one per hardware thread), not {threads!r}")
        config = config.copy().set("ensemble.threads", int(threads))
    config.check()
    if output is not None:
        output = _os.fspath(output)
        _check_output_path(output, force)
    report = _reporter(progress, config["ensemble.realisations"])
    finished = False
    try:
        native = _haff.run(config._c, None if progress in (None, False) else report,
                           float(progress_interval), "haff.run")
        finished = True
    finally:
        report.close(finished)
    result = Result(native)
    if output is not None:
        result.write(output, force=force)
    return result


def example(name: str) -> Config:
    """The example configuration `name` (e.g. "free_cooling_quick"), one of the files haff
    ships in share/haff/configs (the source tree's data/configs/); KeyError naming the nearest
    one for an unknown name."""
    from ._names import key_error
    from ._share import share_path
    folder = share_path("configs")
    names = sorted(f[:-5] for f in _os.listdir(folder) if f.endswith(".toml"))
    if name not in names:
        raise key_error(name, names, "example configuration")
    return Config.from_toml(_os.path.join(folder, name + ".toml"))


def read(path: PathLike) -> Result:
    """The haff.Result of a result file written by ``haff run`` (or Result.write): the same
    object haff.run returns, so that result.write(path2) writes the same datasets again. The
    file must hold the per-realisation records (output.per_realisation = true, the default);
    FileNotFoundError when there is no such file."""
    import errno
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise FileNotFoundError(errno.ENOENT, "no such result file", path)
    return Result(_haff.read(path))
