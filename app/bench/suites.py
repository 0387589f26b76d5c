"""The benchmark suites by name, and running one into out/bench-<suite>.json.

Suites live in modules written by different people at different times, so the table names each by
import path and loads it only when asked: a suite whose module is not there yet is reported as
unavailable in one line instead of a traceback. A suite function returns its rows (a list), or a
dict with "rows" and any extra top-level fields; `run_suite` adds the machine and writes the JSON.
The `bench` command and the charts (which run a missing suite) both start suites here.
"""

from __future__ import annotations

import importlib

SUITES = {
    "raster": "app.bench.raster:bench_raster",
    "lighting": "app.bench.lighting:bench_lighting",
    "shading": "app.bench.shading:bench_shading",
    "raytrace": "app.bench.raytrace:bench_raytrace",
    "viewer": "app.bench.viewer:bench_viewer",
    "scenes": "app.bench.scenes:bench_scenes",
    "startup": "app.bench.startup:bench_startup",
    "geometry": "app.bench.geometry:bench_geometry",
    "fragments": "app.bench.fragments:bench_fragments",
}


class Unavailable(Exception):
    """The suite's module or function does not exist (yet)."""


def load(suite: str):
    """The suite's function, imported now; Unavailable when its module or function is missing."""
    module_name, _, function_name = SUITES[suite].partition(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        # Only the suite's own module missing means "not written yet"; a missing dependency inside it
        # is a real error and propagates.
        if exc.name and (module_name == exc.name or module_name.startswith(exc.name + ".")):
            raise Unavailable(
                f"suite {suite!r} is unavailable: module {module_name} does not exist yet"
            ) from None
        raise
    function = getattr(module, function_name, None)
    if function is None:
        raise Unavailable(f"suite {suite!r} is unavailable: {module_name} has no {function_name}()")
    return function


def renderer() -> str:
    """The GL renderer string the emulation runs on (what the timings depend on)."""
    from app.scene.offscreen import open_headless

    with open_headless((1, 1)) as gl:
        return str(gl.ctx.info.get("GL_RENDERER", ""))


def run_suite(suite: str, folder: str = "out") -> tuple[str, list[dict]]:
    """Run one suite and write its JSON; returns (path, rows)."""
    from app.bench.harness import write_suite

    result = load(suite)()
    if isinstance(result, dict):
        rows, extra = result.get("rows", []), {k: v for k, v in result.items() if k != "rows"}
    else:
        rows, extra = list(result), {}
    return write_suite(suite, rows, renderer(), folder=folder, **extra), rows
