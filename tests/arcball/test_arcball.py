"""The arcball (lecture page 90): Shoemake's ball, Bell's and Holroyd's trackballs, constraints.

Property tests in the style of pbrt's: fixed seeds, many random cases, each checked against an
independent statement of what must hold (a point projects back to the mouse pixel, the axis is the
normal of the plane through centre, start and current point, ...).
"""

from __future__ import annotations

import numpy as np
import pytest

from app.arcball import MODELS, Arcball, quaternion
from app.arcball.bell import sheet_height
from app.gl import glu
from app.stability.arcball import stability_rows

W, H = 400, 300
VIEWPORT = (0, 0, W, H)
CENTER = np.array([0.6, -0.3, 0.2])  # off the screen centre on purpose
RADIUS = 0.8


def perspective():
    return glu.look_at((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)), glu.perspective(
        45.0, W / H, 1.0, 50.0
    )


def orthographic():
    return np.identity(4), glu.ortho_2d(-2.0 * W / H, 2.0 * W / H, -2.0, 2.0)


CAMERAS = {"perspective": perspective, "orthographic": orthographic}


def mouse_over(point, mv, pr):
    """The mouse position (top-left origin) whose pixel centre lies over ``point``."""
    win = glu.project(np.asarray(point, float), mv, pr, VIEWPORT)
    return win[0] - 0.5, H - win[1] - 0.5


def eye_of(mv):
    return np.linalg.inv(mv)[:3, 3]


def make_ball(model="shoemake", **kw):
    return Arcball(CENTER, RADIUS, model, **kw)


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_rotations(rng, n):
    return quaternion.normalize(rng.normal(size=(n, 4)))


# -- quaternion algebra --------------------------------------------------------------------------


def test_quaternion_product_is_matrix_product():
    rng = np.random.default_rng(1)
    a, b = random_rotations(rng, 200), random_rotations(rng, 200)
    lhs = quaternion.to_matrix3(quaternion.multiply(a, b))
    rhs = quaternion.to_matrix3(a) @ quaternion.to_matrix3(b)
    assert np.max(np.abs(lhs - rhs)) < 1e-14


def test_between_takes_u_to_v_about_their_normal():
    rng = np.random.default_rng(2)
    u, v = unit(rng.normal(size=(500, 3))), unit(rng.normal(size=(500, 3)))
    q = quaternion.between(u, v)
    r = quaternion.to_matrix3(q)
    assert np.max(np.abs(np.einsum("nij,nj->ni", r, u) - v)) < 1e-13
    axis = q[:, 1:] / np.linalg.norm(q[:, 1:], axis=1, keepdims=True)
    assert np.max(np.abs(axis - unit(np.cross(u, v)))) < 1e-12
    angle = quaternion.angle_of(q)
    assert np.max(np.abs(angle - np.arccos(np.clip(np.sum(u * v, axis=1), -1, 1)))) < 1e-7


def test_between_degenerate_directions():
    u = np.array([0.3, -0.4, 0.866])
    assert np.array_equal(quaternion.between(u, u), quaternion.identity())
    q = quaternion.between(u, -u)  # antipodal: a half turn about some perpendicular, finite
    assert np.all(np.isfinite(q))
    assert abs(quaternion.angle_of(q) - np.pi) < 1e-12
    assert abs(np.dot(quaternion.to_axis_angle(q)[0], unit(u))) < 1e-12
    assert np.array_equal(quaternion.normalize(np.zeros(4)), quaternion.identity())
    assert np.array_equal(quaternion.normalize(np.full(4, np.nan)), quaternion.identity())


def test_orthonormal_after_a_million_random_drags():
    """10⁶ compositions through the arcball's own ``compose``/``between``: 100 chains of 10⁴ drags each,
    run side by side (vectorized over chains, sequential along each chain as in the viewer)."""
    rng = np.random.default_rng(3)
    chains, steps = 100, 10_000
    q = np.broadcast_to(quaternion.identity(), (chains, 4)).copy()
    for _ in range(steps):
        start = rng.normal(size=(chains, 3))
        current = start + rng.normal(scale=rng.choice([1e-6, 0.05, 1.0]), size=(chains, 3))
        q = quaternion.compose(quaternion.between(start, current), q)
    r = quaternion.to_matrix3(q)
    error = np.max(np.abs(np.einsum("nji,njk->nik", r, r) - np.eye(3)))
    assert error < 1e-12
    assert np.max(np.abs(np.linalg.det(r) - 1.0)) < 1e-12


