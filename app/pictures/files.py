"""Writing pictures to disk so that a failure never leaves a half-written file.

A file is written into a temporary file beside it and renamed over it; a folder of pictures is
written into a temporary folder and its files renamed into place. A failure, Ctrl+C or
SIGTERM (which `app.cli.main` turns into an exception so that these `finally` blocks run) removes
the temporary file or folder: what was there before stays as it was.
"""

from __future__ import annotations

import os
import shutil
import signal
import tempfile
from contextlib import contextmanager


class WriteError(Exception):
    """A file could not be written; the message is one line naming the file and why."""


@contextmanager
def signals_held():
    """Ctrl+C and SIGTERM wait (they are delivered at the end) while a temporary name is made and
    remembered: between the two a signal would leave a file nobody knows to remove."""
    held = {signal.SIGINT, signal.SIGTERM}
    try:
        previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    except (AttributeError, OSError, ValueError):  # not the main thread, or no sigmask here
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def write_atomically(path: str, write) -> None:
    """`write(stream)` into a temporary file beside `path`, then rename it over `path`: a failure
    leaves no half-written file. The file gets the permissions an ordinary open would give it."""
    folder = os.path.dirname(os.path.abspath(path))
    temporary = None
    try:
        with signals_held():
            handle, temporary = tempfile.mkstemp(
                prefix=f".{os.path.basename(path)}.", suffix=".partial", dir=folder
            )
        with os.fdopen(handle, "wb") as stream:
            write(stream)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # mkstemp makes it private
        os.replace(temporary, path)
    except OSError as exc:
        raise WriteError(f"cannot write {path!r}: {exc.strerror or exc}") from None
    finally:
        if temporary is not None and os.path.exists(temporary):
            os.remove(temporary)


@contextmanager
def folder_written_atomically(path: str):
    """Yields a temporary folder to write into; when the block ends without an error its files are
    renamed into `path` (other files there are left alone), and on any error, Ctrl+C or SIGTERM the
    temporary folder is removed and `path` is as it was. The temporary folder is made inside `path`
    when it exists (so only `path` itself need be writable), else beside it, and renamed to it whole.

    Renaming within one file system cannot run out of space, so a full disk stops the work while
    the pictures are still in the temporary folder, never half-way through the old ones."""
    target = os.path.abspath(path)
    if os.path.exists(target) and not os.path.isdir(target):
        raise WriteError(f"cannot write into {path!r}: it is a file, not a folder")
    existed = os.path.isdir(target)
    home = target if existed else os.path.dirname(target)
    if not os.path.isdir(home):
        raise WriteError(f"cannot write into {path!r}: folder {home!r} does not exist")
    temporary = None
    try:
        with signals_held():
            temporary = tempfile.mkdtemp(prefix=f".{os.path.basename(target)}.", suffix=".partial", dir=home)
        yield temporary
        if not existed:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(temporary, 0o777 & ~umask)  # mkdtemp makes it private
            os.rename(temporary, target)  # the whole folder at once
            temporary = None
            return
        for name in sorted(os.listdir(temporary)):
            os.replace(os.path.join(temporary, name), os.path.join(target, name))
    except OSError as exc:
        raise WriteError(f"cannot write into {path!r}: {exc.strerror or exc}") from None
    finally:
        if temporary is not None and os.path.isdir(temporary):
            shutil.rmtree(temporary, ignore_errors=True)


def save_png(image, path) -> None:
    from PIL import Image

    write_atomically(str(path), lambda stream: Image.fromarray(image).save(stream, format="PNG"))
