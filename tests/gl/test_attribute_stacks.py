"""glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib (app/gl/attribute_groups.py,
app/gl/attribute_stack.py, app/gl/attribute_calls.py) against Mesa: for each group alone and for
all of them, push, change everything (tests/gl/attribute_scene.py), pop and draw — the picture and
every query equal Mesa's, so each group restores exactly its own state; with every group the
picture is the one of never having changed anything. Then the stacks' depths and errors, display
lists, and the client groups."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.gl import attribute_scene as scene
from tests.gl.test_state_queries import assert_queries_match, queries
from tests.lighting_harness import assert_matches, render

SIZE = (32, 32)
GROUPS = (
    "GL_CURRENT_BIT",
    "GL_POINT_BIT",
    "GL_LINE_BIT",
    "GL_POLYGON_BIT",
    "GL_POLYGON_STIPPLE_BIT",
    "GL_PIXEL_MODE_BIT",
    "GL_LIGHTING_BIT",
    "GL_FOG_BIT",
    "GL_DEPTH_BUFFER_BIT",
    "GL_ACCUM_BUFFER_BIT",
    "GL_STENCIL_BUFFER_BIT",
    "GL_VIEWPORT_BIT",
    "GL_TRANSFORM_BIT",
    "GL_ENABLE_BIT",
    "GL_COLOR_BUFFER_BIT",
    "GL_HINT_BIT",
    "GL_EVAL_BIT",
    "GL_LIST_BIT",
    "GL_TEXTURE_BIT",
    "GL_SCISSOR_BIT",
    "GL_ALL_ATTRIB_BITS",
)


def pushed_disturbed_popped(mask_names, disturbed=None):
    """base, glPushAttrib(the groups named), the state of the groups `disturbed` changed (all of
    them by default; a function changes its own), glPopAttrib."""

    def program(gl):
        scene.base(gl)
        mask = 0
        for name in mask_names:
            mask |= getattr(gl, name)
        gl.glPushAttrib(mask)
        if callable(disturbed):
            disturbed(gl)
        else:
            scene.disturb(gl, disturbed)
        gl.glPopAttrib()

    return program


def untouched(gl):
    scene.base(gl)
    scene.draw(gl)


def drawn_after(program):
    def drawn(gl):
        program(gl)
        scene.draw(gl)

    return drawn


@pytest.mark.parametrize("group", GROUPS)
def test_each_group_restores_exactly_its_own_state_as_mesa_does(group):
    """Everything changed, one group pushed and popped: every query equals Mesa's (what the group
    does not hold stays changed, on both pipelines). Mesa 22.3's GL_ENABLE_BIT does not restore
    the lights' enables, which GL 2.1's state tables put in it; the emulation does
    (`test_mesa_leaves_the_lights_to_the_lighting_group`)."""
    known = {"GL_LIGHT1": ([0.0], [1.0])} if group == "GL_ENABLE_BIT" else None
    assert_queries_match(pushed_disturbed_popped([group]), SIZE, known)


@pytest.mark.parametrize("group", GROUPS)
def test_each_group_popped_draws_as_if_never_changed(group):
    """The group's own state changed and popped: the picture is the untouched one, exactly, and
    matches Mesa's."""
    if group == "GL_ENABLE_BIT":
        disturbed = scene.toggle_enables
    elif group == "GL_ALL_ATTRIB_BITS":
        disturbed = None
    else:
        disturbed = [group]
    program = drawn_after(pushed_disturbed_popped([group], disturbed))
    expected = render(untouched, SIZE)
    assert (expected[..., :3] > 40).any(), "the scene draws nothing"
    np.testing.assert_array_equal(render(program, SIZE), expected)
    assert_matches(program, SIZE, at_least=0.995)


def test_two_groups_at_once_restore_the_union():
    program = pushed_disturbed_popped(["GL_LIGHTING_BIT", "GL_ENABLE_BIT", "GL_CURRENT_BIT"])
    assert_queries_match(program, SIZE)


def test_with_every_group_every_query_is_the_one_never_changed():
    assert queries(pushed_disturbed_popped(["GL_ALL_ATTRIB_BITS"]), SIZE) == queries(scene.base, SIZE)


def test_a_draw_between_push_and_pop_uses_the_changed_state_and_after_it_the_restored_one():
    """Caches keyed by state (the program for the key, the light and fog blocks, the driver's
    fragment state) are dropped at the pop: a draw with the changed state comes first."""

    def program(gl):
        scene.base(gl)
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        scene.disturb(gl, ("GL_POINT_BIT", "GL_LINE_BIT", "GL_VIEWPORT_BIT", "GL_DEPTH_BUFFER_BIT"))
        gl.glShadeModel(gl.GL_FLAT)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.3, 0.3, 1.0, 1.0))
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        scene.draw(gl)
        gl.glPopAttrib()
        gl.glEnable(gl.GL_SCISSOR_TEST)  # keep the changed picture in the left half
        gl.glScissor(16, 0, 16, 32)
        scene.draw(gl)

    assert_matches(program, SIZE)


