"""The benchmark JSON a chart reads, produced by running its suite when the file is missing."""

from __future__ import annotations

import json
import os


def suite_path(suite: str, folder: str = "out") -> str:
    return os.path.join(folder, f"bench-{suite}.json")


def load(suite: str, folder: str = "out", regenerate: bool = True) -> dict | None:
    """out/bench-<suite>.json as a dict; when missing, run the suite (if it exists) and write it."""
    path = suite_path(suite, folder)
    if not os.path.exists(path) and regenerate:
        from app.bench.suites import Unavailable, run_suite

        try:
            run_suite(suite, folder)
        except Unavailable:
            return None
    if not os.path.exists(path):
        return None
    with open(path) as handle:
        return json.load(handle)


def chart_from_suite(suite: str, name: str, chart, out: str, docs: str | None, folder: str = "out") -> dict:
    """{name: the saved PNG paths} of `chart(document)` for out/bench-<suite>.json, or {name: why not}
    when the suite has not been run (these suites take too long to run for a chart)."""
    from app.charts import save

    path = suite_path(suite, folder)
    if not os.path.exists(path):
        return {name: f"{path} does not exist (run `bench {suite}`)"}
    return {name: save(chart(load(suite, folder, regenerate=False)), name, out, docs)}


def title(figure, document: dict, text: str) -> None:
    """The figure's title: what it shows and the renderer that measured it."""
    renderer = document.get("machine", {}).get("renderer", "")
    figure.suptitle(f"{text} ({renderer})", fontsize=10)
