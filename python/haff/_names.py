"""KeyErrors that name the nearest known name, as the command line does for a misspelt
subcommand (edit distance)."""
from __future__ import annotations

from typing import Iterable, Optional


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance (insertions, deletions, substitutions), case folded."""
    a, b = a.lower(), b.lower()
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        diagonal, row[0] = row[0], i
        for j, cb in enumerate(b, 1):
            diagonal, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, diagonal + (ca != cb))
    return row[-1]


def nearest(word: str, names: Iterable[str]) -> Optional[str]:
    """The name nearest to `word` (the first of equally near ones); None when there are none."""
    best = None
    for name in names:
        if best is None or edit_distance(word, name) < edit_distance(word, best):
            best = name
    return best


class SuggestingKeyError(KeyError):
    """A KeyError whose message is shown as written (KeyError would quote it)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


def key_error(key: str, names: Iterable[str], what: str) -> KeyError:
    """KeyError for `key`, not a `what`: names the nearest of `names` and lists them."""
    names = sorted(names)
    guess = nearest(key, names)
    hint = f"; did you mean {guess!r}?" if guess is not None else ""
    return SuggestingKeyError(f"{key!r} is not a {what}{hint} Known: {', '.join(names)}")


class NamedDict(dict):
    """A dict whose missing keys raise a KeyError naming the nearest key."""

    def __init__(self, items, what: str) -> None:
        super().__init__(items)
        self._what = what

    def __missing__(self, key):
        raise key_error(str(key), self.keys(), self._what)
