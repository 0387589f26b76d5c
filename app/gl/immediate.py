"""glBegin and glEnd: the entry points of immediate mode. The vertices and their attributes go to
primitive assembly (app/gl/assembly.py) and the current attributes (app/gl/current.py); every
spelling of glVertex, glColor and glNormal is listed in app/gl/entry_points.py."""

from __future__ import annotations


class ImmediateCalls:
    def glBegin(self, mode) -> None:
        self.assembly.begin(mode)

    def glEnd(self) -> None:
        self.assembly.end()
