"""GLU's quadric objects on the emulated namespace, with PyOpenGL's names: gluNewQuadric and its
settings, and gluSphere, gluCylinder, gluDisk, gluPartialDisk drawn through glBegin/glNormal3f/
glVertex3f with exactly the calls libGLU makes (the tessellation is app/models/quadrics.py), so they
go where libGLU's go: into the batch, or into the display list being compiled.

GLU_FILL and GLU_LINE are drawn; GLU_POINT and GLU_SILHOUETTE raise NotImplementedError when a shape
is drawn with them. Invalid sizes draw nothing, as libGLU reports them only to a GLU_ERROR callback
(gluQuadricCallback is not emulated)."""

from __future__ import annotations

from dataclasses import dataclass

from app.gl.commands import unsupported
from app.models import quadrics

GLU_CONSTANTS = {
    "GLU_SMOOTH": quadrics.SMOOTH,
    "GLU_FLAT": quadrics.FLAT,
    "GLU_NONE": quadrics.NONE,
    "GLU_OUTSIDE": quadrics.OUTSIDE,
    "GLU_INSIDE": quadrics.INSIDE,
    "GLU_POINT": 100010,
    "GLU_LINE": 100011,
    "GLU_FILL": 100012,
    "GLU_SILHOUETTE": 100013,
}
FILL, LINE = GLU_CONSTANTS["GLU_FILL"], GLU_CONSTANTS["GLU_LINE"]
DRAW_STYLES = {v: k for k, v in GLU_CONSTANTS.items() if v in (100010, 100011, 100012, 100013)}
NORMALS = (quadrics.SMOOTH, quadrics.FLAT, quadrics.NONE)
ORIENTATIONS = (quadrics.OUTSIDE, quadrics.INSIDE)


@dataclass
class Quadric:
    """libGLU's GLUquadric: its defaults are gluNewQuadric's."""

    normals: int = quadrics.SMOOTH
    texture: bool = False
    orientation: int = quadrics.OUTSIDE
    draw_style: int = FILL


def _quadric(function: str, quad) -> Quadric:
    if not isinstance(quad, Quadric):
        raise TypeError(f"{function}: {quad!r} is not a quadric; accepted: what gluNewQuadric returned")
    return quad


class GluQuadricCalls:
    def gluNewQuadric(self) -> Quadric:
        return Quadric()

    def gluDeleteQuadric(self, quad) -> None:
        _quadric("gluDeleteQuadric", quad)

    def gluQuadricNormals(self, quad, normals) -> None:
        if normals in NORMALS:  # libGLU ignores other values (a GLU_INVALID_ENUM to the callback)
            _quadric("gluQuadricNormals", quad).normals = int(normals)

    def gluQuadricOrientation(self, quad, orientation) -> None:
        if orientation in ORIENTATIONS:
            _quadric("gluQuadricOrientation", quad).orientation = int(orientation)

    def gluQuadricDrawStyle(self, quad, draw_style) -> None:
        if draw_style in DRAW_STYLES:
            _quadric("gluQuadricDrawStyle", quad).draw_style = int(draw_style)

    def gluQuadricTexture(self, quad, texture) -> None:
        # Kept: texture coordinates are not generated until texturing exists, but the sphere's
        # tessellation already follows it, as libGLU's does.
        _quadric("gluQuadricTexture", quad).texture = bool(texture)

    def gluQuadricCallback(self, quad, which, callback) -> None:
        raise unsupported("gluQuadricCallback", "a GLU_ERROR callback")

    def _drawable(self, function: str, quad) -> Quadric:
        quad = _quadric(function, quad)
        if quad.draw_style not in (FILL, LINE):
            style = DRAW_STYLES[quad.draw_style]
            raise unsupported(function, f"draw style {style} (GLU_FILL and GLU_LINE are)")
        return quad

    def _issue(self, primitives) -> None:
        """libGLU's calls: glBegin, glNormal3f and glVertex3f in its order."""
        normal, vertex = self.current.normal3, self.current.vertex3
        for mode, calls in primitives:
            if mode is not None:
                self.glBegin(mode)
            for kind, x, y, z in calls:
                (vertex if kind == "v" else normal)(x, y, z)
            if mode is not None:
                self.glEnd()

    def gluSphere(self, quad, radius, slices, stacks) -> None:
        q = self._drawable("gluSphere", quad)
        if slices < 2 or stacks < 1 or radius < 0.0:
            return
        self._issue(
            quadrics.sphere(
                float(radius),
                int(slices),
                int(stacks),
                q.normals,
                q.orientation,
                q.texture,
                q.draw_style == LINE,
            )
        )

    def gluCylinder(self, quad, base, top, height, slices, stacks) -> None:
        q = self._drawable("gluCylinder", quad)
        if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
            return
        shape = quadrics.cylinder(
            float(base),
            float(top),
            float(height),
            int(slices),
            int(stacks),
            q.normals,
            q.orientation,
            q.draw_style == LINE,
        )
        self._issue(shape)

    def gluDisk(self, quad, inner, outer, slices, loops) -> None:
        self.gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)

    def gluPartialDisk(self, quad, inner, outer, slices, loops, start, sweep) -> None:
        q = self._drawable("gluPartialDisk", quad)
        if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
            return
        shape = quadrics.partial_disk(
            float(inner),
            float(outer),
            int(slices),
            int(loops),
            float(start),
            float(sweep),
            q.normals,
            q.orientation,
            q.draw_style == LINE,
        )
        self._issue(shape)
