"""One-line answers to a misspelt name: the nearest valid one, as Python's own "did you mean" does."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def nearest(name: str, choices: Iterable[str]) -> str | None:
    """The choice ``name`` most likely meant: the same but for case, else the closest spelling (or None)."""
    options = [str(c) for c in choices]
    same = next((c for c in options if c.lower() == str(name).lower()), None)
    if same is not None:
        return same
    close = difflib.get_close_matches(str(name), options, n=1, cutoff=0.6)
    return close[0] if close else None


def did_you_mean(name: str, choices: Iterable[str]) -> str:
    """ " did you mean 'x'?" for the nearest choice, or "" where none is near."""
    found = nearest(name, choices)
    return f" did you mean {found!r}?" if found is not None else ""
