"""glMatrixMode, the stacks, glTranslate/Rotate/Scale, glOrtho/glFrustum, glViewport."""

from __future__ import annotations

from app.enums import GL
from app.gl import transforms
from app.gl.commands import command

MATRIX_MODES = (GL["GL_MODELVIEW"], GL["GL_PROJECTION"], GL["GL_TEXTURE"])


class MatrixCalls:
    @command()
    def glMatrixMode(self, mode) -> None:
        if mode not in MATRIX_MODES:
            return self.errors.record("GL_INVALID_ENUM", f"glMatrixMode({mode})")
        self.state.matrix_mode = int(mode)

    @command()
    def glLoadIdentity(self) -> None:
        self.state.current_stack.load(transforms.translation(0, 0, 0))

    @command()
    def glPushMatrix(self) -> None:
        if not self.state.current_stack.push():
            self.errors.record("GL_STACK_OVERFLOW", "glPushMatrix")

    @command()
    def glPopMatrix(self) -> None:
        if not self.state.current_stack.pop():
            self.errors.record("GL_STACK_UNDERFLOW", "glPopMatrix")

    @command()
    def glLoadMatrixd(self, m) -> None:
        self.state.current_stack.load(transforms.from_gl(m))

    glLoadMatrixf = glLoadMatrixd

    @command()
    def glMultMatrixd(self, m) -> None:
        self.state.current_stack.multiply(transforms.from_gl(m))

    glMultMatrixf = glMultMatrixd

    def _multiply(self, m) -> None:
        self.state.current_stack.multiply(m)

    @command()
    def glTranslated(self, x, y, z) -> None:
        self.state.current_stack.translate(float(x), float(y), float(z))

    glTranslatef = glTranslated

    @command()
    def glScaled(self, x, y, z) -> None:
        self.state.current_stack.scale(float(x), float(y), float(z))

    glScalef = glScaled

    @command()
    def glRotated(self, angle, x, y, z) -> None:
        self._multiply(transforms.rotation(angle, x, y, z))

    glRotatef = glRotated

    @command()
    def glOrtho(self, left, right, bottom, top, near, far) -> None:
        if left == right or bottom == top or near == far:
            return self.errors.record("GL_INVALID_VALUE", "glOrtho with an empty volume")
        self._multiply(transforms.ortho(left, right, bottom, top, near, far))

    @command()
    def glFrustum(self, left, right, bottom, top, near, far) -> None:
        if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
            return self.errors.record(
                "GL_INVALID_VALUE", "glFrustum needs 0 < near != far and a non-empty window"
            )
        self._multiply(transforms.frustum(left, right, bottom, top, near, far))

    @command()
    def glViewport(self, x, y, width, height) -> None:
        if width < 0 or height < 0:
            return self.errors.record("GL_INVALID_VALUE", "glViewport with a negative size")
        self.state.viewport = (int(x), int(y), int(width), int(height))

    @command()
    def glDepthRange(self, near, far) -> None:
        self.state.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))
