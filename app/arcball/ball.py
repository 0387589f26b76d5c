"""The arcball controller: mouse events in, an orientation (unit quaternion) out.

``Arcball(center, radius, model)`` turns an object about ``center`` (a point in the ball's frame) with
the mouse. The ball's frame is the one the scene's modelview matrix describes *before* the arcball's
own rotation is multiplied in; pass that modelview (with the projection and viewport) to ``press``
and, optionally, ``drag``; the scene then multiplies ``matrix()`` in::

    gl.glMultMatrixd(ball.gl_matrix())      # == ball.matrix().T.ravel(), column-major for GL

Models (``model=``), and how they differ:

- ``"shoemake"`` (default): Ken Shoemake's arcball. The press point and the current point lie on the
  ball (rays from gluUnProject, a miss maps to the rim); the rotation is about the normal of the
  plane through centre, press point and current point, by ``gain`` times the angle between them
  (``gain=1`` as the lecture states it; Shoemake's paper uses 2, which turns a rim-to-rim drag into a
  full turn). It is composed with the orientation at press time, so it depends only on where the drag
  started and where the mouse is now: **path independent**; a closed mouse loop returns the object
  exactly.
- ``"bell"``: Gavin Bell's trackball. Sphere near the centre, hyperbolic sheet outside; each motion
  event adds a small rotation (Bell's chord angle). **Path dependent**: a closed loop leaves a net
  rotation, and small circles about the centre spin the object about the view axis.
- ``"holroyd"``: Holroyd's variant, Bell's surface projected onto the ball, exact angle per step.
  Incremental and path dependent like Bell's.

Axis constraints (``constrain``) work with every model: the press picks the nearest of the axes and
the drag rotates about it alone. Degenerate input is harmless: an event the view cannot map (window
of size 0, singular matrices, NaN mouse) is ignored and returns False; identical points give the
identity; antipodal points rotate about the axis perpendicular to the drag and the view direction.
With ``gain=1`` that half turn is where the ball is least stable: near the opposite point the plane
(centre, start, current) is ill-defined, and a pixel's difference can swing the axis; with ``gain=2``
the same drag is a full turn, the identity, and the swing is invisible (Shoemake's reason for it).
"""

from __future__ import annotations

import numpy as np

from app.arcball import bell, holroyd, quaternion, shoemake
from app.arcball.constraints import nearest_axis, onto_circle, unit_axes, view_axes
from app.arcball.ray import View

MODELS = ("shoemake", "bell", "holroyd")


def _default_unproject():
    # Imported late so that the arcball's pure math loads (and tests run) without the GLU module.
    from app.gl.glu import unproject

    return unproject


