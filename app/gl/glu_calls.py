"""GLU on the emulated namespace, with PyOpenGL's signatures, over app/gl/glu.py's float64 libGLU maths.

gluPerspective, gluLookAt and gluOrtho2D multiply the current matrix as libGLU does (through
glMultMatrixd, so a display list records the product, as in C). gluProject and gluUnProject read the
current modelview, projection and viewport when their matrices are omitted, as PyOpenGL does."""

from __future__ import annotations

import numpy as np

from app.gl import glu, transforms


class GluCalls:
    def gluPerspective(self, fovy, aspect, z_near, z_far) -> None:
        self.glMultMatrixd(glu.perspective(fovy, aspect, z_near, z_far).T.ravel())

    def gluLookAt(self, eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z) -> None:
        m = glu.look_at((eye_x, eye_y, eye_z), (center_x, center_y, center_z), (up_x, up_y, up_z))
        self.glMultMatrixd(m.T.ravel())

    def gluOrtho2D(self, left, right, bottom, top) -> None:
        # libGLU's is glOrtho(left, right, bottom, top, -1, 1): an empty volume is glOrtho's
        # GL_INVALID_VALUE, recorded, not an exception
        self.glOrtho(left, right, bottom, top, -1.0, 1.0)

    def gluPickMatrix(self, x, y, width, height, viewport=None) -> None:
        """libGLU's: the picking region scaled to fill the view, as a glTranslatef and a glScalef
        (float arguments, computed in double) on the current matrix; nothing for an empty region."""
        vx, vy, vw, vh = (
            self.state.viewport
            if viewport is None
            else tuple(int(v) for v in np.asarray(viewport).reshape(-1)[:4])
        )
        width, height = float(width), float(height)
        if width <= 0 or height <= 0:
            return
        f4 = np.float32
        self.glTranslatef(
            float(f4((vw - 2 * (float(x) - vx)) / width)), float(f4((vh - 2 * (float(y) - vy)) / height)), 0.0
        )
        self.glScalef(float(f4(vw / width)), float(f4(vh / height)), 1.0)

    def _glu_matrices(self, model, proj, view):
        s = self.state
        mv = s.modelview.top if model is None else transforms.from_gl(model)
        p = s.projection.top if proj is None else transforms.from_gl(proj)
        viewport = s.viewport if view is None else tuple(int(v) for v in np.asarray(view).reshape(-1)[:4])
        return mv, p, viewport

    def gluProject(self, obj_x, obj_y, obj_z, model=None, proj=None, view=None):
        """(winX, winY, winZ) like PyOpenGL; ValueError where libGLU would return GL_FALSE."""
        win = glu.project((obj_x, obj_y, obj_z), *self._glu_matrices(model, proj, view))
        return tuple(float(v) for v in win)

    def gluUnProject(self, win_x, win_y, win_z, model=None, proj=None, view=None):
        """(objX, objY, objZ) like PyOpenGL; ValueError where libGLU would return GL_FALSE."""
        obj = glu.unproject((win_x, win_y, win_z), *self._glu_matrices(model, proj, view))
        return tuple(float(v) for v in obj)
