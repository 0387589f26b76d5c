"""Draws docs/emulation-pipeline.png, the stages of the GL 1.x emulation (app/gl/emulator.py composes
them) and what flows between them. Run: .venv/bin/python docs/emulation_pipeline.py"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

OUT = Path(__file__).with_name("emulation-pipeline.png")
# name: (x, y, width, height, label, file, colour); coordinates in a 16 x 10 field.
STAGES = {
    "entry": (
        0.3,
        7.6,
        3.6,
        1.6,
        "entry points",
        "state_calls.py, matrix_calls.py,\nlighting_calls.py, raster.py, ...\nentry_points.py (spellings)",
        "#dde6f5",
    ),
    "seam": (
        0.3,
        5.2,
        3.6,
        1.4,
        "command seam",
        "commands.py: run, record\nor run outside the list",
        "#dde6f5",
    ),
    "state": (
        0.3,
        2.6,
        3.6,
        1.6,
        "GL state",
        "state.py, lighting_state.py,\nmatrix_stack.py, pixel_store.py",
        "#eeeeee",
    ),
    "current": (4.7, 8.0, 3.2, 1.0, "current attributes", "current.py", "#e3f1df"),
    "assembly": (4.7, 5.9, 3.2, 1.2, "primitive assembly", "assembly.py, primitives.py", "#e3f1df"),
    "batch": (4.7, 3.2, 3.2, 1.4, "batch (sink)", "draw_batch.py, batch.py,\nvertex_stream.py", "#e3f1df"),
    "lists": (8.6, 5.6, 3.2, 1.5, "display lists (sink)", "display_lists.py:\ncompile, play", "#fbe9d0"),
    "meshes": (
        12.5,
        8.0,
        3.2,
        1.2,
        "GLUT meshes",
        "glutSolid*, glutWire*:\nmeshes.py, hidden_faces.py",
        "#fbe9d0",
    ),
    "draw": (8.6, 2.6, 3.2, 2.0, "draw", "drawing.py: program,\nfragment state, polygon modes", "#f5dde6"),
    "selection": (
        12.5,
        4.0,
        3.2,
        1.4,
        "program selection",
        "shader_key.py → key,\nprogram_selection.py,\nprograms.py",
        "#f5dde6",
    ),
    "uniforms": (12.5, 2.2, 3.2, 1.2, "uniforms", "lighting_uniforms.py", "#f5dde6"),
    "pixels": (4.7, 0.6, 3.2, 1.4, "pixel rectangles", "pixel_rectangles.py", "#e8e0f3"),
    "framebuffer": (8.6, 0.4, 3.2, 1.2, "framebuffer", "framebuffer.py", "#eeeeee"),
    "glsl": (12.5, 6.1, 3.2, 1.1, "shaders/fixed_function.glsl", "one #if block a feature", "#ffffff"),
    "render_mode": (
        0.3,
        0.4,
        3.6,
        1.5,
        "render mode (sink)",
        "GL_SELECT, GL_FEEDBACK on the CPU:\nrender_mode_pipeline.py",
        "#e8e0f3",
    ),
}
# (from, to, label, from point, to point, label offset): points are sides (n, s, e, w) or (dx, dy)
# fractions of the box.
ARROWS = [
    ("entry", "seam", "glEnable, glLight, glTranslate, ...", "s", "n", (0.0, 0.0)),
    ("seam", "state", "runs", "s", "n", (0.25, 0.0)),
    ("seam", "lists", "records (while compiling)", (1.0, 0.2), (0.0, 0.07), (-1.25, -0.5)),
    ("entry", "current", "glColor, glNormal", (1.0, 0.85), "w", (0.0, 0.05)),
    ("entry", "assembly", "glBegin, glVertex, glEnd", (1.0, 0.55), "w", (0.2, 0.1)),
    ("current", "assembly", "attributes per vertex", "s", "n", (0.95, -0.1)),
    ("assembly", "batch", "primitives", "s", "n", (0.5, 0.0)),
    ("assembly", "lists", "primitives (compiling)", "e", (0.0, 0.75), (0.0, 0.1)),
    ("batch", "draw", "one draw a flush", "e", (0.0, 0.75), (0.0, 0.2)),
    ("lists", "draw", "glCallList", "s", "n", (0.45, 0.0)),
    ("meshes", "draw", "", (0.0, 0.0), (0.95, 1.0), (0.0, 0.0)),
    ("draw", "selection", "state + shape", (1.0, 0.8), "w", (-0.1, 0.2)),
    ("selection", "glsl", "#defines", "n", "s", (0.5, -0.05)),
    ("draw", "uniforms", "values", (1.0, 0.3), "w", (0.0, -0.35)),
    ("draw", "framebuffer", "", "s", "n", (0.0, 0.0)),
    ("entry", "pixels", "glDrawPixels, glCopyPixels, glReadPixels", (0.9, 0.0), "w", (2.2, -2.0)),
    ("pixels", "framebuffer", "", "e", "w", (0.0, 0.0)),
    ("batch", "render_mode", "outside GL_RENDER", (0.0, 0.2), (0.8, 1.0), (0.4, -0.6)),
]


def anchor(name: str, point) -> tuple[float, float]:
    x, y, w, h = STAGES[name][:4]
    fx, fy = {"n": (0.5, 1.0), "s": (0.5, 0.0), "e": (1.0, 0.5), "w": (0.0, 0.5)}.get(point, point)
    return x + fx * w, y + fy * h


def main() -> None:
    fig, ax = plt.subplots(figsize=(16, 10), dpi=80)
    ax.set_xlim(0, 16)
    ax.set_ylim(0, 10)
    ax.axis("off")
    for x, y, w, h, label, files, colour in STAGES.values():
        ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.05", fc=colour, ec="#444444"))
        ax.text(x + w / 2, y + h - 0.3, label, ha="center", va="top", fontsize=12, weight="bold")
        ax.text(x + w / 2, y + h / 2 - 0.25, files, ha="center", va="center", fontsize=9, family="monospace")
    for start, end, label, out_point, in_point, (dx, dy) in ARROWS:
        (x0, y0), (x1, y1) = anchor(start, out_point), anchor(end, in_point)
        ax.annotate("", (x1, y1), (x0, y0), arrowprops={"arrowstyle": "->", "lw": 1.4, "color": "#333333"})
        if label:
            ax.text(
                (x0 + x1) / 2 + dx, (y0 + y1) / 2 + 0.12 + dy, label, ha="center", fontsize=9, color="#333333"
            )
    ax.text(0.3, 9.65, "app/gl: the GL 1.x emulation as stages (composed in app/gl/emulator.py)", fontsize=14)
    fig.savefig(OUT, bbox_inches="tight")
    print(OUT)


if __name__ == "__main__":
    main()
