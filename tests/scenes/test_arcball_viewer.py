"""The arcball viewer headless: drags turn the object exactly as the arcball says, zoom and pan keep
their promises, every key changes what it names, and no input — however degenerate — makes a NaN."""

from __future__ import annotations

import math

import numpy as np
import pytest

import app
from app.arcball import Arcball
from app.gl import glu
from app.scene.headless import Drag, render_scene, replay_drag
from app.scene.overlay import font_size_for
from scenes import all_scenes

Viewer = all_scenes()["arcball"]
SIZE = (160, 120)  # small pictures: the tests are about what changes, not about detail
WIDTH, HEIGHT = Viewer.size


class NoGL:
    """Enough of a GL namespace for reshape: the input tests need no pixels."""

    def glViewport(self, *args) -> None:
        pass


def viewer(**values):
    scene = Viewer(**values)
    scene.reshape(NoGL(), WIDTH, HEIGHT)
    return scene


def picture(scene, actions=None, size=SIZE) -> np.ndarray:
    """init, reshape, then `actions(scene)` (input between frames), display, read back."""
    with app.headless(size) as gl:
        scene.init(gl)
        scene.reshape(gl, *size)
        if actions is not None:
            actions(scene)
        scene.display(gl)
        return gl.read_image()


def expected_ball(points, model="shoemake", size=(WIDTH, HEIGHT)) -> Arcball:
    """The arcball driven directly with the viewer's documented camera (fov 30°, distance 4.5)."""
    width, height = size
    modelview = np.eye(4)
    modelview[2, 3] = -4.5
    projection = glu.perspective(30.0, width / height, 2.5, 6.5)
    ball = Arcball((0.0, 0.0, 0.0), 1.0, model)
    ball.press(*points[0], modelview, projection, (0, 0, width, height), height)
    for x, y in points[1:]:
        ball.drag(x, y)
    ball.release()
    return ball


def test_a_drag_turns_the_object_as_the_arcball_says():
    points = [(320, 240), (350, 236), (390, 220), (430, 190)]
    scene = viewer()
    replay_drag(scene, points)
    assert np.allclose(scene.ball.orientation, expected_ball(points).orientation, atol=1e-12)
    # Dragging right from the centre turns the front of the object to the right, about the view's up.
    front = scene.ball.rotation_matrix()[:3, :3] @ [0.0, 0.0, 1.0]
    assert front[0] > 0.3 and front[1] > 0.1


def test_the_picture_after_a_drag_is_the_arcballs_rotation():
    points = [(80, 60), (100, 50), (120, 40)]
    dragged = render_scene(Viewer(), SIZE, drags=[points])
    turned = Viewer()
    turned.ball.orientation = expected_ball(points, size=SIZE).orientation
    assert np.array_equal(dragged, render_scene(turned, SIZE))
    assert not np.array_equal(dragged, render_scene(Viewer(), SIZE))


def test_zero_length_drag_changes_nothing():
    scene = viewer()
    replay_drag(scene, [(300, 200), (300, 200)])
    assert np.array_equal(scene.ball.orientation, [1.0, 0.0, 0.0, 0.0])
    still = render_scene(Viewer(), SIZE, drags=[[(70, 50), (70, 50)], [(10, 10), (10, 10), (10, 10)]])
    assert np.array_equal(still, render_scene(Viewer(), SIZE))


def test_shoemake_is_path_independent_and_bell_is_not():
    straight = [(320, 240), (420, 180)]
    detour = [(320, 240), (250, 300), (480, 330), (500, 100), (420, 180)]
    for model, same in (("shoemake", True), ("bell", False), ("holroyd", False)):
        a, b = viewer(model=model), viewer(model=model)
        replay_drag(a, straight)
        replay_drag(b, detour)
        assert np.allclose(a.ball.orientation, b.ball.orientation, atol=1e-9) == same, model


