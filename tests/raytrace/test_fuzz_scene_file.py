"""Property tests over ray-tracer scene files: any text is a scene or one line naming what is wrong;
a scene that `--check` accepts traces, on the CPU and the GPU, to a picture of finite colours in
0..1 (no NaN pixel) at any small size."""

from __future__ import annotations

import math

import numpy as np
from fuzz_cases import cheap, tried
from hypothesis import given
from hypothesis import strategies as st

from app.raytrace.cpu import render_cpu
from app.raytrace.gpu import GpuTracer
from app.raytrace.scene_file import SceneFileError, parse_scene


def toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return (
            "nan"
            if math.isnan(value)
            else ("inf" if value == math.inf else "-inf" if value == -math.inf else repr(value))
        )
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return str(value)


def toml_document(tables: list[tuple[str, dict]]) -> str:
    out = []
    for header, keys in tables:
        out.append(header)
        out.extend(f"{k} = {toml_value(v)}" for k, v in keys.items())
    return "\n".join(out) + "\n"


# Scenes are drawn valid-looking first, then (half the time) one value is replaced by something odd:
# a file of only odd values would be refused at its first key and never reach the tracers.
plain = st.floats(-6, 6)
vec3 = st.lists(plain, min_size=3, max_size=3)
colour = st.lists(st.floats(0, 1), min_size=3, max_size=3)
odd = st.one_of(
    st.sampled_from([0.0, -0.0, 1e6, -1e6, 1e7, 1e-300, -1, 0, 17, 8193, 100000, True, "text", ""]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.lists(st.one_of(plain, st.floats(allow_nan=True, allow_infinity=True)), max_size=4),
    st.lists(st.integers(-2, 100000), min_size=2, max_size=2),
)

camera = st.fixed_dictionaries(
    {"eye": vec3, "look_at": vec3},
    optional={
        "up": vec3,
        "fov_y": st.floats(1, 179),
        "size": st.lists(st.integers(1, 12), min_size=2, max_size=2),
    },
)
render = st.fixed_dictionaries(
    {},
    optional={
        "max_depth": st.integers(0, 6),
        "min_weight": st.floats(0, 1),
        "background": colour,
        "ambient": colour,
        "specular": st.sampled_from(["reflect", "half"]),
        "epsilon": st.floats(1e-6, 0.1),
    },
)
light = st.fixed_dictionaries({"position": vec3}, optional={"color": colour, "attenuation": colour})
material = st.fixed_dictionaries(
    {"name": st.just("b")},
    optional={
        "diffuse": colour,
        "specular": colour,
        "shininess": st.floats(0, 128),
        "reflect": st.floats(0, 1),
        "transmit": st.floats(0, 1),
        "ior": st.floats(0.5, 3),
        "light": st.booleans(),
        "emission": colour,
    },
)
sphere = st.fixed_dictionaries(
    {"type": st.just("sphere"), "center": vec3, "radius": st.floats(0.01, 3), "material": st.just("a")}
)
plane = st.fixed_dictionaries(
    {"type": st.just("plane"), "point": vec3, "normal": vec3, "material": st.just("a")},
    optional={"checker": st.just("a"), "square": st.floats(0.1, 3)},
)
triangle = st.fixed_dictionaries(
    {"type": st.just("triangle"), "a": vec3, "b": vec3, "c": vec3, "material": st.just("a")}
)
box = st.fixed_dictionaries({"type": st.just("box"), "min": vec3, "max": vec3, "material": st.just("a")})


@st.composite
def scene_text(draw) -> str:
    tables = [("[camera]", draw(camera)), ("[render]", draw(render))]
    tables += [("[[light]]", keys) for keys in draw(st.lists(light, max_size=3))]
    tables += [("[[material]]", {"name": "a"})]
    tables += [("[[material]]", keys) for keys in draw(st.lists(material, max_size=1))]
    tables += [
        ("[[object]]", keys) for keys in draw(st.lists(st.one_of(sphere, plane, triangle, box), max_size=5))
    ]
    if draw(st.booleans()):  # one odd value somewhere
        header, keys = draw(st.sampled_from([t for t in tables if t[1]]))
        keys[draw(st.sampled_from(sorted(keys)))] = draw(odd)
    return toml_document(tables)


@cheap(300)
@given(text=st.one_of(st.text(max_size=200), st.binary(max_size=100).map(lambda b: b.decode("latin-1"))))
def test_any_text_is_a_scene_or_one_line(text):
    tried("scene file text")
    try:
        parse_scene(text, "fuzz.toml")
    except SceneFileError as exc:
        assert str(exc).startswith("fuzz.toml: ") and "\n" not in str(exc)


def checked(text):
    try:
        return parse_scene(text, "fuzz.toml")
    except SceneFileError as exc:
        message = str(exc)
        assert message.startswith("fuzz.toml: ") and "\n" not in message, message
        tried("scene file refused")
        return None


@cheap(80)
@given(text=scene_text())
def test_an_accepted_scene_traces_to_finite_colours_on_the_cpu(text):
    scene = checked(text)
    if scene is None:
        return
    tried("scene file traced (cpu)")
    width, height = scene.camera.size
    small = scene.with_overrides(size=(min(width, 12), min(height, 9)))
    image, _stats = render_cpu(small, progress=False)
    assert np.all(np.isfinite(image)) and image.min() >= 0.0 and image.max() <= 1.0


@cheap(12)
@given(text=scene_text())
def test_an_accepted_scene_traces_to_finite_colours_on_the_gpu(text, core_context):
    scene = checked(text)
    if scene is None:
        return
    tried("scene file traced (gpu)")
    small = scene.with_overrides(size=(8, 6))
    image, _stats = GpuTracer(core_context).render(small, stats=False)
    assert np.all(np.isfinite(image)) and image.min() >= 0.0 and image.max() <= 1.0
