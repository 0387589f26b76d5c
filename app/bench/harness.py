"""The benchmark harness: compared methods measured side by side in one process, medians with
min–max, ratios to the reference, JSON in `out/bench-<suite>.json`.

A method is a callable drawing one frame; `finish` is called before every clock read so the
GPU's queued work is inside the measurement (ctx.finish / glFinish).

The schema every suite writes (charts and the README's tables read it):
`{"machine": {"renderer": …, "cpus": …, …}, "rows": [{"name": …, "reference": METHOD,
"ms": {METHOD: median, …}, "ms_min": {…}, "ms_max": {…}, "ratio": ms of ours / ms of the reference,
…extra fields of the suite}]}` — `row` builds a row, `write_suite` the file."""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from collections.abc import Callable


def measure(
    frame: Callable[[], None], finish: Callable[[], None], repeats: int = 20, warmup: int = 3
) -> list[float]:
    """Milliseconds per call of `frame`, each timed from a finished pipeline to a finished pipeline."""
    for _ in range(warmup):
        frame()
    finish()
    samples = []
    for _ in range(repeats):
        started = time.perf_counter()
        frame()
        finish()
        samples.append((time.perf_counter() - started) * 1000.0)
    return samples


def row(name: str, reference: str, samples: dict[str, list[float]], **extra) -> dict:
    """One benchmark row; `ratio` is ours (the first method that is not the reference) over the reference."""
    ms = {method: statistics.median(values) for method, values in samples.items()}
    ours = next((m for m in samples if m != reference), reference)
    result = {
        "name": name,
        "reference": reference,
        "ms": ms,
        "ms_min": {method: min(values) for method, values in samples.items()},
        "ms_max": {method: max(values) for method, values in samples.items()},
        "ratio": ms[ours] / ms[reference] if ms[reference] > 0 else float("nan"),
    }
    result.update(extra)
    return result


def machine(renderer: str = "") -> dict:
    return {
        "renderer": renderer,
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
    }


def write_suite(suite: str, rows: list[dict], renderer: str = "", folder: str = "out", **extra) -> str:
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, f"bench-{suite}.json")
    document = {"machine": machine(renderer), "rows": rows, **extra}
    temporary = path + ".partial"
    with open(temporary, "w") as handle:
        json.dump(document, handle, indent=2)
    os.replace(temporary, path)
    return path


def table(rows: list[dict]) -> str:
    """A Markdown table: name, each method's median (min–max) ms, and the ratio."""
    methods: list[str] = []
    for r in rows:
        methods += [m for m in r["ms"] if m not in methods]
    header = "| case | " + " | ".join(f"{m} ms" for m in methods) + " | ratio |"
    lines = [header, "|" + "---|" * (len(methods) + 2)]
    for r in rows:
        cells = []
        for m in methods:
            if m in r["ms"]:
                cells.append(f"{r['ms'][m]:.2f} ({r['ms_min'][m]:.2f}–{r['ms_max'][m]:.2f})")
            else:
                cells.append("—")
        lines.append(f"| {r['name']} | " + " | ".join(cells) + f" | {r['ratio']:.2f} |")
    return "\n".join(lines)
