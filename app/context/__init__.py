"""Where GL contexts come from: one module per backend, as moderngl-window lays them out.

`open_core(backend)` returns a `CoreContext` (a moderngl context plus the driver's
`get_proc_address`, which the emulation uses for the few calls moderngl does not expose).
`auto` tries EGL, then OSMesa, then a hidden glfw window (the path a desktop takes).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import moderngl

BACKENDS = ("auto", "egl", "osmesa", "glfw")


@dataclass
class CoreContext:
    """A core-profile context: moderngl for nearly everything, raw entry points for the rest."""

    ctx: moderngl.Context
    get_proc_address: Callable[[str], int]
    backend: str
    make_current: Callable[[], None] = lambda: None
    _release: Callable[[], None] = field(default=lambda: None, repr=False)

    def release(self) -> None:
        self._release()


class BackendUnavailable(RuntimeError):
    """The requested backend cannot create a context on this machine."""


def open_core(backend: str = "auto") -> CoreContext:
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; accepted: {', '.join(BACKENDS)}")
    from app.context import shared

    if shared.sharing():  # inside shared_contexts(): one context per backend (app/context/shared.py)
        return shared.lend(backend, lambda: _open_core(backend))
    return _open_core(backend)


def _open_core(backend: str) -> CoreContext:
    if backend == "auto":
        failures = []
        for candidate in ("egl", "osmesa", "glfw"):
            try:
                return open_core(candidate)
            except BackendUnavailable as exc:
                failures.append(f"{candidate}: {exc}")
        raise BackendUnavailable("no headless backend works: " + "; ".join(failures))
    if backend == "egl":
        from app.context.egl import open_egl

        return open_egl()
    if backend == "osmesa":
        from app.context.osmesa import open_osmesa

        return open_osmesa()
    from app.context.window import open_hidden_window

    return open_hidden_window()
