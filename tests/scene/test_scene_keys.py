"""Scene keys as the window delivers them (characters as typed, space as " "): what they change."""

from __future__ import annotations

import numpy as np
import pytest

from scenes import scene_class


@pytest.mark.parametrize("name", ["gl-anim", "gl-ljus"])
def test_space_stops_the_turning_where_it_is_and_starts_it_from_there(name):
    scene = scene_class(name)(period=8.0)
    scene.idle(2.0)
    assert scene.turn() == pytest.approx(90.0)
    scene.key(" ")
    scene.idle(5.0)
    assert scene.turn() == pytest.approx(90.0)  # stopped: time passes, the pair stays
    scene.key(" ")
    scene.idle(5.0)
    assert scene.turn() == pytest.approx(90.0)  # started again from where it stood, no jump
    scene.idle(7.0)
    assert scene.turn() == pytest.approx(180.0)  # at its period: a quarter turn in 2 s


def test_gl_ljus_starts_still_and_space_sets_it_turning():
    scene = scene_class("gl-ljus")()
    scene.idle(3.0)
    assert scene.turn() == 0.0
    scene.key(" ")
    scene.idle(4.0)
    assert scene.turn() == pytest.approx(45.0)


@pytest.mark.parametrize("name", ["shading", "lighting-terms"])
def test_s_is_the_specular_switch_not_a_screenshot(name):
    scene = scene_class(name)()
    scene.key("s")
    assert scene["specular"] == "reflect"
    scene.key("s")
    assert scene["specular"] == "half"


def test_the_panel_changing_the_arcball_model_rebuilds_its_ball_keeping_the_turn():
    from app.scene.headless import replay_drag
    from app.scene.panel import ParameterPanel

    scene, panel = scene_class("arcball")(), ParameterPanel()
    replay_drag(scene, [(320, 240), (400, 200)])
    turned = np.array(scene.ball.orientation, dtype=float)
    panel.set(scene, "model", "bell")
    assert scene.ball.model == "bell"
    assert np.allclose(np.array(scene.ball.orientation, dtype=float), turned)
    assert not np.allclose(turned, np.array(scene_class("arcball")().ball.orientation, dtype=float))
