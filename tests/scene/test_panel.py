"""The parameter panel (app/scene/panel.py, panel_picture.py): every parameter, changed by keys,
typed or set by a slider, always through the parameter's own check."""

from __future__ import annotations

import numpy as np
import pytest

from app.scene.base import Param, Scene
from app.scene.panel import ParameterPanel, nice_step
from app.scene.panel_picture import draw_panel
from scenes import all_scenes


class Knobs(Scene):
    name = "knobs"
    params = {
        "colour": Param("red", "a choice", ("red", "green", "blue")),
        "on": Param(False, "a switch"),
        "count": Param(3, "an integer", minimum=1, maximum=5),
        "size": Param(1.0, "a bounded number", minimum=0.0, maximum=2.0),
        "angle": Param(0.0, "an unbounded number"),
        "where": Param((1.0, 2.0), "two numbers"),
    }

    def __init__(self, **values):
        super().__init__(**values)
        self.changed = []

    def param_changed(self, name):
        self.changed.append(name)


def at(panel, scene, name):
    panel.selected = list(scene.params).index(name)


def test_left_right_cycle_a_choice_flip_a_switch_and_step_within_the_range():
    scene, panel = Knobs(), ParameterPanel()
    assert panel.change(scene, 1) and scene["colour"] == "green"
    assert panel.change(scene, -1) and panel.change(scene, -1) and scene["colour"] == "blue"
    panel.select(scene, 1)
    assert panel.change(scene, 1) and scene["on"] is True
    panel.select(scene, 1)
    for _ in range(5):
        panel.change(scene, 1)
    assert scene["count"] == 5  # clamped at the maximum
    assert not panel.change(scene, 1)  # nothing changes beyond it
    panel.select(scene, 1)
    panel.change(scene, 1)
    assert scene["size"] == pytest.approx(1.05)  # 2 / 40
    assert scene.changed == ["colour", "colour", "colour", "on", "count", "count", "size"]


def test_up_down_wrap_around_the_parameters():
    scene, panel = Knobs(), ParameterPanel()
    panel.select(scene, -1)
    assert panel.selected_name(scene) == "where"
    panel.select(scene, 1)
    assert panel.selected_name(scene) == "colour"


def test_enter_types_a_value_checked_as_set_checks_it():
    scene, panel = Knobs(), ParameterPanel()
    at(panel, scene, "where")
    assert not panel.change(scene, 1) and "Enter" in panel.message  # a tuple is typed
    panel.start_typing(scene)
    assert panel.typing == "1,2"
    for _ in range(3):
        panel.backspace()
    panel.type_text("0.5,-3")
    assert panel.commit(scene) and scene["where"] == (0.5, -3.0)
    at(panel, scene, "count")
    panel.start_typing(scene)
    panel.type_text("9")  # "39": above the maximum
    assert not panel.commit(scene)
    assert scene["count"] == 3 and "from 1 to 5" in panel.message
    panel.start_typing(scene)
    panel.cancel()
    assert panel.typing is None and scene["count"] == 3


def test_a_slider_sets_a_bounded_number_by_its_fraction_and_nothing_else():
    scene, panel = Knobs(), ParameterPanel()
    assert panel.set_fraction(scene, "size", 0.25) and scene["size"] == pytest.approx(0.5)
    assert panel.set_fraction(scene, "size", 7.0) and scene["size"] == 2.0  # clamped to the end
    assert panel.set_fraction(scene, "count", 0.75) and scene["count"] == 4
    assert not panel.set_fraction(scene, "angle", 0.5)  # no range, no slider


def test_unbounded_numbers_step_by_a_tenth_of_their_size():
    scene, panel = Knobs(angle=200.0), ParameterPanel()
    at(panel, scene, "angle")
    panel.change(scene, 1)
    assert scene["angle"] == 220.0
    assert [nice_step(s) for s in (0.03, 0.4, 7.0, 0.0)] == [0.02, 0.5, 5.0, 1.0]


@pytest.mark.parametrize("name", sorted(all_scenes()))
def test_every_scene_parameter_has_a_row_that_fits_any_window(name):
    scene, panel = all_scenes()[name](), ParameterPanel()
    for width, height in ((1920, 1080), (400, 300), (120, 90), (1, 40)):
        picture = draw_panel(panel, scene, width, height, 24)
        assert picture.image.shape[0] <= height and picture.image.shape[1] <= width
        assert [row.name for row in picture.rows] == list(scene.params)
    big = draw_panel(panel, scene, 1920, 1080, 24)
    if scene.params:
        rows = big.rows
        assert rows[0].bottom - rows[0].top >= 0.02 * 1080  # back-row readable at 1080 lines
        assert np.unique(big.image[..., :3].reshape(-1, 3), axis=0).shape[0] > 3  # text was drawn
