"""Property tests over what a user types on the command line: `--drag` paths, `--size` texts and
whole `render` command lines. Each either renders or ends with exit status 2 and one line; no
traceback, no partial file, nothing but the picture asked for left in the folder."""

from __future__ import annotations

import os

import numpy as np
from fuzz_cases import cheap, tried
from hypothesis import given
from hypothesis import strategies as st

from app.cli.args import CliError, parse_drag, parse_size
from app.cli.main import main
from app.scene.headless import render_scene
from scenes import all_scenes

inside = st.floats(min_value=-50, max_value=80)  # the window is 32x24: a bit beyond it too
coordinate = st.one_of(
    inside,
    inside,
    inside,
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -1.0, 1e6, -1e6, 1e7]),
)
point = st.tuples(coordinate, coordinate).map(lambda p: f"{p[0]!r},{p[1]!r}")
modifiers = st.one_of(
    st.lists(st.sampled_from(["shift", "ctrl", "alt"]), max_size=2, unique=True),
    st.lists(st.sampled_from(["meta", "", "SHIFT"]), min_size=1, max_size=1),
)
drag_text = st.tuples(modifiers, st.lists(point, min_size=1, max_size=8)).map(
    lambda t: "+".join([*t[0], ":".join(t[1])])
)


@cheap(200)
@given(text=drag_text)
def test_any_drag_text_is_a_drag_or_one_line(text):
    try:
        drag = parse_drag(text)
    except CliError as exc:
        assert "\n" not in str(exc)
        tried("--drag refused")
        return
    tried("--drag parsed")
    assert len(drag.points) >= 2 and all(abs(v) <= 1e6 for p in drag.points for v in p)


accepted_point = st.tuples(
    st.one_of(inside, st.floats(-1e6, 1e6)), st.one_of(inside, st.floats(-1e6, 1e6))
).map(lambda p: f"{p[0]!r},{p[1]!r}")
accepted_drag = st.tuples(
    st.lists(st.sampled_from(["shift", "ctrl", "alt"]), max_size=2, unique=True),
    st.lists(accepted_point, min_size=2, max_size=8),
).map(lambda t: "+".join([*t[0], ":".join(t[1])]))


@cheap(25)
@given(drags=st.lists(accepted_drag, min_size=1, max_size=3))
def test_accepted_drags_replay_and_stay_finite(drags):
    """Press, moves, release anywhere (outside the window, a million pixels away, with modifiers):
    the arcball's rotation and pan stay finite and the frame renders."""
    tried("--drag replayed")
    scene = all_scenes()["arcball"]()
    image = render_scene(scene, (32, 24), drags=[parse_drag(text) for text in drags])
    assert image.shape == (24, 32, 4)
    assert np.all(np.isfinite(scene.ball.matrix())) and np.all(np.isfinite(scene.pan))


side = st.one_of(st.integers(-3, 9000), st.sampled_from([1, 2, 8191, 8192, 8193]))
size_text = st.one_of(
    st.tuples(side, side).map(lambda s: f"{s[0]}x{s[1]}"),
    st.text(alphabet="0123456789xX -+.e", max_size=10),
)


@cheap(30)
@given(text=size_text, scene=st.sampled_from(sorted(all_scenes())))
def test_any_size_renders_or_is_refused_in_one_line(text, scene):
    try:
        size = parse_size(text)
    except CliError as exc:
        assert "\n" not in str(exc)
        tried("--size refused")
        return
    tried("--size accepted")
    width, height = size
    assert 1 <= width <= 8192 and 1 <= height <= 8192
    if width * height > 64 * 8192 or (scene == "raytrace" and width * height > 32 * 8192):
        return  # accepted; rendering that many pixels is left to test_scene_sizes.py's extremes
    image = render_scene(all_scenes()[scene](), size)
    assert image.shape == (height, width, 4)


OPTION = st.one_of(
    st.tuples(
        st.just("--set"),
        st.sampled_from(["angle", "distance", "light", "shininess", "x", ""]),
        st.sampled_from(["nan", "inf", "1", "-1", "1,2,3,0", "200", "", "1e400"]),
    ).map(lambda t: [t[0], f"{t[1]}={t[2]}"]),
    st.tuples(st.just("--time"), st.sampled_from(["0", "1.5", "nan", "inf", "-3", "x", "1e300"])).map(list),
    st.tuples(st.just("--drag"), drag_text).map(list),
    st.tuples(st.just("--backend"), st.sampled_from(["auto", "egl", "osmesa", "bogus"])).map(list),
    st.tuples(st.just("--size"), st.sampled_from(["1x1", "7x5", "0x3", "40x2", "axb", "9000x1"])).map(list),
    st.sampled_from([["--frames"], ["-x"], ["--fixed-function", "bogus"], []]),
)


@cheap(25)
@given(
    scene=st.sampled_from([*sorted(all_scenes()), "no-such-scene"]),
    options=st.lists(OPTION, max_size=4),
)
def test_any_render_command_line_writes_the_picture_or_one_line(scene, options, tmp_path, capsys):
    folder = tmp_path / "fuzz"
    folder.mkdir(exist_ok=True)
    for leftover in folder.iterdir():
        leftover.unlink()
    out = folder / "out.png"
    argv = ["render", scene, "-o", str(out), "--size", "12x9"] + [
        part for option in options for part in option
    ]
    status = main(argv)
    err = capsys.readouterr().err
    tried(f"render command line exit {status}")
    assert status in (0, 2), (argv, err)
    if status == 2:
        assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, (argv, err)
        assert os.listdir(folder) == []
    else:
        assert os.listdir(folder) == ["out.png"]
