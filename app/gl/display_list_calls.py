"""glGenLists, glNewList, glEndList, glCallList, glCallLists, glListBase, glDeleteLists, glIsList: the
entry points of the display-list stage (app/gl/display_lists.py)."""

from __future__ import annotations

import numpy as np

from app.gl.commands import IMMEDIATE, LIST, command
from app.gl.display_lists import GL_COMPILE, GL_COMPILE_AND_EXECUTE, DisplayList


class DisplayListCalls:
    @command(flush=False, compiled=IMMEDIATE)
    def glGenLists(self, count) -> int:
        if count < 0:
            self.errors.record("GL_INVALID_VALUE", "glGenLists with a negative range")
            return 0
        if count == 0:
            return 0
        used = self.lists.lists
        first = 1
        while any(first + i in used for i in range(count)):
            first += 1
        for i in range(count):
            used[first + i] = DisplayList()
        return first

    @command(flush=False, compiled=IMMEDIATE)
    def glIsList(self, name) -> bool:
        return int(name) in self.lists.lists

    @command(compiled=IMMEDIATE)
    def glDeleteLists(self, name, count) -> None:
        if count < 0:
            return self.errors.record("GL_INVALID_VALUE", "glDeleteLists with a negative range")
        for n in range(int(name), int(name) + int(count)):
            dl = self.lists.lists.pop(n, None)
            if dl is not None:
                dl.release()

    @command(compiled=LIST)
    def glNewList(self, name, mode) -> None:
        if name == 0:
            return self.errors.record("GL_INVALID_VALUE", "glNewList(0)")
        if mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
            return self.errors.record("GL_INVALID_ENUM", f"glNewList mode {mode}")
        if self.lists.compiling is not None:
            return self.errors.record("GL_INVALID_OPERATION", "glNewList inside glNewList")
        self.lists.begin(int(name), int(mode))

    @command(compiled=LIST)
    def glEndList(self) -> None:
        if self.lists.compiling is None:
            return self.errors.record("GL_INVALID_OPERATION", "glEndList without glNewList")
        self.lists.end(self)

    @command(compiled=LIST)
    def glCallList(self, name) -> None:
        if self.lists.compiling is not None:
            return self.lists.call_inside(int(name))
        self.lists.play(self, int(name))

    @command(flush=False)
    def glListBase(self, base) -> None:
        self.lists.base = int(base)

    @command(compiled=LIST)
    def glCallLists(self, *args) -> None:
        """PyOpenGL's glCallLists(lists) and C's glCallLists(n, type, lists); glListBase's offset is
        added when the lists are called (in a list: when it plays)."""
        lists = args[0] if len(args) == 1 else args[2]
        names = np.asarray(lists).reshape(-1)
        if len(args) == 3:
            names = names[: int(args[0])]
        offsets = tuple(int(name) for name in names)
        if self.lists.compiling is not None:
            return self.lists.call_inside(offsets, offset_by_base=True)
        for offset in offsets:
            self.lists.play(self, self.lists.base + offset)
