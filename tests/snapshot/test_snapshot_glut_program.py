"""The gl_snapshot plugin checking an unmodified GLUT program, frames and keys, as a course's test
would: the references it writes pass, again and again byte for byte (the program's main loop runs
on the virtual clock), and a changed colour fails with the match, the worst pixel and a report."""

from __future__ import annotations

import re

import numpy as np

# PyOpenGL's import finder stays installed when pytester drops the modules an inner run imported,
# and a second import of OpenGL.GL then recurses: imported here once, they outlive the inner runs.
import OpenGL.GL  # noqa: F401
import OpenGL.GLU  # noqa: F401
import OpenGL.GLUT  # noqa: F401
import pytest
from PIL import Image

import app.snapshot.book  # noqa: F401 - imported once here, not again in every inner run
import app.snapshot.program  # noqa: F401

# A red square going round the middle, 10 degrees each turn of the main loop (glutTimerFunc at
# 1/60 s), 'd' moves it on by 90 degrees; a plain 40x30 window on black.
ORBIT = """
from OpenGL.GL import *
from OpenGL.GLUT import *

angle = 0.0


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(angle, 0.0, 0.0, 1.0)
    glTranslatef(0.5, 0.0, 0.0)
    glColor3f(1.0, 0.2, 0.2)
    glBegin(GL_QUADS)
    for x, y in ((-0.2, -0.2), (0.2, -0.2), (0.2, 0.2), (-0.2, 0.2)):
        glVertex2f(x, y)
    glEnd()
    glutSwapBuffers()


def tick(value):
    global angle
    angle += 10.0
    glutPostRedisplay()
    glutTimerFunc(16, tick, 0)


def keyboard(key, x, y):
    global angle
    if key == b"d":
        angle += 90.0
    glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(40, 30)
glutCreateWindow(b"orbit")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutTimerFunc(16, tick, 0)
glutMainLoop()
"""


@pytest.fixture
def course(pytester):
    pytester.makepyfile(orbit=ORBIT)
    pytester.makepyfile(
        test_orbit="""
        def test_orbit(gl_snapshot):
            gl_snapshot.check("orbit.py", frames=12)

        def test_orbit_keys(gl_snapshot):
            gl_snapshot.check("orbit.py", frames=12, keys="@6 d", name="orbit_moved")
        """
    )
    return pytester


def reference(pytester, name):
    return (pytester.path / "snapshots" / f"{name}.png").read_bytes()


def red_share(pytester, name) -> float:
    image = np.asarray(Image.open(pytester.path / "snapshots" / f"{name}.png").convert("RGB")).astype(int)
    return float(((image[..., 0] > 200) & (image[..., 1] < 80)).mean())


def test_a_glut_programs_references_pass_and_are_deterministic(course):
    course.runpytest("--update-snapshots").assert_outcomes(passed=2)
    first = {name: reference(course, name) for name in ("test_orbit", "orbit_moved")}
    assert first["test_orbit"] != first["orbit_moved"]  # the key moved the square
    for name in first:
        assert 0.02 < red_share(course, name) < 0.2  # the square is drawn
    course.runpytest().assert_outcomes(passed=2)
    course.runpytest().assert_outcomes(passed=2)
    again = course.runpytest("--update-snapshots")
    again.assert_outcomes(passed=2)
    assert "snapshot reference" not in again.stdout.str()  # rendered again: the same bytes
    assert {name: reference(course, name) for name in first} == first


def test_a_changed_colour_fails_with_the_match_the_worst_pixel_and_a_report(course):
    course.runpytest("--update-snapshots").assert_outcomes(passed=2)
    (course.path / "orbit.py").write_text(
        ORBIT.replace("glColor3f(1.0, 0.2, 0.2)", "glColor3f(0.2, 0.2, 1.0)")
    )
    result = course.runpytest()
    result.assert_outcomes(failed=2)
    output = result.stdout.str()
    assert re.search(r"snapshots/test_orbit.png differs: \d+\.\d\d % of pixels within 2/255", output)
    assert "off by 204/255: reference (255, 51, 51, 255), rendered (51, 51, 255, 255)" in output
    result.stdout.fnmatch_lines(["snapshot report: 2 failing snapshots, see snapshot-report/index.html"])
    page = (course.path / "snapshot-report" / "index.html").read_text()
    assert len(re.findall(r'src="([^"]+)"', page)) == 6  # reference, rendered, difference of each
