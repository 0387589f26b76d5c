"""An X display for freeglut (the native oracle's GLUT solids) where there is none: Xvfb on a free
display number, for as long as the `with` block lasts. With DISPLAY already set, nothing happens."""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from contextlib import contextmanager


def _free_display_number(first: int = 91, last: int = 160) -> int:
    for number in range(first, last):
        if not os.path.exists(f"/tmp/.X11-unix/X{number}") and not os.path.exists(f"/tmp/.X{number}-lock"):
            return number
    raise RuntimeError(f"no free X display number between :{first} and :{last}")


@contextmanager
def virtual_display(force: bool = False):
    """Yields the DISPLAY in use; starts (and afterwards stops) Xvfb only when needed or forced."""
    if os.environ.get("DISPLAY") and not force:
        yield os.environ["DISPLAY"]
        return
    if shutil.which("Xvfb") is None:
        raise RuntimeError("no X display and no Xvfb to make one (Debian: apt-get install xvfb)")
    number = _free_display_number()
    display = f":{number}"
    server = subprocess.Popen(
        ["Xvfb", display, "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    for _ in range(200):
        if os.path.exists(f"/tmp/.X11-unix/X{number}") or server.poll() is not None:
            break
        time.sleep(0.05)
    previous = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = display
    try:
        yield display
    finally:
        from app.oracle import native_glut

        native_glut.shutdown()  # close freeglut's X connection before its server goes away
        server.terminate()
        server.wait(timeout=10)
        if previous is None:
            os.environ.pop("DISPLAY", None)
        else:
            os.environ["DISPLAY"] = previous
