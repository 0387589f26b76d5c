"""When the X display goes away under the window (the server stops, the ssh tunnel drops), Xlib
calls its I/O error handler and then exits the process from C, printing lines of its own. This
installs a handler that says in one line why the window ends and exits at once with status 1 —
Xlib does not let a program go on after that error, so there is nothing left to save."""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

MESSAGE = "datorgrafik: the display ({display}) went away; the window has closed\n"
_installed = []  # the ctypes callback must live as long as the process


def install_display_loss_handler() -> bool:
    """True where Xlib is in use (X11; not Wayland, macOS or Windows) and the handler is set."""
    if _installed:
        return True
    name = ctypes.util.find_library("X11")
    if name is None or not os.environ.get("DISPLAY"):
        return False
    try:
        xlib = ctypes.CDLL(name)
    except OSError:
        return False
    handler_type = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p)

    def on_loss(_display) -> int:
        sys.stderr.write(MESSAGE.format(display=os.environ.get("DISPLAY", "?")))
        sys.stderr.flush()
        os._exit(1)

    callback = handler_type(on_loss)
    xlib.XSetIOErrorHandler.argtypes = [handler_type]
    xlib.XSetIOErrorHandler(callback)
    _installed.append(callback)
    return True
