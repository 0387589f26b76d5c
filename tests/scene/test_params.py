"""Scene parameters refuse what no picture can come from: NaN and infinity (unless a parameter says it
takes them), values outside their declared range, values GL itself refuses. One line, naming the
parameter and what it accepts."""

from __future__ import annotations

import math
import re

import pytest

from app.scene.base import Param
from scenes import all_scenes

NUMERIC = [
    (scene, name)
    for scene, cls in all_scenes().items()
    for name, param in cls.params.items()
    if param.kind in (int, float, tuple) and not param.choices
]


def typed(param: Param, number: str) -> str:
    """`number` in every place of the parameter's text form."""
    return ",".join([number] * len(param.default)) if param.kind is tuple else number


@pytest.mark.parametrize("text", ["nan", "inf", "-inf", "NaN", "1e400"])
@pytest.mark.parametrize(("scene", "name"), NUMERIC)
def test_non_finite_numbers_are_refused_in_one_line(scene, name, text):
    param = all_scenes()[scene].params[name]
    with pytest.raises(ValueError) as refused:
        param.parse(name, typed(param, text))
    message = str(refused.value)
    assert message.startswith(f"parameter {name!r} takes ") and "\n" not in message


@pytest.mark.parametrize(("scene", "name"), NUMERIC)
def test_the_range_is_named_and_its_ends_are_accepted(scene, name):
    param = all_scenes()[scene].params[name]

    def with_last(number):  # the default with its last place (or itself) set to `number`
        return (*param.default[:-1], number) if param.kind is tuple else param.kind(number)

    for end, beyond in ((param.minimum, -1), (param.maximum, 1)):
        if end is None:
            continue
        param.check(name, with_last(end))
        with pytest.raises(ValueError, match=re.escape(f"{end:g}")):
            param.check(name, with_last(end + beyond * max(1.0, abs(end))))


def test_a_nan_in_one_place_of_a_tuple_is_refused():
    light = all_scenes()["gl-ljus"].params["light"]
    with pytest.raises(ValueError, match=r"not nan,0,0,0"):
        light.parse("light", "nan,0,0,0")


def test_shininess_outside_gl_range_is_refused_on_both_pipelines_alike():
    cls = all_scenes()["lighting-terms"]
    for bad in (-0.5, 128.5, math.nan):
        with pytest.raises(ValueError, match="from 0 to 128"):
            cls(shininess=bad)


@pytest.mark.parametrize("text", ["-1,0,0", "0,0,0", "1e-300,0,0"])
def test_attenuation_gl_refuses_or_divides_by_is_refused(text):
    param = all_scenes()["lighting-terms"].params["attenuation"]
    with pytest.raises(ValueError, match="parameter 'attenuation' takes"):
        param.parse("attenuation", text)
    assert param.parse("attenuation", "0,0,1e-6") == (0.0, 0.0, 1e-6)


@pytest.mark.parametrize("text", ["nan", "inf", "1e300", "sideways"])
def test_gl_belys_view_is_front_back_or_a_bounded_angle(text):
    view = all_scenes()["gl-belys"].params["view"]
    with pytest.raises(ValueError, match="front, back or an angle"):
        view.parse("view", text)
    assert view.parse("view", "-35.5") == "-35.5"


def test_a_parameter_may_say_it_takes_infinity():
    param = Param(1.0, "a distance, inf: at infinity", minimum=0.0, finite=False)
    assert param.parse("far", "inf") == math.inf
    assert "finite" not in param.describe()


def test_python_values_of_the_wrong_type_are_refused():
    cls = all_scenes()["shading"]
    with pytest.raises(ValueError, match="parameter 'slices' takes an integer"):
        cls(slices="12")


def test_a_turning_pair_with_a_tiny_period_stays_finite():
    scene = all_scenes()["gl-anim"](period=1e-300)
    scene.idle(5.0)
    assert math.isfinite(scene.turn())


@pytest.mark.parametrize("scene", ["gl-ljus", "gl-belys", "materials"])
@pytest.mark.parametrize("text", ["0,0,0,0", "1,0,0,1e-7", "0,0,0,3.5e-205"])
def test_a_light_with_no_direction_or_a_vanishing_w_is_refused(scene, text):
    """Found by the differential property test: (0, 0, 0, ~0) gave Mesa and the emulation different
    pictures, as GL leaves such a light's direction undefined."""
    light = all_scenes()[scene].params["light"]
    with pytest.raises(ValueError, match="parameter 'light' takes"):
        light.parse("light", text)
    assert light.parse("light", "0,0,1,1e-6")[3] == 1e-6
