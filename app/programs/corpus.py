"""A corpus of GLUT programs nobody here wrote, run headless on both pipelines.

For each program: does it run on the emulation, do frames 1 and 30 match Mesa's (at least 99.5 % of
pixels within 2/255 on every channel), and which call stops it where one does. Each program runs in
a process of its own (`python -m app.programs.corpus FILE`), so one that crashes its GL library,
hangs, or leaves state behind costs only its own row."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

MATCH_NEEDED = 0.995
FRAMES = (1, 30)
PER_PROGRAM_S = 120  # 30 frames on both pipelines take seconds; longer is a program that waits

# PyPI's pyopengl-demo 3.1.1: the 29 programs that run on PyOpenGL + freeglut.
PYOPENGL_DEMO = (
    [f"redbook/{n}.py" for n in "cube double drawf fog hello lines movelight scene smooth teapots".split()]
    + [f"GLUT/{n}.py" for n in "gears glutplane gluttimerfunc_testCase molehill shader_test".split()]
    + [f"NeHe/lesson{n}.py" for n in "1 2 3 4 5 6 6-multi 11 12 13".split()]
    + [f"proesch/simple/{n}.py" for n in "simpleAnimation simpleInteraction simpleQuad".split()]
    + ["proesch/colorCube/colorCube.py"]
)
DEMO_PACKAGE = "pyopengl-demo==3.1.1"
DEMO_NEEDS = ("six",)  # imported by several of its programs, not declared by the package


def download(cache: Path) -> Path:
    """pyopengl-demo (and what its programs import) installed into `cache` with pip, once; returns
    the folder holding its programs."""
    target = cache / "pyopengl-demo-3.1.1"
    programs = target / "OpenGL_Demo"
    if not programs.is_dir():
        command = [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(target)]
        subprocess.run([*command, DEMO_PACKAGE, *DEMO_NEEDS], check=True)
    return programs


def programs_in(folder: Path) -> list[Path]:
    from app.glut.program_scene import is_glut_program

    found = []
    for path in sorted(folder.rglob("*.py")):
        try:
            if is_glut_program(path.read_text(encoding="utf-8", errors="replace")):
                found.append(path)
        except OSError:
            continue
    return found


def run_all(programs: list[Path], root: Path, extra_path: list[str] = (), progress=print) -> list[dict]:
    rows = []
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([*extra_path, os.environ.get("PYTHONPATH", "")]))
    for number, path in enumerate(programs, 1):
        name = path.relative_to(root).as_posix()
        progress(f"[{number}/{len(programs)}] {name}")
        try:
            done = subprocess.run(
                [sys.executable, "-m", "app.programs.corpus", str(path)],
                capture_output=True,
                text=True,
                timeout=PER_PROGRAM_S,
                env=env,
                cwd=str(Path(__file__).resolve().parents[2]),
            )
            lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
            row = json.loads(lines[-1]) if lines else {"error": _last_line(done.stderr) or "no result"}
        except subprocess.TimeoutExpired:
            row = {"error": f"did not finish in {PER_PROGRAM_S} s"}
        rows.append({"program": name, **row})
    return rows


def _last_line(text: str) -> str:
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return lines[-1].strip() if lines else ""


def measure(path: Path) -> dict:
    """One program: frames 1 and 30 on both pipelines, the match of each pair, the shader count."""
    from app.glut.errors import ProgramError
    from app.glut.program_scene import program_scene_class
    from app.oracle.compare import compare_images
    from app.oracle.virtual_display import virtual_display
    from app.programs.frames import render_frames

    cls = program_scene_class(path)
    result: dict = {"size": list(cls.size)}
    pictures: dict = {}
    shaders = []
    for fixed_function in ("emulated", "native"):
        kept = pictures[fixed_function] = {}
        try:
            with virtual_display():
                render_frames(
                    cls(),
                    cls.size,
                    fixed_function=fixed_function,
                    frames=max(FRAMES),
                    on_frame=lambda n, image, kept=kept: kept.__setitem__(n, image) if n in FRAMES else None,
                    inspect=(lambda gl: shaders.append(len(gl.generated_shaders())))
                    if fixed_function == "emulated"
                    else None,
                )
        except NotImplementedError as exc:
            result[f"{fixed_function}_missing"] = str(exc)
        except ProgramError as exc:
            result[f"{fixed_function}_error"] = str(exc)
        except Exception as exc:  # the row says what went wrong; the corpus goes on
            result[f"{fixed_function}_error"] = f"{type(exc).__name__}: {exc}"
    for key, text in list(result.items()):  # the program's folder is the table's, not this machine's
        if isinstance(text, str):
            result[key] = text.replace(f"{path.parent}/", "").replace(f"{path.resolve().parent}/", "")
    result["runs_emulated"] = len(pictures["emulated"]) == len(FRAMES)
    result["shader_variants"] = shaders[0] if shaders else None
    for frame in FRAMES:
        if frame in pictures["emulated"] and frame in pictures["native"]:
            result[f"frame{frame}"] = compare_images(pictures["emulated"][frame], pictures["native"][frame])[
                "match"
            ]
    return result


def verdict(row: dict, frame: int) -> str:
    value = row.get(f"frame{frame}")
    if value is None:
        return "—"
    return f"{'✓' if value >= MATCH_NEEDED else '✗'} {value:.2%}"


def stopped_by(row: dict) -> str:
    from app.glut.session import GL_CALLS_HINT

    for key in ("emulated_missing", "emulated_error", "error", "native_missing", "native_error"):
        if row.get(key):
            text = row[key].replace(f"; {GL_CALLS_HINT}", "").replace("|", "\\|").replace("\n", " ")
            if key == "emulated_error" and row.get("native_error") == row[key]:
                text += " (on Mesa too)"
            where = "native: " if key.startswith("native") else ""
            return where + (text if len(text) <= 110 else text[:107] + "…")
    return ""


def markdown(rows: list[dict]) -> str:
    lines = [
        "| program | runs emulated | frame 1 matches | frame 30 matches | first missing call / error |",
        "| --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        runs = "yes" if row.get("runs_emulated") else "no"
        lines.append(
            f"| `{row['program']}` | {runs} | {verdict(row, 1)} | {verdict(row, 30)} | {stopped_by(row)} |"
        )
    both = [r for r in rows if all((r.get(f"frame{f}") or 0) >= MATCH_NEEDED for f in FRAMES)]
    runs = [r for r in rows if r.get("runs_emulated")]
    variants = sum(r.get("shader_variants") or 0 for r in rows)
    lines.append("")
    lines.append(
        f"{len(runs)} of {len(rows)} run on the emulation; {len(both)} match Mesa on frames 1 and 30 "
        f"(≥ {MATCH_NEEDED:.1%} of pixels within 2/255); {variants} shader variants compiled in all."
    )
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    from app.oracle.pyopengl_platform import choose_osmesa

    choose_osmesa()
    print(json.dumps(measure(Path(argv[0]))), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