def test_nested_pushes_pop_in_order():
    def program(gl):
        scene.base(gl)
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.2, 1.0, 0.2, 1.0))
        gl.glPushAttrib(gl.GL_LIGHTING_BIT | gl.GL_POINT_BIT)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.2, 1.0, 1.0))
        gl.glPointSize(5.0)
        gl.glPopAttrib()  # the green light, points of size 1
        scene.draw(gl)

    assert_queries_match(program, SIZE)
    assert_matches(program, SIZE)


def _error_after(gl, function, *args) -> int:
    """The GL error a call leaves: PyOpenGL raises it natively (and takes it off the flag)."""
    try:
        function(*args)
    except Exception as exc:  # OpenGL.error.GLError
        return int(getattr(exc, "err", -1))
    return gl.glGetError()


@pytest.mark.parametrize("fixed_function", ["emulated", "native"])
def test_depth_16_overflow_and_underflow(fixed_function):
    with app.headless((8, 8), backend="auto", fixed_function=fixed_function) as gl:
        assert gl.glGetIntegerv(gl.GL_MAX_ATTRIB_STACK_DEPTH) == 16
        assert gl.glGetIntegerv(gl.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH) == 16
        assert _error_after(gl, gl.glPopAttrib) == gl.GL_STACK_UNDERFLOW
        assert _error_after(gl, gl.glPopClientAttrib) == gl.GL_STACK_UNDERFLOW
        gl.glPushAttrib(0)  # an empty mask is an entry too
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 1
        for _ in range(14):
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        for _ in range(15):
            gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
        assert _error_after(gl, gl.glPushAttrib, gl.GL_POINT_BIT) == 0
        assert _error_after(gl, gl.glPushAttrib, gl.GL_POINT_BIT) == gl.GL_STACK_OVERFLOW
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
        assert _error_after(gl, gl.glPushClientAttrib, 1) == gl.GL_STACK_OVERFLOW
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 16
        assert gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH) == 16
        for _ in range(16):
            gl.glPopAttrib()
            gl.glPopClientAttrib()
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 0
        assert _error_after(gl, gl.glPopAttrib) == gl.GL_STACK_UNDERFLOW
        gl.glBegin(gl.GL_POINTS)
        gl.glPushAttrib(gl.GL_POINT_BIT)  # not between glBegin and glEnd
        assert _error_after(gl, gl.glEnd) == gl.GL_INVALID_OPERATION
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 0


def test_push_and_pop_in_a_display_list_and_the_current_values_after_it():
    """glPushAttrib/glPopAttrib are recorded and run at glCallList; a colour restored by the
    list's glPopAttrib is current after the list (the list's own vertices after the pop take it
    from the restored state, not from the list's view before)."""

    def program(gl):
        scene.base(gl)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(0.9, 0.3, 0.1)
        gl.glNewList(10, gl.GL_COMPILE)
        gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_POINT_BIT)
        gl.glColor3f(0.1, 0.3, 0.9)
        gl.glPointSize(6.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(-0.5, 0.0, 0.0)
        gl.glEnd()
        gl.glPopAttrib()
        gl.glBegin(gl.GL_POINTS)  # the colour as it was before the list ran
        gl.glVertex3f(0.5, 0.0, 0.0)
        gl.glEnd()
        gl.glEndList()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glColor3f(0.2, 0.9, 0.2)
        gl.glCallList(10)
        gl.glRectf(-0.2, -0.8, 0.2, -0.4)  # in the colour current after the list

    assert_queries_match(program, SIZE)
    assert_matches(program, SIZE)


def test_client_groups_restore_pixel_store_and_vertex_arrays():
    vertices = np.array([[-0.8, -0.8, 0.0], [0.8, -0.8, 0.0], [0.0, 0.8, 0.0]], dtype=np.float32)
    other = np.array([[-0.8, 0.8, 0.0], [0.8, 0.8, 0.0], [0.0, -0.8, 0.0]], dtype=np.float32)
    colors = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float32)

    def program(gl):
        scene.base(gl)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
        gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 7)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, other)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glPopClientAttrib()
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)  # only the pixel store
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)  # stays enabled
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glPopClientAttrib()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # the first triangle, in the current colour

    assert_queries_match(program, SIZE)
    assert_matches(program, SIZE)


