"""Unmodified GLUT programs of our own (tests/programs/glut/), run headless on the emulation and on
Mesa: the same pictures on frames 1 and 30, input that reaches the program's callbacks as PyOpenGL
delivers it, the virtual clock, and a clear stop where the emulation lacks a call."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from app.glut.program_scene import ProgramScene
from app.oracle.compare import compare_images
from app.programs.catalog import find_scene
from app.programs.events import parse_events
from app.programs.frames import render_frames

PROGRAMS = Path(__file__).parent / "glut"


def frames(name: str, fixed_function="emulated", count=1, keys=None, size=None):
    cls = find_scene(str(PROGRAMS / f"{name}.py"))
    kept = {}
    scene = cls()
    render_frames(
        scene,
        size or cls.size,
        fixed_function=fixed_function,
        frames=count,
        events=parse_events(keys),
        on_frame=lambda n, image: kept.__setitem__(n, image),
    )
    return kept, scene


def test_a_glut_program_is_found_as_a_scene_of_its_own():
    cls = find_scene(str(PROGRAMS / "spinning.py"))
    assert issubclass(cls, ProgramScene)
    assert cls.name == "spinning" and tuple(cls.size) == (64, 48)  # glutInitWindowSize, read from the source


@pytest.mark.parametrize(
    "name", ["hello", "spinning", "text", "fonts", "strokes", "arguments", "multitexture_arb"]
)
def test_frames_1_and_30_match_mesa(xvfb, name):
    emulated, _ = frames(name, "emulated", 30)
    native, _ = frames(name, "native", 30)
    for n in (1, 30):
        assert compare_images(emulated[n], native[n])["match"] >= 0.995, f"{name} frame {n}"
    assert emulated[1][..., :3].max() > 0  # something was drawn


def test_hello_draws_its_white_rectangle():
    picture = frames("hello")[0][1]
    assert tuple(picture[20, 20, :3]) == (255, 255, 255)  # the middle of glOrtho(0, 1)'s square
    assert tuple(picture[2, 2, :3]) == (0, 0, 0)


def test_the_timer_turns_the_teapot_on_the_virtual_clock():
    pictures, scene = frames("spinning", count=30)
    assert not np.array_equal(pictures[1], pictures[30])
    # time.time() in the program follows the 1/60 s turns: the 50 ms timer fires on turns 4, 7, …
    log = scene.runtime.callback("display").__globals__["log"]
    assert log[:3] == [
        pytest.approx(3 / 60, abs=1e-3),
        pytest.approx(6 / 60, abs=1e-3),
        pytest.approx(9 / 60, abs=1e-3),
    ]


def red_and_blue(picture) -> tuple[int, int]:
    rgb = picture[..., :3].astype(int)
    return int((rgb[..., 0] > rgb[..., 2] + 40).sum()), int((rgb[..., 2] > rgb[..., 0] + 40).sum())


def test_a_key_reaches_the_keyboard_callback_as_bytes():
    red_first, _ = red_and_blue(frames("spinning")[0][1])
    picture = frames("spinning", keys="c")[0][1]
    red, blue = red_and_blue(picture)
    assert red_first > 100 and red == 0 and blue > 100


def test_the_menu_and_the_arrow_keys_reach_their_callbacks(xvfb):
    assert red_and_blue(frames("spinning", keys="menu=2")[0][1])[0] == 0
    straight, tilted = frames("spinning")[0][1], frames("spinning", keys="up")[0][1]
    assert not np.array_equal(straight, tilted)
    native = frames("spinning", "native", keys="menu=2 up")[0][1]
    emulated = frames("spinning", keys="menu=2 up")[0][1]
    assert compare_images(emulated, native)["match"] >= 0.995


def test_sys_exit_in_a_callback_ends_the_program_and_keeps_its_last_frame():
    pictures, scene = frames("spinning", count=10, keys="@5 q")
    assert scene.exited
    assert np.array_equal(pictures[4], pictures[10])
    assert not np.array_equal(pictures[1], pictures[4])


def test_a_call_the_emulation_lacks_stops_the_program_naming_call_and_line():
    with pytest.raises(NotImplementedError, match=r"glClearAccum \(missing\.py:9\) is not emulated yet"):
        frames("missing")


def test_mesa_runs_what_the_emulation_lacks():
    picture = frames("missing", "native")[0][1]
    assert picture[..., :3].max() == 255


def test_the_native_path_leaves_pyopengl_its_own_modules(xvfb):
    import sys

    frames("spinning", "native")
    frames("spinning", "emulated")
    from OpenGL import GL

    assert sys.modules["OpenGL.GL"] is GL and type(GL.glBegin).__module__.startswith("OpenGL")


def test_render_spec_is_the_command_lines_picture(tmp_path):
    import subprocess
    import sys

    from PIL import Image

    from app.programs.frames import render_spec

    program = str(PROGRAMS / "spinning.py")
    ours = render_spec(program, frames=5, keys="@3 c")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "app",
            "render",
            program,
            "-o",
            str(tmp_path / "s.png"),
            "--frames",
            "5",
            "--keys",
            "@3 c",
        ],
        check=True,
        capture_output=True,
    )
    assert np.array_equal(ours, np.asarray(Image.open(tmp_path / "s.png")))