# -- Shoemake's ball ---------------------------------------------------------------------------


@pytest.mark.parametrize("camera", CAMERAS)
def test_press_point_is_on_the_ball_under_the_mouse(camera):
    mv, pr = CAMERAS[camera]()
    rng = np.random.default_rng(4)
    cx, cy = mouse_over(CENTER, mv, pr)
    for _ in range(50):
        x, y = cx + rng.uniform(-60, 60), cy + rng.uniform(-60, 60)
        ball = make_ball()
        assert ball.press(x, y, mv, pr, VIEWPORT)
        point = ball.drag_arc(2)[0]
        assert abs(np.linalg.norm(point - CENTER) - RADIUS) < 1e-12
        win = glu.project(point, mv, pr, VIEWPORT)
        if np.hypot(x - cx, y - cy) < 25:  # well inside the ball's disc: a hit, under the pixel centre
            assert np.allclose(win[:2], (x + 0.5, H - y - 0.5), atol=1e-8)


def test_press_over_the_projected_centre_picks_the_point_facing_the_eye():
    mv, pr = perspective()
    ball = make_ball()
    ball.press(*mouse_over(CENTER, mv, pr), mv, pr, VIEWPORT)
    point = ball.drag_arc(2)[0]
    assert np.allclose(unit(point - CENTER), unit(eye_of(mv) - CENTER), atol=1e-12)


@pytest.mark.parametrize("camera", CAMERAS)
def test_a_miss_maps_to_the_silhouette(camera):
    mv, pr = CAMERAS[camera]()
    cx, cy = mouse_over(CENTER, mv, pr)
    for angle in np.linspace(0, 2 * np.pi, 13):
        ball = make_ball()
        ball.press(cx + 150 * np.cos(angle), cy + 150 * np.sin(angle), mv, pr, VIEWPORT)
        point = ball.drag_arc(2)[0]
        assert abs(np.linalg.norm(point - CENTER) - RADIUS) < 1e-12
        # On the silhouette the line of sight is tangent: perpendicular to the radius.
        sight = point - eye_of(mv) if camera == "perspective" else np.array([0.0, 0.0, -1.0])
        assert abs(np.dot(unit(sight), unit(point - CENTER))) < 1e-12
    # And the silhouette_circle the ball draws is that same curve.
    ball.set_view(mv, pr, VIEWPORT)
    rim = ball.silhouette_circle(32)
    assert rim.shape == (32, 3)
    assert np.allclose(np.linalg.norm(rim - CENTER, axis=1), RADIUS, atol=1e-12)


def test_rim_mapping_is_continuous():
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    ball = make_ball()
    ball.set_view(mv, pr, VIEWPORT)
    rx, ry = mouse_over(ball.silhouette_circle(4)[0], mv, pr)  # the right-hand rim point
    inside, outside = make_ball(), make_ball()
    inside.press(rx - 1e-4, ry, mv, pr, VIEWPORT)
    outside.press(rx + 1e-4, ry, mv, pr, VIEWPORT)
    assert np.linalg.norm(inside.drag_arc(2)[0] - outside.drag_arc(2)[0]) < 1e-2


@pytest.mark.parametrize("camera", CAMERAS)
def test_axis_is_the_plane_normal_and_angle_the_angle_between(camera):
    mv, pr = CAMERAS[camera]()
    rng = np.random.default_rng(5)
    cx, cy = mouse_over(CENTER, mv, pr)
    for _ in range(40):
        ball = make_ball()
        ball.orientation = random_rotations(rng, 1)[0]
        ball.press(cx + rng.uniform(-90, 90), cy + rng.uniform(-90, 90), mv, pr, VIEWPORT)
        ball.drag(cx + rng.uniform(-90, 90), cy + rng.uniform(-90, 90))
        start, current = ball.drag_arc(2) - CENTER
        axis, angle = quaternion.to_axis_angle(ball.drag_rotation())
        normal = unit(np.cross(start, current))
        assert np.allclose(axis, normal, atol=1e-9)
        between = np.arctan2(np.linalg.norm(np.cross(start, current)), np.dot(start, current))
        assert abs(angle - between) < 1e-12
        # The drag rotation carries the press point onto the current point.
        assert np.allclose(quaternion.to_matrix3(ball.drag_rotation()) @ start, current, atol=1e-12)


