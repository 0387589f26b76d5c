"""glBegin and glEnd: the entry points of immediate mode. The vertices and their attributes go to
primitive assembly (app/gl/assembly.py) and the current attributes (app/gl/current.py); every
spelling of glVertex, glColor, glNormal and glRect is listed in app/gl/entry_points.py."""

from __future__ import annotations

from app.enums import GL

GL_QUADS = GL["GL_QUADS"]


class ImmediateCalls:
    def glBegin(self, mode) -> None:
        self.assembly.begin(mode)

    def glEnd(self) -> None:
        self.assembly.end()

    def rectangle(self, x1: float, y1: float, x2: float, y2: float) -> None:
        """glRect: GL defines it as the four corners (x1, y1), (x2, y1), (x2, y2), (x1, y2) in a
        glBegin/glEnd with z 0, counter-clockwise where x1 < x2 and y1 < y2, with the current
        colour and normal. Mesa's glRect issues them as GL_QUADS (which splits a smooth-shaded
        quad as it splits GL_QUADS), so the emulation does too."""
        if self.assembly.mode is not None:
            return self.errors.record("GL_INVALID_OPERATION", "glRect between glBegin and glEnd")
        vertex = self.current.vertex4
        self.assembly.begin(GL_QUADS)
        vertex(x1, y1, 0.0, 1.0)
        vertex(x2, y1, 0.0, 1.0)
        vertex(x2, y2, 0.0, 1.0)
        vertex(x1, y2, 0.0, 1.0)
        self.assembly.end()
