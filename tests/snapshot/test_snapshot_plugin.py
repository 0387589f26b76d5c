"""The gl_snapshot plugin as a course uses it, run by pytest inside pytest (pytester): update,
pass, fail with a report, unused references, tolerances, bad input."""

from __future__ import annotations

import re

import numpy as np
import pytest
from PIL import Image
from planet_program import BLUE, PLANET, SUN, planet_pixel

import app.snapshot.book  # noqa: F401 - imported once here, not again in every inner run
import app.snapshot.program  # noqa: F401


@pytest.fixture
def course(pytester):
    """A test folder with the student's program and a test of it."""
    pytester.makepyfile(planet=PLANET)
    pytester.makepyfile(
        test_planet="""
        def test_planet(gl_snapshot):
            gl_snapshot.check("planet.py")

        def test_planet_later(gl_snapshot):
            gl_snapshot.check("planet.py", frames=10)
            gl_snapshot.check("planet.py", keys="ddd", name="three_days")
        """
    )
    return pytester


def reference(pytester, name):
    return np.asarray(Image.open(pytester.path / "snapshots" / f"{name}.png").convert("RGBA"))


def pixel(image, at):
    return tuple(int(v) for v in image[at[1], at[0]])


def test_update_writes_the_references_then_they_pass(course):
    result = course.runpytest("--update-snapshots")
    result.assert_outcomes(passed=2)
    result.stdout.fnmatch_lines(
        [
            "snapshot reference new: snapshots/test_planet.png",
            "snapshot reference new: snapshots/test_planet_later.png",
            "snapshot reference new: snapshots/three_days.png",
        ]
    )
    first = reference(course, "test_planet")
    assert pixel(first, (20, 15)) == SUN and pixel(first, planet_pixel(0)) == BLUE
    assert pixel(reference(course, "test_planet_later"), planet_pixel(90)) == BLUE
    assert pixel(reference(course, "three_days"), planet_pixel(90)) == BLUE
    course.runpytest().assert_outcomes(passed=2)
    again = course.runpytest("--update-snapshots")
    again.assert_outcomes(passed=2)
    assert "snapshot reference" not in again.stdout.str()  # nothing changed, nothing rewritten


def test_a_missing_reference_fails_with_the_command_that_makes_it(course):
    result = course.runpytest()
    result.assert_outcomes(failed=2)
    result.stdout.fnmatch_lines(
        [
            "*gl_snapshot: no reference snapshots/test_planet.png; make it with: "
            "pytest test_planet.py::test_planet --update-snapshots*",
            "snapshot report: 2 failing snapshots, see snapshot-report/index.html",
        ]
    )
    assert "Traceback" not in result.stdout.str()
    assert not (course.path / "snapshots").exists()


def test_a_changed_picture_fails_with_the_match_the_worst_pixel_and_a_report(course):
    course.runpytest("--update-snapshots").assert_outcomes(passed=2)
    (course.path / "planet.py").write_text(PLANET.replace("(0.2, 0.4, 1.0)", "(1.0, 0.4, 0.2)"))
    result = course.runpytest()
    result.assert_outcomes(failed=2)
    output = result.stdout.str()
    assert re.search(
        r"snapshots/test_planet.png differs: 9\d\.\d\d % of pixels within 2/255 \(needs 99.90 %\)", output
    )
    assert "off by 204/255: reference (51, 102, 255, 255), rendered (255, 102, 51, 255)" in output
    result.stdout.fnmatch_lines(["snapshot report: 2 failing snapshots, see snapshot-report/index.html"])
    index = course.path / "snapshot-report" / "index.html"
    page = index.read_text()
    shown = re.findall(r'src="([^"]+)"', page)
    assert len(shown) == 6  # two failures (the second test stops at its first check), three pictures each
    assert "test_planet.py-test_planet.rendered.png" in shown
    image = np.asarray(Image.open(index.parent / "test_planet.py-test_planet.rendered.png").convert("RGBA"))
    assert pixel(image, planet_pixel(0)) == (255, 102, 51, 255)
    # a run of other tests leaves the report; fixed again, the tests pass and the stale report goes
    course.makepyfile(test_other="def test_other():\n    pass\n")
    course.runpytest("test_other.py").assert_outcomes(passed=1)
    assert index.is_file()
    (course.path / "planet.py").write_text(PLANET)
    course.runpytest().assert_outcomes(passed=3)
    assert not (course.path / "snapshot-report").exists()


