"""Row 12: the arcball's failure cases, measured (lecture page 90).

Each row is ``{"method", "case", "expected", "measured", "ok"}`` with ``measured`` a rotation angle in
degrees. What the literature says and the program must show: a drag of zero length is the identity
for every model; a drag from the rim to the opposite rim stays finite (Shoemake: a half turn about the
axis perpendicular to the drag and the view, ``gain`` times the angle between the two rim points);
Shoemake's ball is path independent, so a closed mouse loop returns the object exactly, while the
incremental trackballs (Bell, Holroyd) drift: the same loop leaves them turned.
"""

from __future__ import annotations

import numpy as np

from app.arcball import MODELS, Arcball
from app.arcball.quaternion import angle_of, to_axis_angle
from app.gl import glu
from app.stability.common import entry, finite

SIZE = (400, 300)
VIEWPORT = (0, 0, *SIZE)
EYE_DISTANCE = 5.0


def _perspective():
    projection = glu.perspective(40.0, SIZE[0] / SIZE[1], 1.0, 100.0)
    modelview = glu.look_at((0.0, 0.0, EYE_DISTANCE), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    return modelview, projection


def _ortho():
    aspect = SIZE[0] / SIZE[1]
    return np.identity(4), glu.ortho_2d(-1.5 * aspect, 1.5 * aspect, -1.5, 1.5)


def _mouse_of(point, modelview, projection):
    """The mouse pixel (top-left origin, integer part dropped) over a model-space point."""
    win = glu.project(point, modelview, projection, VIEWPORT)
    return win[0] - 0.5, SIZE[1] - win[1] - 0.5


def _drag(model, path, matrices, gain=1.0) -> Arcball:
    ball = Arcball((0.0, 0.0, 0.0), 1.0, model, gain=gain)
    ball.press(*path[0], *matrices, VIEWPORT)
    for x, y in path[1:]:
        ball.drag(x, y)
    ball.release()
    return ball


def _degrees(ball: Arcball) -> float:
    return float(np.degrees(angle_of(ball.orientation)))


def zero_length_rows() -> list[dict]:
    matrices = _perspective()
    rows = []
    for model in MODELS:
        ball = _drag(model, [(230, 120), (230, 120), (230, 120)], matrices)
        measured = _degrees(ball)
        rows.append(
            {
                "method": model,
                "case": "zero-length drag",
                "expected": "identity, 0°",
                "measured": measured,
                "ok": bool(np.isfinite(measured) and measured == 0.0),
            }
        )
    return rows


def rim_to_rim_rows() -> list[dict]:
    rows = []
    # Orthographic: the rim points are antipodal, the plane (centre, start, end) is undefined.
    mv, pr = _ortho()
    left, right = _mouse_of((-1.0, 0.0, 0.0), mv, pr), _mouse_of((1.0, 0.0, 0.0), mv, pr)
    ball = _drag("shoemake", [left, right], (mv, pr))
    axis, _ = to_axis_angle(ball.orientation)
    measured = _degrees(ball)
    rows.append(
        {
            "method": "shoemake",
            "case": "rim to opposite rim (orthographic, antipodal points)",
            "expected": "finite half turn, 180° about the view's up axis",
            "measured": measured,
            "ok": bool(abs(measured - 180.0) < 1e-9 and abs(abs(axis[1]) - 1.0) < 1e-9),
        }
    )
    # Perspective: the rim is the circle of tangent points, 2 acos(r / D) apart across the ball. The
    # drag runs along the horizontal through the ball's centre in 64 motion events.
    mv, pr = _perspective()
    probe = Arcball((0.0, 0.0, 0.0), 1.0)
    probe.set_view(mv, pr, VIEWPORT)
    right_rim, _, left_rim, _ = probe.silhouette_circle(4)
    (x0, y0), (x1, y1) = _mouse_of(left_rim, mv, pr), _mouse_of(right_rim, mv, pr)
    path = list(zip(np.linspace(x0, x1, 65), np.linspace(y0, y1, 65), strict=True))
    tangent = float(np.degrees(2.0 * np.arccos(1.0 / EYE_DISTANCE)))
    for model in MODELS:
        measured = _degrees(_drag(model, path, (mv, pr)))
        if model == "shoemake":
            # A tangent ray meets the ball at sqrt(rounding): ~1e-8 rad is all float64 can promise.
            expected = f"{tangent:.6f}° = 2 acos(r/D), the angle between the rim points"
            ok = abs(measured - tangent) < 1e-5
        else:
            expected, ok = "finite; the sum of 64 steps on the sheet (path dependent)", np.isfinite(measured)
        rows.append(
            {
                "method": model,
                "case": "rim to opposite rim (perspective, 64 steps)",
                "expected": expected,
                "measured": measured,
                "ok": bool(ok),
            }
        )
    return rows


def closed_loop_rows(steps: int = 64) -> list[dict]:
    mv, pr = _perspective()
    cx, cy = SIZE[0] * 0.5, SIZE[1] * 0.5
    t = np.linspace(0.0, 2.0 * np.pi, steps + 1)
    # A loop of 60 pixels radius starting 40 pixels right of the centre: it leaves and returns there.
    path = [(cx + 40.0 + 60.0 * (np.cos(a) - 1.0), cy + 60.0 * np.sin(a)) for a in t]
    rows = []
    for model in MODELS:
        measured = _degrees(_drag(model, path, (mv, pr)))
        if model == "shoemake":
            expected, ok = "0° (path independent)", measured < 1e-9
        else:
            expected, ok = (
                "> 1° drift (incremental, path dependent)",
                np.isfinite(measured) and measured > 1.0,
            )
        rows.append(
            {
                "method": model,
                "case": f"closed mouse loop ({steps} steps)",
                "expected": expected,
                "measured": measured,
                "ok": bool(ok),
            }
        )
    return rows


def stability_rows() -> list[dict]:
    """All measured rows for stability row 12."""
    return zero_length_rows() + rim_to_rim_rows() + closed_loop_rows()


if __name__ == "__main__":
    for row in stability_rows():
        print(
            f"{row['method']:9} {row['case']:55} {row['measured']:12.6f}°  {row['ok']}  ({row['expected']})"
        )

FAILS = {
    "zero-length drag": "start = end leaves the rotation plane undefined (0/0 in the axis)",
    "rim to opposite rim": "antipodal points: the great circle through them is not unique",
    "closed mouse loop": "incremental trackballs compose small rotations: a closed loop leaves drift",
}


def rows() -> list[dict]:
    out = []
    for r in stability_rows():
        fails = next((text for key, text in FAILS.items() if r["case"].startswith(key)), "")
        out.append(
            entry(
                12,
                f"arcball ({r['method']})",
                r["case"],
                fails,
                r["expected"],
                f"{r['measured']:.9g}°",
                r["ok"],
                finite=finite(r["measured"]),
                degrees=r["measured"],
            )
        )
    return out