class Arcball:
    """Shoemake's arcball (default) or an incremental trackball, about ``center`` with ``radius``."""

    def __init__(self, center=(0.0, 0.0, 0.0), radius=1.0, model="shoemake", gain=1.0, unproject=None):
        if model not in MODELS:
            raise ValueError(f"unknown arcball model {model!r}; accepted: {', '.join(MODELS)}")
        radius = float(radius)
        if not (np.isfinite(radius) and radius > 0.0):
            raise ValueError(f"arcball radius must be a positive finite number, got {radius!r}")
        center = np.asarray(center, dtype=np.float64).reshape(3)
        if not np.all(np.isfinite(center)):
            raise ValueError(f"arcball center must be finite, got {center!r}")
        self.center = center
        self.radius = radius
        self.model = model
        self.gain = float(gain)
        self._unproject = unproject
        self._constraint = None  # None, "view", "object" or an (k, 3) array of axes
        self._view: View | None = None
        self.reset()

    # -- state ---------------------------------------------------------------------------------

    def reset(self) -> None:
        """Back to the identity orientation; ends any drag. The constraint setting stays."""
        self._orientation = quaternion.identity()
        self._at_press = quaternion.identity()
        self._dragging = False
        self._start = self._previous = self._current = None
        self._axis = None
        self._eye = None

    @property
    def dragging(self) -> bool:
        return self._dragging

    @property
    def orientation(self) -> np.ndarray:
        """The current rotation as a unit quaternion ``(w, x, y, z)`` with ``w >= 0``."""
        return self._orientation.copy()

    @orientation.setter
    def orientation(self, q) -> None:
        self._orientation = quaternion.normalize(q)
        self._at_press = self._orientation.copy()

    @property
    def axis(self) -> np.ndarray | None:
        """The constraint axis picked at the last press (ball frame), or None when unconstrained."""
        return None if self._axis is None else self._axis.copy()

    def drag_rotation(self) -> np.ndarray:
        """The rotation added since the press (identity when not dragging), as a quaternion."""
        undo_press = quaternion.conjugate(self._at_press)
        return quaternion.normalize(quaternion.multiply(self._orientation, undo_press))

    def rotation_matrix(self) -> np.ndarray:
        """(4, 4) float64 rotation, column vectors (``M[row, col]``), no translation."""
        return quaternion.to_matrix4(self._orientation)

    def matrix(self) -> np.ndarray:
        """(4, 4) rotation about ``center``: ``T(center) R T(-center)``, column vectors."""
        m = self.rotation_matrix()
        m[:3, 3] = self.center - m[:3, :3] @ self.center
        return m

    def gl_matrix(self) -> np.ndarray:
        """``matrix()`` in the column-major order ``glMultMatrixd`` expects."""
        return self.matrix().T.ravel()

    # -- configuration -------------------------------------------------------------------------

    def constrain(self, axes=None) -> None:
        """Rotate about the nearest of ``axes`` only; None lifts the constraint.

        ``axes``: an (k, 3) array of directions in the ball's frame, or ``"view"`` (the eye's x, y, z
        at press time) or ``"object"`` (the object's own axes as currently rotated). Takes effect at
        the next press.
        """
        if axes is None or (isinstance(axes, str) and axes in ("view", "object")):
            self._constraint = axes
            return
        if isinstance(axes, str):
            raise ValueError(f"unknown constraint {axes!r}; accepted: None, 'view', 'object' or (k, 3) axes")
        axes = unit_axes(axes)
        if len(axes) == 0:
            raise ValueError("constraint axes must contain at least one non-zero, finite direction")
        self._constraint = axes

    def set_view(self, modelview, projection, viewport, window_height=None) -> bool:
        """Remember the matrices (for drawing the ball before any press); False if unusable."""
        view = View.make(modelview, projection, viewport, window_height)
        if view is not None:
            self._view = view
        return view is not None

    # -- events --------------------------------------------------------------------------------

    def press(self, x, y, modelview, projection, viewport, window_height=None) -> bool:
        """Start a drag at mouse pixel ``(x, y)`` (top-left origin). False (and no drag) if unmappable.

        ``viewport`` is GL's ``(x, y, width, height)``; ``window_height`` (default: viewport top) is
        the height used to flip the mouse's y, see ``ray.py`` for the pixel-centre convention.
        """
        if self._dragging:
            self.release()
        view = View.make(modelview, projection, viewport, window_height)
        if view is None:
            return False
        point = self._adopt(x, y, view)
        if point is None:
            return False
        self._axis = self._pick_axis(point, view)
        if self._axis is not None:
            point = self._onto_constraint(point)
        self._at_press = self._orientation.copy()
        self._start = self._previous = self._current = point
        self._dragging = True
        return True

    def _adopt(self, x, y, view):
        """The ball's point under mouse pixel (x, y) in `view`, which becomes the ball's view; None
        (and the view kept) where the pixel maps to no point."""
        point = self._map(x, y, view)
        if point is not None:
            self._view = view
            self._eye = self._eye_for(view)
        return point

    def drag(self, x, y, modelview=None, projection=None, viewport=None, window_height=None) -> bool:
        """Move the mouse to ``(x, y)`` during a drag; matrices default to those of the press."""
        if not self._dragging:
            return False
        view = self._view
        if any(m is not None for m in (modelview, projection, viewport, window_height)):
            # Whatever is not given stays as it was at the press (e.g. only the viewport changed).
            view = View.make(
                view.modelview if modelview is None else modelview,
                view.projection if projection is None else projection,
                view.viewport if viewport is None else viewport,
                window_height,
            )
            if view is None:
                return False
        point = self._adopt(x, y, view)
        if point is None:
            return False
        if self._axis is not None:
            point = self._onto_constraint(point)
        self._current = point
        if self.model == "shoemake":
            delta = quaternion.between(self._start, point, self.gain, self._antipodal_axis(self._start))
            self._orientation = quaternion.compose(delta, self._at_press)
        else:
            step = (
                bell.step(self._previous, point, self.radius)
                if self.model == "bell"
                else holroyd.step(self._previous, point)
            )
            self._orientation = quaternion.compose(step, self._orientation)
        self._previous = point
        return True

    def release(self) -> None:
        """End the drag; the orientation reached is kept."""
        self._dragging = False

    # -- drawing data (the ``b`` key) ----------------------------------------------------------

    def silhouette_circle(self, n=64) -> np.ndarray:
        """(n, 3) points of the ball's outline as the viewer sees it, in the ball's frame.

        Empty when no view is known yet or the eye is inside the ball. The view is the last one given
        to ``set_view``, ``press`` or ``drag``: a scene that draws the ball calls ``set_view`` after
        a reshape or zoom.
        """
        if self._view is None:
            return np.zeros((0, 3))
        eye = self._eye_for(self._view)
        return shoemake.silhouette(self.center, self.radius, eye, n, basis=view_axes(self._view.modelview)[0])

    def drag_arc(self, n=32) -> np.ndarray:
        """(n, 3) points of the great-circle arc from the press point to the current point, on the ball.

        Empty when not dragging. For the incremental models the points are the sheet points pulled
        onto the ball; the arc shows where the drag started, not the path it took.
        """
        n = max(int(n), 0)
        if not self._dragging or n == 0:
            return np.zeros((0, 3))
        u = self._start / np.linalg.norm(self._start)
        v = self._current / np.linalg.norm(self._current)
        axis_angle_q = quaternion.between(u, v, 1.0, self._antipodal_axis(u))
        t = np.linspace(0.0, 1.0, n)
        axis, angle = quaternion.to_axis_angle(axis_angle_q)
        steps = quaternion.to_matrix3(quaternion.from_axis_angle(np.broadcast_to(axis, (n, 3)), angle * t))
        return self.center + self.radius * (steps @ u)

    # -- internals -----------------------------------------------------------------------------

    def _eye_for(self, view: View) -> shoemake.Eye:
        point, finite = view.eye
        return shoemake.Eye(point, finite, self.center, self.radius)

    def _map(self, x, y, view: View) -> np.ndarray | None:
        """The ball point (Shoemake: unit vector; incremental models: sheet vector) under the mouse."""
        unproject = self._unproject or _default_unproject()
        ray = view.ray(x, y, unproject)
        if ray is None:
            return None
        eye = self._eye_for(view)
        if self.model == "shoemake":
            point = shoemake.sphere_point(ray[0], ray[1], self.center, self.radius, eye)
        else:
            point = bell.sheet_point(ray[0], ray[1], self.center, self.radius, eye.toward)
        return point if np.all(np.isfinite(point)) else None

    def _pick_axis(self, point, view: View) -> np.ndarray | None:
        if self._constraint is None:
            return None
        if isinstance(self._constraint, str):
            axes = (
                view_axes(view.modelview)
                if self._constraint == "view"
                else quaternion.to_matrix3(self._orientation).T  # the object's x, y, z, as rows
            )
        else:
            axes = self._constraint
        return nearest_axis(point, axes)

    def _onto_constraint(self, point) -> np.ndarray:
        scale = 1.0 if self.model == "shoemake" else self.radius
        return scale * onto_circle(point, self._axis)

    def _antipodal_axis(self, u) -> np.ndarray:
        """Axis for a half turn between opposite points: perpendicular to u and the view direction."""
        u = np.asarray(u, dtype=np.float64) / np.linalg.norm(u)
        if self._axis is not None:
            return self._axis
        toward = self._eye.toward if self._eye is not None else np.array([0.0, 0.0, 1.0])
        a = np.cross(u, toward)
        n = np.linalg.norm(a)
        return a / n if n > 1e-12 else quaternion.any_perpendicular(u)