def test_right_drag_and_wheel_zoom_middle_drag_pans_under_the_mouse():
    scene = viewer()
    scene.mouse(1, 1, 300, 300)
    scene.drag(300, 250)
    scene.mouse(1, 0, 300, 200)  # up: nearer
    assert scene["distance"] == pytest.approx(4.5 * math.exp(-0.5))
    before = scene["distance"]
    scene.scroll(1.0)
    assert scene["distance"] == pytest.approx(before * 0.9)
    scene.scroll(-1.0)
    assert scene["distance"] == pytest.approx(before)

    modelview, projection, viewport, _ = scene.view()
    start = glu.project([0.0, 0.0, 0.0], modelview, projection, viewport).ravel()
    scene.mouse(2, 1, 320, 240)
    scene.drag(360, 200)
    scene.mouse(2, 0, 380, 180)
    modelview, projection, viewport, _ = scene.view()
    end = glu.project([0.0, 0.0, 0.0], modelview, projection, viewport).ravel()
    # The ball's centre follows the mouse: 60 px right, 60 px up (GL's y is up, the mouse's down).
    assert end[:2] - start[:2] == pytest.approx([60.0, 60.0], abs=1e-6)


def test_a_second_button_during_a_drag_is_ignored():
    scene = viewer()
    scene.mouse(0, 1, 320, 240)
    scene.mouse(1, 1, 320, 240)
    scene.drag(400, 240)
    scene.mouse(1, 0, 400, 240)
    assert scene.ball.dragging and scene["distance"] == 4.5
    scene.mouse(0, 0, 400, 240)
    assert not scene.ball.dragging


DRAG = [(80, 60), (110, 45)]


def with_drag(scene):
    replay_drag(scene, DRAG)


# key, the values before (beyond the defaults), what the key must set, input before the key
KEYS = [
    ("f", {}, {"shading": "flat"}, None),
    ("p", {}, {"shading": "phong"}, None),
    ("g", {"shading": "flat"}, {"shading": "gouraud"}, None),
    ("m", {}, {"material": "polished_gold"}, None),
    ("M", {}, {"material": "polished_copper"}, None),
    ("o", {}, {"object": "sphere"}, None),
    ("O", {}, {"object": "tetrahedron"}, None),
    ("l", {}, {"lights": 3}, None),
    ("l", {"lights": 3}, {"lights": 1}, None),
    ("2", {"polygon": "line"}, {"two_sided": True}, None),
    ("n", {}, {"normalize": False}, None),
    ("w", {}, {"polygon": "line"}, None),
    ("w", {"polygon": "line"}, {"polygon": "point"}, None),
    ("b", {}, {"ball": True}, with_drag),
    ("h", {}, {"help": True}, None),
    ("+", {}, {"distance": 4.5 * 0.9}, None),
    ("-", {}, {"distance": 4.5 / 0.9}, None),
]


@pytest.mark.parametrize(
    ("k", "before", "after", "actions"), KEYS, ids=[f"{k}{sorted(b)}" for k, b, _, _ in KEYS]
)
def test_each_key_changes_what_it_names(k, before, after, actions):
    scene = Viewer(**before)
    unchanged = picture(Viewer(**before), actions)

    def press(s):
        if actions is not None:
            actions(s)
        s.key(k)

    changed = picture(scene, press)
    for name, value in after.items():
        assert scene[name] == pytest.approx(value) if isinstance(value, float) else scene[name] == value
    assert not np.array_equal(changed, unchanged), f"key {k!r} left the picture as it was"


def test_g_after_f_and_reset_after_moving_give_the_first_picture_back():
    first = picture(Viewer())

    def wander(s):
        replay_drag(s, DRAG)
        s.scroll(2.0)
        s.mouse(2, 1, 10, 10)
        s.mouse(2, 0, 30, 20)
        s.key("f")
        s.key("g")
        s.key("r")

    assert np.array_equal(picture(Viewer(), wander), first)


def test_model_and_constraint_keys_keep_the_orientation_and_constrain_the_next_drag():
    scene = viewer()
    replay_drag(scene, [(320, 240), (380, 200)])
    reached = scene.ball.orientation
    scene.key("a")
    assert scene["model"] == "bell" and np.allclose(scene.ball.orientation, reached)
    scene.key("a")
    scene.key("a")
    scene.key("c")
    assert scene["model"] == "shoemake" and scene["constraint"] == "view"
    assert np.allclose(scene.ball.orientation, reached)
    scene.ball.reset()
    replay_drag(scene, [(330, 250), (390, 190)])
    axis = scene.ball.axis
    assert axis is not None and np.isclose(np.max(np.abs(axis)), 1.0)  # one of the view's axes
    q = scene.ball.orientation
    assert np.allclose(np.cross(q[1:], axis), 0.0, atol=1e-12)  # the turn is about that axis alone


