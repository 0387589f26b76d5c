"""Property tests over every scene parameter: any text after `--set name=` is either refused in one
line or gives values that render, on a tiny framebuffer, with finite matrices and no traceback; the
values a parameter accepts render the same on Mesa's own pipeline where Mesa can draw them."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fuzz_cases import cheap, tried
from hypothesis import given
from hypothesis import strategies as st

import app
from app.cli.args import CliError, parse_settings
from app.oracle.compare import compare_images
from app.scene.base import Param
from app.scene.headless import render_scene
from scenes import all_scenes

SCENES = all_scenes()
NAMES = sorted(SCENES)
SHIPPED_FILES = ("scenes/raytrace/whitted.toml", "scenes/raytrace/whitted.toml")
NASTY_NUMBERS = ("nan", "-nan", "inf", "-inf", "1e400", "-1e400", "1e-400", "0", "-0", "1e308", "-1e308")

number_text = st.one_of(
    st.sampled_from(NASTY_NUMBERS),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-(10**30), max_value=10**30).map(str),
)
any_text = st.one_of(
    number_text,
    st.lists(number_text, min_size=0, max_size=6).map(",".join),
    st.text(max_size=12),
    st.sampled_from(("on", "off", "yes", "true", "front", "back", "", ",", "1,,2")),
)


@pytest.mark.parametrize("scene", NAMES)
@cheap(60)
@given(data=st.data())
def test_any_set_text_is_accepted_or_refused_in_one_line(scene, data):
    cls = SCENES[scene]
    name = data.draw(st.sampled_from([*sorted(cls.params), "no_such_parameter"]), label="name")
    text = data.draw(any_text, label="text")
    tried("--set text")
    try:
        values = parse_settings(cls, [f"{name}={text}"])
    except CliError as exc:
        assert "\n" not in str(exc) and str(exc)
        return
    value = values[name]
    if isinstance(value, float | tuple):
        assert all(math.isfinite(v) for v in (value if isinstance(value, tuple) else (value,)))
    cls(**values)  # what the CLI accepted, the scene accepts


def value_of(param: Param):
    """Values the parameter accepts by its declaration, its ends and zero included."""
    if param.choices:
        return st.sampled_from(param.choices)
    if param.kind is bool:
        return st.booleans()
    low = param.minimum if param.minimum is not None else -1e6
    high = param.maximum if param.maximum is not None else 1e6
    if param.kind is int:
        return st.integers(min_value=int(low), max_value=int(high))
    number = st.one_of(
        st.floats(min_value=low, max_value=high, allow_nan=False),
        st.sampled_from([v for v in (low, high, 0.0, 1.0, -1.0) if low <= v <= high] or [low]),
    )
    if param.kind is tuple:
        return st.tuples(*[number] * len(param.default))
    return number


def scene_values(scene: str):
    cls = SCENES[scene]
    params = {}
    for name, param in cls.params.items():
        if name == "file":
            params[name] = st.sampled_from(SHIPPED_FILES)
        elif name == "view":
            params[name] = st.one_of(
                st.sampled_from(("front", "back")), st.floats(-1e6, 1e6).map(lambda v: f"{v:g}")
            )
        else:
            params[name] = value_of(param)
    return st.fixed_dictionaries({}, optional=params)


SIZES = st.one_of(
    st.tuples(st.integers(1, 48), st.integers(1, 48)),
    st.sampled_from([(1, 1), (1, 300), (300, 1), (2, 64), (64, 2)]),
)


def render_checked(scene, size):
    """render_scene, plus: the matrices the scene left are finite (no NaN reached GL)."""
    width, height = size
    with app.headless(size) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
        scene.idle(0.5)
        scene.display(gl)
        for which in (gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION_MATRIX):
            assert np.all(np.isfinite(np.asarray(gl.glGetDoublev(which), np.float64)))
        return gl.read_image()


@pytest.mark.parametrize("scene", NAMES)
@cheap(8)
@given(data=st.data())
def test_accepted_values_render_at_any_small_size(scene, data):
    cls = SCENES[scene]
    values = data.draw(scene_values(scene), label="values")
    size = data.draw(SIZES, label="size")
    tried("scene render")
    try:
        instance = cls(**values)
    except ValueError as exc:  # a combination the scene refuses (e.g. attenuation 0, 0, 0)
        assert "\n" not in str(exc)
        return
    image = render_checked(instance, size)
    assert image.shape == (size[1], size[0], 4)


NATIVE = [n for n in NAMES if n != "raytrace"]  # the ray tracer's pixels are the same bytes both ways


@pytest.mark.parametrize("scene", NATIVE)
@cheap(4)
@given(data=st.data())
def test_accepted_values_look_the_same_on_mesa(scene, data, xvfb):
    """The emulation against Mesa's fixed-function pipeline for random accepted values (those Mesa
    can draw): what the CLI lets through behaves the same way on both."""
    cls = SCENES[scene]
    values = data.draw(scene_values(scene), label="values")
    try:
        cls(**values)
    except ValueError:
        return
    defaults = {k: p.default for k, p in cls.params.items()}
    if not cls.native_can_draw({**defaults, **values}):
        return
    tried("differential render")
    size = (48, 36)
    emulated = render_scene(cls(**values), size)
    native = render_scene(cls(**values), size, fixed_function="native")
    metrics = compare_images(emulated, native)
    assert metrics["match"] >= 0.98, f"{scene} {values}: match {metrics['match']:.4f}"
