"""glPushAttrib, glPopAttrib, glPushClientAttrib, glPopClientAttrib: the attribute stacks
(app/gl/attribute_stack.py) over the groups of app/gl/attribute_groups.py.

glPushAttrib and glPopAttrib are recorded into a display list like other state commands; the
client pair is executed at once even while a list compiles (GL 1.x §5.4). A glPopAttrib inside a
list may restore the current colour, normal, texture coordinate or materials, which the list's
own view of them then cannot know: it is unknown after it, as after a nested glCallList, and
filled in at playback (app/gl/display_lists.py)."""

from __future__ import annotations

from app.gl.attribute_groups import invalidate
from app.gl.commands import IMMEDIATE, LIST, command


class AttributeCalls:
    @command()
    def glPushAttrib(self, mask) -> None:
        if not self.attributes.push(self, int(mask)):
            self.errors.record("GL_STACK_OVERFLOW", "glPushAttrib: 16 entries are on the stack")

    @command(compiled=LIST)
    def glPopAttrib(self) -> None:
        if self.lists.compiling is not None:
            self.lists.record(self, type(self)._pop_attrib, (), {}, False)
            self.lists.forget_current()
            return
        self._pop_attrib()

    def _pop_attrib(self) -> None:
        self.batch.flush()  # played back from a list, it comes without the command seam's flush
        if not self.attributes.pop(self):
            return self.errors.record("GL_STACK_UNDERFLOW", "glPopAttrib: the stack is empty")
        invalidate(self)

    @command(compiled=IMMEDIATE)
    def glPushClientAttrib(self, mask) -> None:
        if not self.client_attributes.push(self, int(mask)):
            self.errors.record("GL_STACK_OVERFLOW", "glPushClientAttrib: 16 entries are on the stack")

    @command(compiled=IMMEDIATE)
    def glPopClientAttrib(self) -> None:
        if not self.client_attributes.pop(self):
            self.errors.record("GL_STACK_UNDERFLOW", "glPopClientAttrib: the stack is empty")