@pytest.mark.parametrize(("modifier", "constraint"), [("shift", "view"), ("ctrl", "object")])
def test_a_modifier_held_during_the_drag_constrains_it_to_the_nearest_axis(modifier, constraint):
    # Shoemake's axis constraints on a modifier key: about the nearest view axis (shift) or object
    # axis (ctrl) for this drag only; the next plain drag is free again.
    scene = viewer()
    replay_drag(scene, [(320, 240), (380, 200)])  # turn first, so object and view axes differ
    object_axes = scene.ball.rotation_matrix()[:3, :3].T  # rows: the object's axes seen from the view
    replay_drag(scene, Drag(((330, 250), (390, 190)), frozenset({modifier})))
    axis = scene.ball.axis
    candidates = np.eye(3) if constraint == "view" else object_axes
    assert axis is not None and np.isclose(np.max(np.abs(candidates @ axis)), 1.0)
    assert scene["constraint"] == "none"
    free = viewer()
    replay_drag(free, [(320, 240), (380, 200)])
    replay_drag(free, Drag(((330, 250), (390, 190))))
    assert not np.allclose(free.ball.orientation, scene.ball.orientation)
    assert scene.modifiers == frozenset()  # only held while the drag lasts


DEGENERATE = [
    ("nan press", lambda s: (s.mouse(0, 1, math.nan, math.nan), s.drag(10, 10), s.mouse(0, 0, 10, 10))),
    ("inf drag", lambda s: (s.mouse(0, 1, 80, 60), s.drag(math.inf, -math.inf), s.mouse(0, 0, math.nan, 0))),
    ("far outside", lambda s: replay_drag(s, [(80, 60), (1e300, -1e300), (-1e12, 5e11)])),
    ("rim to rim", lambda s: replay_drag(s, [(0, 60), (159, 60), (0, 60), (80, 0), (80, 119)])),
    ("antipodal", lambda s: replay_drag(s, [(80, 10), (80, 110)])),
    ("zoom far", lambda s: (s.mouse(1, 1, 0, 0), s.drag(0, 1e9), s.mouse(1, 0, 0, -1e9))),
    ("zoom nan", lambda s: (s.mouse(1, 1, 0, 0), s.drag(math.nan, math.nan), s.mouse(1, 0, 0, 0))),
    ("wheel", lambda s: (s.scroll(math.nan), s.scroll(math.inf), s.scroll(1e9), s.scroll(-1e9))),
    ("pan far", lambda s: (s.mouse(2, 1, 0, 0), s.drag(1e9, -1e9), s.mouse(2, 0, math.inf, 0))),
    ("minimised", lambda s: (s.reshape(NoGL(), 0, 0), replay_drag(s, [(1, 1), (5, 5)]), s.scroll(1.0))),
    ("release only", lambda s: (s.mouse(0, 0, 5, 5), s.mouse(2, 0, 5, 5), s.drag(3, 3))),
]


@pytest.mark.parametrize("actions", [a for _, a in DEGENERATE], ids=[n for n, _ in DEGENERATE])
def test_degenerate_input_stays_finite(actions):
    scene = Viewer(ball=True)
    image = picture(scene, actions)
    assert np.all(np.isfinite(scene.ball.matrix()))
    q = scene.ball.orientation
    assert abs(np.linalg.norm(q) - 1.0) < 1e-12
    assert 1.5 <= scene["distance"] <= 40.0 and np.all(np.isfinite(scene.pan))
    if scene.width > 0:
        assert image.std() > 0  # still a picture of something, not a blank or a NaN-black frame


def test_help_overlay_font_grows_with_the_window():
    lines = viewer().help_lines()
    small, large = font_size_for(lines, 640, 480), font_size_for(lines, 1920, 1080)
    assert small >= 16 and large >= 2 * small  # 1080 / 480 = 2.25


def test_native_cannot_draw_phong_only():
    assert Viewer.native_can_draw({"shading": "gouraud"}) and not Viewer.native_can_draw({"shading": "phong"})


def test_viewer_benchmark_rows_follow_the_schema(xvfb):
    from app.bench.viewer import bench_viewer

    (gouraud,) = bench_viewer(objects=["cube"], shadings=["gouraud"], repeats=2)
    assert gouraud["reference"] == "native" and set(gouraud["ms"]) == {"emulated", "native"}
    assert gouraud["ratio"] > 0 and all(v > 0 for v in gouraud["fps"].values())
    (phong,) = bench_viewer(objects=["cube"], shadings=["phong"], repeats=2)
    assert phong["reference"] == "emulated-gouraud"
