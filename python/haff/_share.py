"""Where the package finds the files haff ships besides its code (the validation scenarios, the
example configurations, the plotting scripts): the share/haff folder of the command-line tool
(app/commands/share_dir.hpp), wherever this package was put."""
import os as _os

_HERE = _os.path.dirname(_os.path.abspath(__file__))
_CANDIDATES = (
    _os.path.join(_HERE, "share"),  # `pip install .`: the wheel carries a copy inside the package
    _os.path.join(_HERE, _os.pardir, _os.pardir, "share", "haff"),  # the build tree: build/python/haff
    _os.path.join(_HERE, _os.pardir, _os.pardir, _os.pardir, _os.pardir, "share", "haff"),  # P/lib/python3/dist-packages
)


def share_dir():
    """The first of the candidate folders that holds scenarios/; FileNotFoundError naming them
    all when none does."""
    for c in _CANDIDATES:
        if _os.path.isdir(_os.path.join(c, "scenarios")):
            return _os.path.normpath(c)
    raise FileNotFoundError("haff's shared files (scenarios/, configs/, scripts/) are in none of "
                            + ", ".join(_os.path.normpath(c) for c in _CANDIDATES))


def share_path(*parts):
    """share_dir() joined with `parts`."""
    return _os.path.join(share_dir(), *parts)
