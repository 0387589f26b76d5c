"""Rendering for snapshots: the virtual clock, scripted keys, determinism, the program's own folder."""

from __future__ import annotations

import numpy as np
import pytest
from planet_program import BLACK, BLUE, PLANET, SUN, planet_pixel

from app.snapshot.program import SnapshotInputError, key_schedule, render_program


def pixel(image, at):
    x, y = at
    return tuple(int(v) for v in image[y, x])


def test_first_frame_is_the_program_after_reshape_and_display(planet_file):
    image = render_program(str(planet_file))
    assert image.shape == (30, 40, 4)
    assert pixel(image, (20, 15)) == SUN
    assert pixel(image, planet_pixel(0)) == BLUE
    assert pixel(image, planet_pixel(90)) == BLACK


def test_each_frame_is_a_sixtieth_of_a_second(planet_file):
    # frame 10 is idle(9/60): 90 degrees on; three 'd' before frame 1 are 90 degrees too
    after_ten = render_program(str(planet_file), frames=10)
    assert pixel(after_ten, planet_pixel(90)) == BLUE
    assert pixel(after_ten, planet_pixel(0)) == BLACK
    assert np.array_equal(after_ten, render_program(str(planet_file), keys="ddd"))


def test_keys_can_be_pressed_before_a_later_frame(planet_file):
    # idle sets the angle from the clock (30 degrees at frame 4): a 'd' pressed before frame 4 comes
    # after its idle and shows (60 degrees); one pressed before frame 1 is overwritten (30 degrees)
    late = render_program(str(planet_file), frames=4, keys={4: "d"})
    early = render_program(str(planet_file), frames=4, keys={1: "d"})
    assert pixel(late, planet_pixel(60)) == BLUE
    assert pixel(early, planet_pixel(30)) == BLUE


def test_named_keys_and_parameters(tmp_path):
    program = tmp_path / "named.py"
    program.write_text(PLANET.replace('if k == "d":', 'if k == "right":'))
    image = render_program(str(program), keys=["right", "right", "right"], values={"color": "1,0,0"})
    assert pixel(image, planet_pixel(90)) == (255, 0, 0, 255)


def test_the_same_program_renders_the_same_bytes_twice(tmp_path):
    # randomness and the clock are the program's usual sources of change; both are fixed
    program = tmp_path / "random_stars.py"
    program.write_text(
        PLANET.replace("from app.scene.base", "import random\nimport numpy\nfrom app.scene.base").replace(
            "        self.square(gl, 0.3)\n",
            "        self.square(gl, 0.3)\n"
            "        for _ in range(20):\n"
            "            gl.glPushMatrix()\n"
            "            gl.glTranslatef(random.uniform(-2, 2), numpy.random.uniform(-1.5, 1.5), 0)\n"
            "            self.square(gl, 0.05)\n"
            "            gl.glPopMatrix()\n",
        )
    )
    first = render_program(str(program), frames=3)
    second = render_program(str(program), frames=3)
    assert first.tobytes() == second.tobytes()
    plain = tmp_path / "plain.py"
    plain.write_text(PLANET)
    assert not np.array_equal(first, render_program(str(plain), frames=3)), "the stars were drawn"


def test_a_program_loads_its_data_files_from_its_own_folder(tmp_path, monkeypatch):
    folder = tmp_path / "student"
    folder.mkdir()
    (folder / "colour.txt").write_text("1 0 0")
    (folder / "data_planet.py").write_text(
        PLANET.replace(
            "self.angle = 0.0",
            "self.angle = 0.0\n        self.rgb = [float(v) for v in open('colour.txt').read().split()]",
        ).replace('gl.glColor3f(*self["color"])', "gl.glColor3f(*self.rgb)")
    )
    monkeypatch.chdir(tmp_path)
    image = render_program("data_planet.py", base=folder)
    assert pixel(image, planet_pixel(0)) == (255, 0, 0, 255)


@pytest.mark.parametrize(
    ("keys", "frames", "message"),
    [
        ({0: "d"}, 3, "frame 0 is not one of the frames 1..3"),
        ({4: "d"}, 3, "frame 4 is not one of the frames 1..3"),
        (42, 1, "neither a string"),
        (["d", 3], 1, "neither a string"),
    ],
)
def test_bad_keys_say_what_is_accepted(keys, frames, message):
    with pytest.raises(SnapshotInputError, match=message):
        key_schedule(keys, frames)


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ({"frames": 0}, "frames must be a whole number >= 1"),
        ({"size": (0, 10)}, "out of range"),
        ({"size": "big"}, "is not \\(width, height\\)"),
        ({"values": {"colour": (1, 0, 0)}}, "has no parameter 'colour'; accepted: color"),
        ({"values": {"color": "red"}}, "parameter 'color' takes 3 comma-separated finite numbers"),
    ],
)
def test_bad_arguments_are_one_line(planet_file, arguments, message):
    with pytest.raises(SnapshotInputError, match=message):
        render_program(str(planet_file), **arguments)


def test_a_file_that_is_not_a_program_is_named(tmp_path):
    (tmp_path / "notes.txt").write_text("not a program")
    with pytest.raises(SnapshotInputError, match="notes.txt is not a program; accepted: a .py"):
        render_program("notes.txt", base=tmp_path)
    (tmp_path / "broken.py").write_text("def display(:\n")
    with pytest.raises(SnapshotInputError, match="broken.py:1: SyntaxError"):
        render_program("broken.py", base=tmp_path)
    with pytest.raises(SnapshotInputError, match="no such program file: .*missing.py"):
        render_program("missing.py", base=tmp_path)


def test_drags_are_replayed_before_the_first_frame(tmp_path):
    program = tmp_path / "dragged.py"
    program.write_text(
        PLANET.replace(
            "    def key(self, k):",
            "    def drag(self, x, y):\n        self.angle = 3.0 * x\n\n    def key(self, k):",
        )
    )
    image = render_program(str(program), drags=[[(0, 0), (10, 4), (30, 4)]])
    assert pixel(image, planet_pixel(90)) == BLUE  # the last move, x = 30, is 90 degrees


def test_native_renders_the_same_program_on_mesas_pipeline(planet_file):
    emulated = render_program(str(planet_file), frames=3)
    native = render_program(str(planet_file), frames=3, fixed_function="native")
    assert pixel(native, planet_pixel(20)) == BLUE
    assert np.mean(np.abs(native.astype(int) - emulated.astype(int)).max(axis=2) <= 2) >= 0.999