def test_update_lists_the_references_no_test_uses_any_more(course):
    course.runpytest("--update-snapshots").assert_outcomes(passed=2)
    (course.path / "test_planet.py").write_text(
        "def test_planet(gl_snapshot):\n    gl_snapshot.check('planet.py')\n"
    )
    result = course.runpytest("--update-snapshots")
    result.assert_outcomes(passed=1)
    result.stdout.fnmatch_lines(
        [
            "snapshot references no test used (2; delete them if obsolete):",
            "  snapshots/test_planet_later.png",
            "  snapshots/three_days.png",
        ]
    )
    assert (course.path / "snapshots" / "three_days.png").exists(), "listed, never deleted"


def test_unused_references_are_not_guessed_when_not_every_test_ran(course):
    course.runpytest("--update-snapshots").assert_outcomes(passed=2)
    result = course.runpytest("--update-snapshots", "-k", "later")
    result.assert_outcomes(passed=1)
    assert "no test used" not in result.stdout.str()
    result.stdout.fnmatch_lines(
        ["snapshot references in snapshots not checked for use: not every test beside it ran"]
    )


def test_bad_input_is_one_line_naming_it(pytester):
    pytester.makefile(".txt", notes="just notes")
    pytester.makepyfile(broken="def display(:\n")
    pytester.makepyfile(
        test_bad="""
        import numpy as np

        def test_not_a_program(gl_snapshot):
            gl_snapshot.check("notes.txt")

        def test_syntax_error(gl_snapshot):
            gl_snapshot.check("broken.py")

        def test_not_an_image(gl_snapshot):
            gl_snapshot.check(np.zeros((4, 4), np.float32))

        def test_bad_tolerance(gl_snapshot):
            gl_snapshot.check(np.zeros((4, 4, 3), np.uint8), tolerance=-1)

        def test_bad_name(gl_snapshot):
            gl_snapshot.check(np.zeros((4, 4, 3), np.uint8), name="../elsewhere")

        def test_same_name_twice(gl_snapshot):
            image = np.zeros((4, 4, 3), np.uint8)
            gl_snapshot.check(image, name="one")
            gl_snapshot.check(image, name="one")
        """
    )
    result = pytester.runpytest("--update-snapshots")
    result.assert_outcomes(failed=6)
    result.stdout.fnmatch_lines_random(
        [
            "*gl_snapshot: notes.txt is not a program; accepted: a .py scene file or GLUT program*",
            "*gl_snapshot: *broken.py:1: SyntaxError: *",
            "*gl_snapshot: an image must be an (h, w, 3|4) uint8 array, not float32 (4, 4)*",
            "*gl_snapshot: tolerance must be a whole number 0..255 (of 255), not -1*",
            "*gl_snapshot: name '../elsewhere' is not a file name*",
            "*gl_snapshot: name 'one' is used twice in this test*",
        ]
    )
    assert "Traceback" not in result.stdout.str()
    assert "During handling" not in result.stdout.str()
    assert "def test_not_a_program" not in result.stdout.str(), "no test source, only the message"


