"""A program drawing the same frame again does not fault its memory in again every frame: Mesa's
per-frame megabyte for the emulation's joined sphere draws stays mapped (app/gl/heap_top.py). Run in
a process of its own, where the freed memory sits at the heap's top as in a student's program."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]  # the repository, where `app` imports from
CHILD = """
import resource
from app.bench import fragments as F
from app.scene.offscreen import open_headless
setup, frame = F.cases()["9 lit gluSphere 24x16 in GL_LINEAR fog"]
with open_headless(F.SIZE, fixed_function="emulated") as gl:
    setup(gl)
    for _ in range(10):
        frame(gl)
    gl.glFinish()
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    for _ in range(60):
        frame(gl)
        gl.glFinish()
    print((resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before) / 60)
    assert gl.glGetError() == 0
"""


def test_repeated_frames_do_not_fault_pages_in_again():
    done = subprocess.run(
        [sys.executable, "-c", CHILD], capture_output=True, text=True, timeout=120, cwd=ROOT
    )
    assert done.returncode == 0, done.stderr
    faults = float(done.stdout.split()[-1])
    assert faults < 20, f"{faults:.0f} page faults a frame (about 240 when the heap is trimmed each frame)"
