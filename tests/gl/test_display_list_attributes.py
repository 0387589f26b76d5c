"""Display lists leave to the caller what they do not set (GL 1.x §5.4): a list compiled without a
glColor draws in the colour current when it is called, and likewise the normal and the material;
what the list sets stays current after it. Each case against Mesa's own display lists."""

from __future__ import annotations

import pytest

import app
from tests.lighting_harness import assert_matches, camera

SIZE = (72, 48)
# What the list's quad sets itself, as the current values before its vertices or between them.
SETS = {
    "none": (),
    "colour": ("colour",),
    "normal": ("normal",),
    "colour inside": ("colour inside",),
    "material inside": ("material inside",),
    "all": ("colour", "normal", "material"),
}
# The current values each call is made under: colour, normal, diffuse material.
CALLS = [
    ((1.0, 0.5, 0.0), (0.0, 0.0, 1.0), (0.9, 0.9, 0.9, 1.0)),
    ((0.1, 0.3, 1.0), (0.6, 0.0, 0.8), (0.2, 0.8, 0.3, 1.0)),
    ((0.9, 0.9, 0.2), (-0.6, 0.3, 0.74), (0.8, 0.2, 0.6, 1.0)),
]


def quad(gl, sets, half=0.4) -> None:
    if "colour" in sets:
        gl.glColor3f(0.2, 0.9, 0.3)
    if "normal" in sets:
        gl.glNormal3f(0.0, 0.6, 0.8)
    if "material" in sets:
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3, 0.3, 0.9, 1.0))
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-half, -half, 0.0)
    if "colour inside" in sets:
        gl.glColor3f(0.9, 0.1, 0.8)
    if "material inside" in sets:
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.6, 0.1, 1.0))
    gl.glVertex3f(half, -half, 0.0)
    gl.glVertex3f(half, half, 0.0)
    gl.glVertex3f(-half, half, 0.0)
    gl.glEnd()


def scene(gl, lit: bool) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    camera(gl, 3.0)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))


def place(gl, column: int, row: int) -> None:
    gl.glLoadIdentity()
    gl.glTranslatef(-1.0 + column * 1.0, 0.5 - row * 1.0, -3.0)


@pytest.mark.parametrize("lit", [False, True], ids=["unlit", "lit"])
@pytest.mark.parametrize("sets", list(SETS))
def test_a_list_takes_what_it_does_not_set_from_the_call(sets, lit):
    def program(gl):
        scene(gl, lit)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        quad(gl, SETS[sets])
        gl.glEndList()
        for column, (color, normal, diffuse) in enumerate(CALLS):
            place(gl, column, 0)
            gl.glColor3f(*color)
            gl.glNormal3f(*normal)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, diffuse)
            gl.glCallList(name)
            # What the list left current draws the second row.
            place(gl, column, 1)
            quad(gl, ())

    assert_matches(program, size=SIZE)


def test_colour_material_follows_the_callers_colour():
    def program(gl):
        scene(gl, lit=True)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        quad(gl, ("normal",))
        gl.glEndList()
        for column, (color, _, _) in enumerate(CALLS):
            place(gl, column, 0)
            gl.glColor3f(*color)
            gl.glCallList(name)

    assert_matches(program, size=SIZE)


def test_nested_lists_are_called_by_name_when_played():
    def program(gl):
        scene(gl, lit=False)
        inner = gl.glGenLists(2)
        outer = inner + 1
        gl.glNewList(inner, gl.GL_COMPILE)
        gl.glColor3f(0.2, 0.9, 0.3)
        gl.glEndList()
        gl.glNewList(outer, gl.GL_COMPILE)
        quad(gl, (), half=0.2)  # the caller's colour
        gl.glCallList(inner)
        gl.glTranslatef(0.0, -1.0, 0.0)
        quad(gl, ())  # whatever the inner list left
        gl.glEndList()
        gl.glColor3f(1.0, 0.5, 0.0)
        place(gl, 0, 0)
        gl.glCallList(outer)
        gl.glNewList(inner, gl.GL_COMPILE)  # redefined: the outer list plays the new one
        gl.glEndList()
        gl.glColor3f(0.1, 0.3, 1.0)
        place(gl, 1, 0)
        gl.glCallList(outer)
        place(gl, 2, 0)
        quad(gl, ())

    assert_matches(program, size=SIZE)


@pytest.mark.parametrize("in_a_list", [False, True], ids=["called", "called from a list"])
def test_call_lists_with_a_list_base(in_a_list):
    def program(gl):
        scene(gl, lit=False)
        first = gl.glGenLists(4)
        for i in range(4):
            gl.glNewList(first + i, gl.GL_COMPILE)
            if i % 2:
                gl.glColor3f(0.2 * i, 0.9, 0.3)
            quad(gl, (), half=0.3)
            gl.glTranslatef(0.7, 0.0, 0.0)
            gl.glEndList()
        calls = first
        if in_a_list:
            calls = gl.glGenLists(1)
            gl.glNewList(calls, gl.GL_COMPILE)
            gl.glCallLists([0, 1, 2])
            gl.glEndList()
        for row, base in enumerate((first, first + 1)):
            gl.glListBase(base)
            gl.glColor3f(1.0, 0.5, 0.0)
            place(gl, 0, row)
            gl.glTranslatef(-0.3, 0.0, 0.0)
            if in_a_list:
                gl.glCallList(calls)  # the base applies when the inner glCallLists plays
            else:
                gl.glCallLists([0, 1, 2])
        gl.glListBase(0)

    assert_matches(program, size=SIZE)


def test_compile_and_execute_draws_in_the_current_colour():
    def program(gl):
        scene(gl, lit=False)
        gl.glColor3f(1.0, 0.5, 0.0)
        place(gl, 0, 0)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE_AND_EXECUTE)
        quad(gl, ())
        gl.glEndList()
        gl.glColor3f(0.1, 0.3, 1.0)
        place(gl, 1, 0)
        gl.glCallList(name)

    assert_matches(program, size=SIZE)


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_queries_while_compiling_see_the_state_outside_the_list(mode):
    """glGet runs at once while a list compiles; with GL_COMPILE_AND_EXECUTE it sees what the
    list's commands so far did, with GL_COMPILE the state as it was."""

    def program(gl):
        gl.glColor3f(1.0, 0.5, 0.0)
        name = gl.glGenLists(1)
        gl.glNewList(name, getattr(gl, mode))
        gl.glColor3f(0.25, 0.75, 0.5)
        gl.glTranslatef(1.0, 2.0, 3.0)
        color = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
        matrix = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        gl.glEndList()
        after = gl.glGetFloatv(gl.GL_CURRENT_COLOR)
        return [round(float(v), 4) for v in (*list(color), *matrix.reshape(-1), *list(after))]

    results = []
    for fixed_function in ("emulated", "native"):
        with app.headless((8, 8), fixed_function=fixed_function) as gl:
            results.append(program(gl))
            assert gl.glGetError() == 0
    assert results[0] == results[1]