def test_tolerances_per_check_and_in_the_ini_file(pytester):
    pytester.makepyfile(
        test_images="""
        import numpy as np

        def picture(changed):
            image = np.full((10, 100, 3), 100, np.uint8)
            image[0, :changed] = 103  # 3/255 off in `changed` pixels of 1000
            return image

        def test_default(gl_snapshot):
            gl_snapshot.check(picture(CHANGED), name="grey")

        def test_per_check(gl_snapshot):
            gl_snapshot.check(picture(CHANGED), name="grey", tolerance=3)
            gl_snapshot.check(picture(CHANGED), name="grey2", min_match=0.99)
        """.replace("CHANGED", "0")
    )
    pytester.runpytest("--update-snapshots").assert_outcomes(passed=2)
    (pytester.path / "snapshots" / "grey.png").rename(pytester.path / "snapshots" / "grey2.png")
    pytester.runpytest("--update-snapshots").assert_outcomes(passed=2)
    source = (pytester.path / "test_images.py").read_text()
    (pytester.path / "test_images.py").write_text(source.replace("picture(0)", "picture(5)"))
    result = pytester.runpytest()
    result.assert_outcomes(passed=1, failed=1)
    result.stdout.fnmatch_lines(["*grey.png differs: 99.50 % of pixels within 2/255 (needs 99.90 %)*"])
    pytester.makeini("[pytest]\nsnapshot_min_match = 99.5%\n")
    pytester.runpytest().assert_outcomes(passed=2)
    pytester.makeini("[pytest]\nsnapshot_tolerance = 1\nsnapshot_min_match = 0.999\n")
    pytester.runpytest().assert_outcomes(passed=1, failed=1)  # 3/255 > 1: only tolerance=3 passes


def test_bad_settings_stop_the_run_with_one_line(pytester):
    pytester.makepyfile(test_nothing="def test_nothing():\n    pass\n")
    pytester.makeini("[pytest]\nsnapshot_min_match = most\n")
    result = pytester.runpytest()
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(["*snapshot_min_match = 'most' is not a fraction 0..1*"])
    pytester.makeini("[pytest]\nsnapshot_backend = vulkan\n")
    result = pytester.runpytest()
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(["*snapshot_backend = 'vulkan' is not one of auto, egl, osmesa*"])
    pytester.makeini("[pytest]\n")
    result = pytester.runpytest("--snapshot-backend", "vulkan")
    assert result.ret == pytest.ExitCode.USAGE_ERROR


def test_a_reference_made_on_egl_passes_on_osmesa_exactly(course):
    course.runpytest("--update-snapshots", "--snapshot-backend", "egl").assert_outcomes(passed=2)
    course.makeini("[pytest]\nsnapshot_tolerance = 0\nsnapshot_min_match = 1.0\n")
    course.runpytest("--snapshot-backend", "osmesa").assert_outcomes(passed=2)


def test_the_report_folder_can_be_chosen(course):
    course.runpytest("--snapshot-report", "out/pictures").assert_outcomes(failed=2)
    assert (course.path / "out" / "pictures" / "index.html").is_file()
    assert not (course.path / "snapshot-report").exists()


def test_update_refreshes_only_what_no_longer_matches(pytester):
    pytester.makepyfile(
        test_images="""
        import numpy as np

        def test_images(gl_snapshot):
            gl_snapshot.check(np.full((4, 4, 3), SLIGHT, np.uint8), name="slight")
            gl_snapshot.check(np.full((4, 4, 3), CHANGED, np.uint8), name="changed")
        """
    )
    source = (pytester.path / "test_images.py").read_text()
    (pytester.path / "test_images.py").write_text(source.replace("SLIGHT", "100").replace("CHANGED", "100"))
    pytester.runpytest("--update-snapshots").assert_outcomes(passed=1)
    (pytester.path / "test_images.py").write_text(source.replace("SLIGHT", "102").replace("CHANGED", "103"))
    result = pytester.runpytest("--update-snapshots")
    result.assert_outcomes(passed=1)
    result.stdout.fnmatch_lines(["snapshot reference updated: snapshots/changed.png"])
    assert "slight.png" not in result.stdout.str()
    assert reference(pytester, "slight")[0, 0, 0] == 100, "within 2/255: left as it was"
    assert reference(pytester, "changed")[0, 0, 0] == 103


def test_an_unwritable_snapshots_folder_is_one_line(pytester):
    pytester.makepyfile(
        test_images="""
        import numpy as np

        def test_image(gl_snapshot):
            gl_snapshot.check(np.zeros((4, 4, 3), np.uint8), name="black")
        """
    )
    (pytester.path / "snapshots").mkdir()
    (pytester.path / "snapshots" / "black.png").mkdir()  # a folder where the file must go
    result = pytester.runpytest("--update-snapshots")
    result.assert_outcomes(failed=1)
    result.stdout.fnmatch_lines(["*gl_snapshot: cannot write '*snapshots/black.png': *"])
    assert "Traceback" not in result.stdout.str()
