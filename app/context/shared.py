"""One context for many renders: moderngl's standalone EGL context keeps about 39 KB of the process
each time one is made and released (measured by `stability --stress`: 1,000 cycles), and a
headless render of ours about 53 KB. Commands that render many pictures in one process (render-all,
docs, the stress row) open their contexts inside `shared_contexts()`: `open_core` then hands out one
context per backend and `release` leaves it open until the scope ends. Each render still makes and
frees its own GL objects on it, as the window does when it switches scenes on its one context."""

from __future__ import annotations

from collections.abc import Callable
from contextlib import contextmanager

from app.context import CoreContext

_scopes = 0
_kept: dict[str, CoreContext] = {}


@contextmanager
def shared_contexts():
    """Inside the block every `open_core(backend)` of one backend is the same context."""
    global _scopes
    _scopes += 1
    try:
        yield
    finally:
        _scopes -= 1
        if _scopes == 0:
            kept = list(_kept.values())
            _kept.clear()
            for core in reversed(kept):
                core.release()


def sharing() -> bool:
    return _scopes > 0


def lend(backend: str, open_new: Callable[[], CoreContext]) -> CoreContext:
    """The scope's context for `backend` (made on first use, current again on each later one),
    wrapped so that its `release` does nothing: the scope releases it."""
    core = _kept.get(backend)
    if core is None:
        core = _kept[backend] = open_new()
    else:
        core.make_current()
    return CoreContext(
        ctx=core.ctx,
        get_proc_address=core.get_proc_address,
        backend=core.backend,
        make_current=core.make_current,
    )
