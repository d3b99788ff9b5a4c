"""Progress bars of the long steps (curving, FE, Monte Carlo, time domain, sound, map).

A bar is shown only when asked for and when both stdout and stderr are terminals: in a log
(a pipe or a file) tqdm's ``\\r`` frames are noise. The native long calls take a hook
``f(x)`` (finished work so far); :func:`bar` gives one that moves the bar and calls the
caller's own hook, so a test can stop the work from inside it at a known step.
"""

from __future__ import annotations

import sys
from contextlib import contextmanager


def enabled(progress=True) -> bool:
    """A bar is wanted (``progress`` is True) and would land on a terminal."""
    if progress is not True:
        return False
    try:
        return sys.stdout.isatty() and sys.stderr.isatty()
    except (AttributeError, ValueError):  # a closed or replaced stream
        return False


@contextmanager
def bar(progress, *, total: float, desc: str, unit: str):
    """Yield the native hook for ``progress`` (True: a bar if :func:`enabled`; a callable: the
    caller's hook, called with the finished work; False/None: nothing) or ``None``."""
    user = progress if callable(progress) else None
    show = enabled(progress)
    if not show and user is None:
        yield None
        return
    b = None
    if show:
        from tqdm.auto import tqdm

        b = tqdm(total=total, desc=desc, unit=unit, leave=False,
                 bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.3g}/{total:.3g} {unit} [{elapsed}<{remaining}]")

    def hook(x):
        if b is not None:
            b.update(min(x, total) - b.n)
        if user is not None:
            user(x)

    try:
        yield hook
    finally:
        if b is not None:
            b.close()