def test_gain_two_is_shoemakes_double_angle():
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    one, two = make_ball(), make_ball(gain=2.0)
    for ball in (one, two):
        ball.press(cx - 20, cy + 10, mv, pr, VIEWPORT)
        ball.drag(cx + 30, cy - 15)
    assert abs(quaternion.angle_of(two.orientation) - 2 * quaternion.angle_of(one.orientation)) < 1e-12


def test_shoemake_is_path_independent():
    mv, pr = perspective()
    rng = np.random.default_rng(6)
    cx, cy = mouse_over(CENTER, mv, pr)
    for _ in range(10):
        start, end = [(cx + rng.uniform(-200, 200), cy + rng.uniform(-150, 150)) for _ in range(2)]
        direct, wandering = make_ball(), make_ball()
        direct.press(*start, mv, pr, VIEWPORT)
        direct.drag(*end)
        wandering.press(*start, mv, pr, VIEWPORT)
        for _ in range(30):
            wandering.drag(cx + rng.uniform(-300, 300), cy + rng.uniform(-300, 300))
        wandering.drag(*end)
        assert np.max(np.abs(direct.orientation - wandering.orientation)) < 1e-12


def test_releases_compose_with_the_orientation_at_press():
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    ball = make_ball()
    ball.press(cx, cy, mv, pr, VIEWPORT)
    ball.drag(cx + 40, cy)
    ball.release()
    first = ball.orientation
    ball.press(cx, cy + 5, mv, pr, VIEWPORT)
    ball.drag(cx, cy - 35)
    expected = quaternion.compose(ball.drag_rotation(), first)
    assert np.max(np.abs(ball.orientation - expected)) < 1e-15


def test_matrix_turns_about_the_centre_and_gl_layout():
    ball = make_ball()
    ball.orientation = quaternion.from_axis_angle(unit([1.0, 2.0, 3.0]), 0.7)
    m = ball.matrix()
    assert np.allclose(m @ np.append(CENTER, 1.0), np.append(CENTER, 1.0), atol=1e-15)
    assert np.array_equal(m[:3, :3], ball.rotation_matrix()[:3, :3])
    assert np.array_equal(ball.gl_matrix(), m.T.ravel())
    assert ball.rotation_matrix().dtype == np.float64


def test_the_class_stays_orthonormal_over_a_long_random_session():
    mv, pr = perspective()
    rng = np.random.default_rng(7)
    for model in MODELS:
        ball = make_ball(model)
        for _ in range(200):
            ball.press(rng.uniform(-100, W + 100), rng.uniform(-100, H + 100), mv, pr, VIEWPORT)
            for _ in range(5):
                ball.drag(rng.uniform(-1e4, 1e4), rng.uniform(-1e4, 1e4))
            ball.release()
        r = ball.rotation_matrix()[:3, :3]
        assert np.max(np.abs(r.T @ r - np.eye(3))) < 1e-12, model


# -- degenerate input ---------------------------------------------------------------------------


@pytest.mark.parametrize("model", MODELS)
def test_press_without_motion_and_zero_length_drag_are_identity(model):
    mv, pr = perspective()
    ball = make_ball(model)
    ball.press(210, 140, mv, pr, VIEWPORT)
    ball.release()
    assert np.array_equal(ball.orientation, quaternion.identity())
    ball.press(210, 140, mv, pr, VIEWPORT)
    for _ in range(3):
        assert ball.drag(210, 140)
    assert np.array_equal(ball.orientation, quaternion.identity())
    assert np.array_equal(ball.rotation_matrix(), np.eye(4))


