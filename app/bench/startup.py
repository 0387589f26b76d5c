"""`bench startup`: the cold start — what the application's own imports add to the libraries it
stands on, both measured in one process.

Each sample is a fresh interpreter that imports the floor (numpy, moderngl, Pillow and glfw), then a
part of the application, reading the clock before, between and after: `floor` is the first span,
`application` the second, what the application adds on top of the floor (target TARGET_ON_TOP_MS).
Both spans of a sample run back to back in the same process, so a busy moment of a shared machine
falls on both; `cpu_ms` gives the same spans in CPU time (`time.process_time`), which other work on
the machine disturbs less than the wall clock. The interpreter's own start is in neither.

The children keep their bytecode in a temporary folder of their own (PYTHONPYCACHEPREFIX), written by
the warm-up runs: a cold start of an installed application reads compiled bytecode, whatever
PYTHONDONTWRITEBYTECODE says in the shell that runs the benchmark, and the checkout is left as it was.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile

from app.bench.harness import row

FLOOR = "import numpy, moderngl, PIL.Image, glfw"
CASES = {
    # The library a script or a test uses: a headless context and the emulation drawing into it.
    "the emulation (app.scene.headless, app.gl.emulator, app.context)": (
        "import app.scene.headless, app.gl.emulator, app.context.egl, app.context.osmesa"
    ),
    # What `python -m app render SCENE` has imported before its first GL call.
    "the command line with every scene (app.cli.main, scenes)": (
        "import app.cli.main, app.scene.headless, app.gl.emulator, app.context.egl, app.context.osmesa; "
        "import scenes; scenes.all_scenes()"
    ),
}
TARGET_ON_TOP_MS = 150.0
REPEATS = 15
WARMUP = 2  # the first runs write the bytecode and fill the OS's file cache

# One sample: the two spans in ms, wall clock then CPU time, as JSON on stdout.
PROBE = """import time
w0, c0 = time.perf_counter(), time.process_time()
{floor}
w1, c1 = time.perf_counter(), time.process_time()
{application}
w2, c2 = time.perf_counter(), time.process_time()
import json
print(json.dumps([(w1 - w0) * 1e3, (w2 - w1) * 1e3, (c1 - c0) * 1e3, (c2 - c1) * 1e3]))
"""


def sample(application: str, env: dict) -> list[float]:
    """[floor ms, application ms, floor CPU ms, application CPU ms] of one fresh interpreter."""
    code = PROBE.format(floor=FLOOR, application=application)
    done = subprocess.run([sys.executable, "-c", code], check=True, env=env, capture_output=True, text=True)
    return json.loads(done.stdout)


def bench_startup(repeats: int = REPEATS, warmup: int = WARMUP, cases=None) -> list[dict]:
    rows = []
    with tempfile.TemporaryDirectory(prefix="datorgrafik-bytecode-") as bytecode:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = bytecode
        for name, application in (cases or CASES).items():
            samples = [sample(application, env) for _ in range(warmup + repeats)][warmup:]
            wall = {"floor": [s[0] for s in samples], "application": [s[1] for s in samples]}
            cpu = {"floor": [s[2] for s in samples], "application": [s[3] for s in samples]}
            result = row(name, "floor", wall, imports=application)
            result["cpu_ms"] = {method: statistics.median(values) for method, values in cpu.items()}
            result["target_on_top_ms"] = TARGET_ON_TOP_MS
            result["meets_target"] = result["ms"]["application"] <= TARGET_ON_TOP_MS
            rows.append(result)
    return rows
