"""gl-belys (lecture page 100): the lecture's point checked on the pixels of each square's centre.

One-sided lighting never shows the blue back material and lights whichever square's normal faces the
light; two-sided lighting shows the back material, with the negated normal, on back-facing squares, so
the two squares whose normal points out of their front look right from both sides."""

from __future__ import annotations

import pytest

from app.scene.headless import render_scene
from scenes.gl_belys import QUADS, GlBelys, label_text

# What each square looks like (in QUADS order: CCW +z, CCW -z, CW +z, CW -z) for a headlight.
EXPECTED = {
    ("front", False): ("green", "black", "green", "black"),
    ("front", True): ("green", "black", "black", "blue"),
    ("back", False): ("black", "green", "black", "green"),
    ("back", True): ("blue", "black", "black", "green"),
}


def classify(rgb) -> str:
    r, g, b = (int(v) for v in rgb[:3])
    if g > 200 and r < 40 and b < 40:
        return "green"
    if b > 200 and r < 40 and g < 40:
        return "blue"
    if max(r, g, b) < 20:
        return "black"  # only the global ambient 0.2 x the default material ambient 0.2 is left
    return f"rgb{(r, g, b)}"


def squares(view: str, two_side: bool) -> tuple[str, ...]:
    scene = GlBelys(view=view, two_side=two_side)
    width, height = scene.size
    image = render_scene(scene)
    return tuple(classify(image[height - 1 - y, x]) for x, y in scene.centre_pixels(width, height))


@pytest.mark.parametrize(("view", "two_side"), sorted(EXPECTED))
def test_squares_lit_as_the_lecture_says(view, two_side):
    seen = squares(view, two_side)
    names = [label_text(order, n) for order, n, _x, _y in QUADS]
    assert seen == EXPECTED[(view, two_side)], dict(zip(names, seen, strict=True))


def test_only_the_outward_normals_are_right_from_both_sides():
    """Intended look: green where the front faces you, blue where the back does (the front faces you
    when the corners run counter-clockwise on screen). Two-sided, exactly CCW n=+z and CW n=-z —
    normal out of the front — look right from both sides; one-sided, no square does."""
    colour = {"front": "green", "back": "blue"}
    right = {}
    for two_side in (False, True):
        seen = {view: squares(view, two_side) for view in ("front", "back")}
        right[two_side] = [
            all(seen[view][i] == colour[side_facing(view, i)] for view in seen) for i in range(4)
        ]
    assert right[True] == [True, False, False, True]
    assert right[False] == [False, False, False, False]


def side_facing(view: str, index: int) -> str:
    """Which side of square `index` faces the viewer: CCW squares show their front from the front."""
    order = QUADS[index][0]
    front_from_front = order == "CCW"
    return "front" if front_from_front == (view == "front") else "back"