def test_antipodal_rim_points_give_a_finite_half_turn():
    mv, pr = orthographic()
    ball = make_ball()
    ball.press(*mouse_over(CENTER - [RADIUS, 0, 0], mv, pr), mv, pr, VIEWPORT)
    ball.drag(*mouse_over(CENTER + [RADIUS, 0, 0], mv, pr))
    q = ball.orientation
    assert np.all(np.isfinite(q))
    axis, angle = quaternion.to_axis_angle(q)
    # The rim is where the ray is tangent: its point is only sqrt(rounding) ~ 1e-8 accurate.
    assert abs(angle - np.pi) < 1e-6
    assert abs(axis[0]) < 1e-6  # a half turn about an axis perpendicular to the drag
    assert np.all(np.isfinite(ball.drag_arc(16)))


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("where", [(1e9, -1e9), (-1e30, 5.0), (np.inf, 3.0), (np.nan, 2.0), (-7e3, 9e3)])
def test_mouse_far_outside_the_window_stays_finite(model, where):
    mv, pr = perspective()
    ball = make_ball(model)
    ball.press(200, 150, mv, pr, VIEWPORT)
    ball.drag(*where)
    ball.drag(220, 160)
    assert np.all(np.isfinite(ball.orientation))
    assert np.all(np.isfinite(ball.rotation_matrix()))
    assert np.all(np.isfinite(ball.drag_arc(8)))
    fresh = make_ball(model)
    fresh.press(*where, mv, pr, VIEWPORT)
    fresh.drag(200, 150)
    assert np.all(np.isfinite(fresh.orientation))


@pytest.mark.parametrize("viewport", [(0, 0, 0, 0), (0, 0, 0, 300), (0, 0, 400, 0)])
def test_window_of_size_zero_is_ignored(viewport):
    mv, pr = perspective()
    ball = make_ball()
    assert not ball.press(10, 10, mv, pr, viewport)
    assert not ball.dragging
    assert not ball.drag(50, 50)
    ball.release()
    assert np.array_equal(ball.orientation, quaternion.identity())
    assert ball.silhouette_circle(8).shape == (0, 3)
    # Minimised mid-drag: the event is ignored, the drag survives the restore.
    ball.press(200, 150, mv, pr, VIEWPORT)
    assert not ball.drag(220, 150, mv, pr, viewport)
    assert not ball.drag(220, 150, viewport=viewport)
    assert ball.drag(220, 150, viewport=VIEWPORT)
    assert np.all(np.isfinite(ball.orientation))


def test_singular_matrices_are_ignored():
    _, pr = perspective()
    ball = make_ball()
    assert not ball.press(200, 150, np.zeros((4, 4)), pr, VIEWPORT)
    assert not ball.press(200, 150, np.full((4, 4), np.nan), pr, VIEWPORT)
    assert np.array_equal(ball.orientation, quaternion.identity())


def test_bad_construction_names_what_is_accepted():
    with pytest.raises(ValueError, match="shoemake, bell, holroyd"):
        Arcball(model="chen")
    with pytest.raises(ValueError, match="radius"):
        Arcball(radius=0.0)
    with pytest.raises(ValueError, match="constraint"):
        Arcball().constrain("diagonal")


# -- Bell's and Holroyd's trackballs -------------------------------------------------------------


def test_bell_sheet_meets_the_sphere_smoothly():
    r = 1.3
    c = r / np.sqrt(2.0)
    eps = 1e-7
    below, above = sheet_height(c - eps, r), sheet_height(c + eps, r)
    assert abs(below - above) < 1e-6
    slope_below = (sheet_height(c - eps, r) - sheet_height(c - 2 * eps, r)) / eps
    slope_above = (sheet_height(c + 2 * eps, r) - sheet_height(c + eps, r)) / eps
    assert abs(slope_below - slope_above) < 1e-5
    assert np.all(np.isfinite(sheet_height(np.array([0.0, 1e300, np.inf]), r)))


@pytest.mark.parametrize("model", ["bell", "holroyd"])
def test_incremental_trackballs_depend_on_the_path(model):
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    t = np.linspace(0, 2 * np.pi, 65)
    loop = [(cx + 30 + 50 * (np.cos(a) - 1), cy + 50 * np.sin(a)) for a in t]
    ball, reference = make_ball(model), make_ball("shoemake")
    for b in (ball, reference):
        b.press(*loop[0], mv, pr, VIEWPORT)
        for p in loop[1:]:
            b.drag(*p)
    assert quaternion.angle_of(reference.orientation) < 1e-12  # back where it started
    drift = np.degrees(quaternion.angle_of(ball.orientation))
    assert drift > 5.0


