"""The seam every emulated GL command passes through (`command`), which decides what the command does
with the pipeline's state around it:

- between glBegin and glEnd GL forbids most commands (GL_INVALID_OPERATION, command ignored); the
  few it allows (glMaterial) run there and become per-vertex data;
- while a display list is being compiled (app/gl/display_lists.py) a command is recorded into it
  (`RECORDED`), or, for the ones GL 1.x §5.4 executes immediately (glGet*, glIsEnabled, glReadPixels,
  glPixelStore, glFlush, glFinish, the list-name calls: `IMMEDIATE`), run against the state as it
  is outside the list; the list calls themselves (`LIST`) know about compiling;
- otherwise it runs, after the batched primitives are drawn (`flush`) where it changes what a draw
  needs.

The hot per-vertex calls (glVertex, glColor, glNormal) do not pass here: they only feed the
current attributes and primitive assembly (app/gl/assembly.py), which hands primitives to the
batch or, while compiling, to the list — the same seam for both."""

from __future__ import annotations

import functools

RECORDED, IMMEDIATE, LIST = "recorded", "immediate", "list"


def command(
    flush: bool = True, inside_begin: bool = False, compiled: str = RECORDED, attribute: bool = False
):
    """`flush`: the command changes what a draw needs, so the batch is drawn first; `inside_begin`:
    GL allows it between glBegin and glEnd; `compiled`: RECORDED, IMMEDIATE or LIST (above);
    `attribute`: it also shapes the vertices a list compiles (glMaterial), so it runs on the list's
    own view of the current values while it is recorded."""

    def decorate(method):
        name = method.__name__

        @functools.wraps(method)
        def wrapper(self, *args, **kwargs):
            if self.assembly.mode is not None:
                if not inside_begin:
                    self.errors.record("GL_INVALID_OPERATION", f"{name} between glBegin and glEnd")
                    return None
                return method(self, *args, **kwargs)
            lists = self.lists
            if lists.compiling is not None and compiled != LIST:
                if compiled == RECORDED:
                    return lists.record(self, method, args, kwargs, attribute)
                return lists.outside_list(self, method, args, kwargs)
            if flush:
                self.batch.flush()
            return method(self, *args, **kwargs)

        return wrapper

    return decorate


def unsupported(function: str, what: str) -> NotImplementedError:
    return NotImplementedError(f"{function}: {what} is not supported by the emulation")
