"""glPushAttrib's and glPushClientAttrib's stacks: each entry the snapshots of the rows
(app/gl/attribute_groups.py) whose group the mask named, and the enables it saved. 16 deep, as
Mesa's (GL_MAX_ATTRIB_STACK_DEPTH, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH); a push past it or a pop of
an empty stack is the caller's GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW."""

from __future__ import annotations

from app.enums import GL
from app.gl.attribute_groups import GROUP_CAPS

MAX_DEPTH = 16
GL_ENABLE_BIT = GL["GL_ENABLE_BIT"]


class AttributeStack:
    def __init__(self, rows: tuple, with_enables: bool) -> None:
        self.rows = rows
        self.with_enables = with_enables  # the server stack saves enables, the client one does not
        self.entries: list[tuple[dict[int, bool], list]] = []

    @property
    def depth(self) -> int:
        return len(self.entries)

    def _caps(self, gl, mask: int) -> set[int]:
        """The enables `mask` saves, of those the emulation implements."""
        if not self.with_enables:
            return set()
        if mask & GL_ENABLE_BIT:
            return set(gl.capabilities)
        caps = {cap for group, group_caps in GROUP_CAPS.items() if mask & group for cap in group_caps}
        return caps & set(gl.capabilities)

    def push(self, gl, mask: int) -> bool:
        if len(self.entries) >= MAX_DEPTH:
            return False
        enabled = gl.state.enabled
        enables = {cap: cap in enabled for cap in self._caps(gl, mask)}
        saved = [(row, row.snapshot(gl)) for row in self.rows if row.group & mask]
        self.entries.append((enables, saved))
        return True

    def pop(self, gl) -> bool:
        """The newest entry put back: its enables through glEnable / glDisable (only those that
        differ), then its rows in table order."""
        if not self.entries:
            return False
        enables, saved = self.entries.pop()
        enabled = gl.state.enabled
        for cap, on in sorted(enables.items()):
            if (cap in enabled) != on:
                (gl.glEnable if on else gl.glDisable)(cap)
        for row, snapshot in saved:
            row.restore(gl, snapshot)
        return True