def test_bell_and_holroyd_agree_on_the_ball_and_differ_on_the_sheet():
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    near = [(cx, cy), (cx + 5, cy + 3)]
    far = [(cx + 120, cy), (cx + 160, cy + 30)]
    results = {}
    for name, path in (("near", near), ("far", far)):
        for model in ("bell", "holroyd"):
            ball = make_ball(model)
            ball.press(*path[0], mv, pr, VIEWPORT)
            ball.drag(*path[1])
            results[name, model] = ball.orientation
    assert np.max(np.abs(results["near", "bell"] - results["near", "holroyd"])) < 1e-12
    assert np.max(np.abs(results["far", "bell"] - results["far", "holroyd"])) > 1e-3


# -- constraints ---------------------------------------------------------------------------------


def test_constraint_picks_the_nearest_axis_and_rotates_about_it_only():
    mv, pr = perspective()
    rng = np.random.default_rng(8)
    axes = unit(rng.normal(size=(5, 3)))
    cx, cy = mouse_over(CENTER, mv, pr)
    for model in MODELS:
        for _ in range(20):
            ball = make_ball(model)
            ball.constrain(axes)
            free = make_ball(model)
            press = (cx + rng.uniform(-50, 50), cy + rng.uniform(-50, 50))
            free.press(*press, mv, pr, VIEWPORT)
            p = unit(free.drag_arc(2)[0] - CENTER)
            ball.press(*press, mv, pr, VIEWPORT)
            assert np.allclose(ball.axis, axes[np.argmin(np.abs(axes @ p))], atol=1e-15)
            ball.drag(cx + rng.uniform(-50, 50), cy + rng.uniform(-50, 50))
            axis, angle = quaternion.to_axis_angle(ball.drag_rotation())
            if angle > 1e-9:
                assert abs(abs(np.dot(axis, ball.axis)) - 1.0) < 1e-9


def test_view_and_object_constraints():
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    ball = make_ball()
    ball.constrain("view")
    ball.press(cx + 30, cy, mv, pr, VIEWPORT)  # right of centre: the circle of the view's y axis is nearest
    assert np.allclose(np.abs(ball.axis), [0.0, 1.0, 0.0], atol=1e-12)
    ball.release()
    ball.orientation = quaternion.from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    ball.constrain("object")  # the object's x axis now points along +y
    ball.press(cx + 30, cy, mv, pr, VIEWPORT)
    assert np.allclose(np.abs(ball.axis), [0.0, 1.0, 0.0], atol=1e-12)
    ball.constrain(None)
    ball.release()
    ball.press(cx + 30, cy, mv, pr, VIEWPORT)
    assert ball.axis is None


# -- drawing data and the stability report ------------------------------------------------------


def test_drag_arc_runs_on_the_ball_from_press_to_current():
    mv, pr = perspective()
    cx, cy = mouse_over(CENTER, mv, pr)
    ball = make_ball()
    assert ball.drag_arc(10).shape == (0, 3)
    ball.press(cx - 30, cy, mv, pr, VIEWPORT)
    ball.drag(cx + 40, cy - 20)
    arc = ball.drag_arc(10)
    assert arc.shape == (10, 3)
    assert np.allclose(np.linalg.norm(arc - CENTER, axis=1), RADIUS, atol=1e-12)
    start, current = ball.drag_arc(2) - CENTER
    assert np.allclose(arc[-1] - CENTER, current, atol=1e-12)
    ball.release()
    assert ball.drag_arc(10).shape == (0, 3)


def test_reset():
    mv, pr = perspective()
    ball = make_ball()
    ball.press(200, 150, mv, pr, VIEWPORT)
    ball.drag(260, 120)
    ball.reset()
    assert not ball.dragging
    assert np.array_equal(ball.rotation_matrix(), np.eye(4))


def test_stability_rows_all_hold():
    rows = stability_rows()
    assert {row["method"] for row in rows} == set(MODELS)
    for row in rows:
        assert set(row) == {"method", "case", "expected", "measured", "ok"}
        assert np.isfinite(row["measured"]), row
        assert row["ok"], row