def test_client_push_is_not_compiled_into_a_list():
    def program(gl):
        gl.glNewList(3, gl.GL_COMPILE)
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)  # executed now
        gl.glPushAttrib(gl.GL_POINT_BIT)  # recorded
        gl.glEndList()

    assert_queries_match(program, (8, 8))
    with app.headless((8, 8), backend="auto") as gl:
        program(gl)
        assert gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH) == 1
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 0
        gl.glCallList(3)
        assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 1
        gl.glPopAttrib()
        gl.glPopClientAttrib()


def test_mesa_brings_back_a_colour_set_after_a_state_change():
    """Where the emulation differs from Mesa 22.3, on purpose: after glPushAttrib(GL_CURRENT_BIT),
    a state change (glPointSize here), glColor and glPopAttrib, Mesa answers the restored colour
    but its vertex buffer gives the colour set inside back at the next state change. GL 2.1
    §6.1.14 restores it; the emulation does. If this fails natively, Mesa has fixed it."""

    def program(gl):
        gl.glColor3f(0.0, 0.0, 1.0)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glPointSize(3.0)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glPopAttrib()
        restored = tuple(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
        gl.glPointSize(1.0)
        return restored, tuple(gl.glGetFloatv(gl.GL_CURRENT_COLOR))

    for fixed_function, after in (("emulated", (0.0, 0.0, 1.0, 1.0)), ("native", (1.0, 0.0, 0.0, 1.0))):
        with app.headless((8, 8), backend="auto", fixed_function=fixed_function) as gl:
            assert program(gl) == ((0.0, 0.0, 1.0, 1.0), after), fixed_function


def test_mesa_leaves_the_lights_to_the_lighting_group():
    """Where the emulation differs from Mesa 22.3, on purpose: GL 2.1's table 6.x puts
    GL_LIGHTi in GL_ENABLE_BIT (and in GL_LIGHTING_BIT); Mesa's glPopAttrib restores them only
    for GL_LIGHTING_BIT. The emulation restores them with either. If this fails natively, Mesa
    has fixed it."""
    for fixed_function, after in (("emulated", (0, 1)), ("native", (1, 0))):
        with app.headless((8, 8), backend="auto", fixed_function=fixed_function) as gl:
            seen = []
            for was_on in (False, True):
                (gl.glEnable if was_on else gl.glDisable)(gl.GL_LIGHT1)
                gl.glPushAttrib(gl.GL_ENABLE_BIT)
                (gl.glDisable if was_on else gl.glEnable)(gl.GL_LIGHT1)
                gl.glPopAttrib()
                seen.append(int(bool(gl.glIsEnabled(gl.GL_LIGHT1))))
            assert tuple(seen) == after, fixed_function
            for mask in (gl.GL_LIGHTING_BIT, gl.GL_ALL_ATTRIB_BITS):  # both restore them here
                gl.glPushAttrib(mask)
                gl.glEnable(gl.GL_LIGHT1)
                gl.glPopAttrib()
                assert bool(gl.glIsEnabled(gl.GL_LIGHT1)) == bool(after[1]), fixed_function


def test_texture_bit_rebinds_a_texture_deleted_in_between():
    """The bound texture deleted after the push: the pop binds its name again, as Mesa does."""

    def program(gl):
        scene.base(gl)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glPushAttrib(gl.GL_TEXTURE_BIT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)
        gl.glDeleteTextures([1])
        gl.glPopAttrib()

    assert_queries_match(program, SIZE)
    with app.headless(SIZE, backend="auto") as gl:
        program(gl)
        assert gl.glIsTexture(1)


def test_pop_in_a_list_compiled_and_executed():
    def program(gl):
        scene.base(gl)
        gl.glPushAttrib(gl.GL_POINT_BIT | gl.GL_LIGHTING_BIT)
        gl.glNewList(20, gl.GL_COMPILE_AND_EXECUTE)
        gl.glPointSize(7.0)
        gl.glPopAttrib()
        gl.glPushAttrib(gl.GL_FOG_BIT)
        gl.glEndList()
        gl.glPopAttrib()

    assert_queries_match(program, SIZE)


def test_texture_bit_restores_the_bound_objects_parameters():
    """GL_TEXTURE_BIT saves the bound texture's parameters (filters, wraps), not only the binding:
    a magnified texture drawn after the pop is sampled as before the push, on both pipelines."""

    def program(gl):
        scene.base(gl)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glPushAttrib(gl.GL_TEXTURE_BIT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glPopAttrib()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_QUADS)  # texture 1, nearest and repeating twice across: a sharp checker
        for s, t, x, y in ((0, 0, -0.9, -0.9), (2, 0, 0.9, -0.9), (2, 2, 0.9, 0.9), (0, 2, -0.9, 0.9)):
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    assert_matches(program, SIZE, at_least=1.0)
    # Sharp: nearest sampling leaves the texture's two colours and the background (linear would
    # blend the two).
    assert len(np.unique(render(program, SIZE).reshape(-1, 4), axis=0)) == 3
