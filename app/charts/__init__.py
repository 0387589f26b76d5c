"""`chart`: every chart regenerated from the benchmark JSON the suites write (run when missing).

Charts are drawn with matplotlib's object API on an Agg canvas (no pyplot, so no global figure
state), saved as PNG under `out/charts/` and copied to `docs/charts/` for the README.
"""

from __future__ import annotations

import os
import shutil


def save(figure, name: str, out: str = "out/charts", docs: str | None = "docs/charts") -> list[str]:
    """Write `figure` as NAME.png into `out` (and a copy into `docs`); returns the paths."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(figure)
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, f"{name}.png")
    temporary = path + ".partial.png"
    figure.savefig(temporary, dpi=110)
    os.replace(temporary, path)
    paths = [path]
    if docs:
        os.makedirs(docs, exist_ok=True)
        copy = os.path.join(docs, f"{name}.png")
        shutil.copyfile(path, copy)
        paths.append(copy)
    return paths


def all_charts(out: str = "out/charts", docs: str | None = "docs/charts", bench_folder: str = "out") -> dict:
    """Every chart; {name: [paths]} plus {name: reason} for charts whose data is unavailable."""
    from app.charts import emulation, lighting, raytrace, raytrace_accuracy, shading, unproject

    made: dict = {}
    made.update(shading.charts(out, docs, bench_folder))
    made.update(emulation.charts(out, docs, bench_folder))
    made.update(lighting.charts(out, docs, bench_folder))
    made.update(raytrace.charts(out, docs, bench_folder))
    made.update(raytrace_accuracy.charts(out, docs))
    made.update(unproject.charts(out, docs))
    return made
