"""Writing pictures to disk so that a failure never leaves a half-written file."""

from __future__ import annotations

import os


class WriteError(Exception):
    """A file could not be written; the message is one line naming the file and why."""


def write_atomically(path: str, write) -> None:
    """`write(stream)` into a temporary file beside `path`, then rename it over `path`: a failure
    leaves no half-written file. The file gets the permissions an ordinary open would give it."""
    import tempfile

    folder = os.path.dirname(os.path.abspath(path))
    temporary = None
    try:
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


def save_png(image, path) -> None:
    from PIL import Image

    write_atomically(str(path), lambda stream: Image.fromarray(image).save(stream, format="PNG"))
