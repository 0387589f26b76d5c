"""The CLI's subcommands, one module each: name -> (help, add_arguments, run)."""

from __future__ import annotations

from app.cli import (
    bench,
    chart,
    compare,
    corpus,
    docs,
    gl_calls,
    listing,
    params,
    probe,
    raytrace,
    render,
    render_all,
    run_window,
    shader,
    snapshot,
    stability,
)

COMMANDS = {
    "list": (listing.HELP, listing.add_arguments, listing.run),
    "render": (render.HELP, render.add_arguments, render.run),
    "run": (run_window.HELP, run_window.add_arguments, run_window.run),
    "compare": (compare.HELP, compare.add_arguments, compare.run),
    "render-all": (render_all.HELP, render_all.add_arguments, render_all.run),
    "raytrace": (
        "ray trace a scene file (TOML) on the GPU or the CPU, or export it to POV-Ray",
        raytrace.add_arguments,
        raytrace.run,
    ),
    "bench": (bench.HELP, bench.add_arguments, bench.run),
    "chart": (chart.HELP, chart.add_arguments, chart.run),
    "stability": (stability.HELP, stability.add_arguments, stability.run),
    "shader": (shader.HELP, shader.add_arguments, shader.run),
    "probe": (probe.HELP, probe.add_arguments, probe.run),
    "docs": (docs.HELP, docs.add_arguments, docs.run),
    "snapshot": (snapshot.HELP, snapshot.add_arguments, snapshot.run),
    "params": (params.HELP, params.add_arguments, params.run),
    "gl-calls": (gl_calls.HELP, gl_calls.add_arguments, gl_calls.run),
    "corpus": (corpus.HELP, corpus.add_arguments, corpus.run),
}
