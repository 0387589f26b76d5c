"""GLSL program objects (app/gl/glsl_calls.py, the prelude of app/gl/glsl_source.py) against Mesa's
compatibility context: the compatibility built-ins (gl_Vertex, gl_Normal, gl_Color,
gl_MultiTexCoord0, the matrices, gl_NormalMatrix, gl_LightSource, gl_FrontMaterial, gl_FragColor,
varying, texture2D) on immediate mode, GLUT solids and display lists, user uniforms, glUseProgram(0)
back to fixed function, and compile and link failures reported as Mesa reports them."""

from __future__ import annotations

import numpy as np
import pytest

import app
from tests.gl.glsl_harness import build_program, compile_shader
from tests.lighting_harness import assert_matches, camera, sphere

TOON_VERTEX = """
varying vec3 normal;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
"""
TOON_FRAGMENT = """
varying vec3 normal;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position).xyz;
    float intensity = (floor(dot(l, n) * 4.0) + 1.0) / 4.0;
    gl_FragColor = vec4(intensity, intensity * 0.5, intensity * 0.5, intensity);
}
"""
# Per-vertex diffuse lighting from the built-in light and material state, #version 120 source.
LAMBERT_VERTEX = """#version 120
attribute float unused;
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye);
    vec4 diffuse = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * max(dot(n, l), 0.0);
    gl_FrontColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient + diffuse;
    gl_FrontColor.a = 1.0;
    gl_Position = gl_ProjectionMatrix * gl_ModelViewMatrix * gl_Vertex;
}
"""
PASS_FRAGMENT = """
void main() { gl_FragColor = gl_Color; }
"""
COLOR_VERTEX = """
uniform mat4 spin;
uniform vec4 tint;
uniform float scale;
varying vec4 color;
void main() {
    color = gl_Color * tint;
    gl_Position = gl_ModelViewProjectionMatrix * (spin * vec4(gl_Vertex.xyz * scale, 1.0));
}
"""
COLOR_FRAGMENT = """
varying vec4 color;
uniform int invert;
void main() { gl_FragColor = invert == 1 ? vec4(1.0) - color : color; }
"""
TEXTURE_VERTEX = """
void main() {
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
"""
TEXTURE_FRAGMENT = """
uniform sampler2D image;
void main() { gl_FragColor = texture2D(image, gl_TexCoord[0].st).bgra; }
"""


def light(gl) -> None:
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.1, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.05, 0.0, 0.1, 1.0))


def test_the_toon_shader_of_pyopengl_demo_on_glut_solids(xvfb):
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        camera(gl, 5.0)
        gl.glUseProgram(build_program(gl, TOON_VERTEX, TOON_FRAGMENT))
        gl.glutSolidSphere(1.0, 16, 16)
        gl.glTranslatef(1.0, 0.0, 1.0)
        gl.glutSolidCube(1.0)
        gl.glUseProgram(0)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_built_in_light_and_material_state_per_vertex(shade):
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(getattr(gl, shade))
        camera(gl, 4.0)
        light(gl)
        gl.glUseProgram(build_program(gl, LAMBERT_VERTEX, PASS_FRAGMENT))
        gl.glRotatef(30.0, 1.0, 0.5, 0.0)
        sphere(gl, 1.3, slices=10, stacks=8)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_uniforms_and_back_to_fixed_function():
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        shaders = build_program(gl, COLOR_VERTEX, COLOR_FRAGMENT)
        gl.glUseProgram(shaders)
        angle = np.radians(25.0)
        spin = np.identity(4, dtype=np.float32)
        spin[:2, :2] = [[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]]
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(shaders, "spin"), 1, gl.GL_FALSE, spin)
        gl.glUniform4f(gl.glGetUniformLocation(shaders, "tint"), 1.0, 0.5, 0.8, 1.0)
        gl.glUniform1f(gl.glGetUniformLocation(shaders, "scale"), 0.7)
        gl.glUniform1f(gl.glGetUniformLocation(shaders, "not_there"), 2.0)  # location -1: ignored
        for invert, x in ((0, -0.5), (1, 0.5)):
            gl.glUniform1i(gl.glGetUniformLocation(shaders, "invert"), invert)
            gl.glBegin(gl.GL_TRIANGLES)
            for color, vertex in (
                ((1, 0, 0), (-0.6, -0.6)),
                ((0, 1, 0), (0.6, -0.6)),
                ((0, 0, 1), (0.0, 0.7)),
            ):
                gl.glColor3f(*color)
                gl.glVertex3f(vertex[0] + x, vertex[1], 0.0)
            gl.glEnd()
        gl.glUseProgram(0)  # fixed function again
        gl.glColor3f(1.0, 1.0, 0.0)
        gl.glRectf(-0.2, -0.9, 0.2, -0.7)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_a_texture_through_texture2d_and_a_display_list():
    texels = (np.arange(4 * 4 * 4, dtype=np.uint32).reshape(4, 4, 4) * 37 % 256).astype(np.uint8)

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        name = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels)
        shaders = build_program(gl, TEXTURE_VERTEX, TEXTURE_FRAGMENT)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glUseProgram(shaders)  # recorded into the list, as GL 2.0 records it
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(1.6 * s - 0.8, 1.6 * t - 0.8)
        gl.glEnd()
        gl.glUseProgram(0)
        gl.glEndList()
        gl.glCallList(1)

    assert assert_matches(program, (32, 32), at_least=1.0) == 1.0


def test_compile_and_link_failures_as_mesa_reports_them():
    logs = {}
    for mode in ("emulated", "native"):
        with app.headless(size=(8, 8), fixed_function=mode) as gl:
            broken = "\nvoid main() {\n    gl_Position = gl_Vertex;\n    undeclared;\n}\n"
            shader, ok, log = compile_shader(gl, gl.GL_VERTEX_SHADER, broken)
            assert not ok
            fragment, ok, _ = compile_shader(gl, gl.GL_FRAGMENT_SHADER, PASS_FRAGMENT)
            assert ok
            program = gl.glCreateProgram()
            gl.glAttachShader(program, shader)
            gl.glAttachShader(program, fragment)
            gl.glLinkProgram(program)
            assert not gl.glGetProgramiv(program, gl.GL_LINK_STATUS)
            logs[mode] = (log, gl.glGetProgramInfoLog(program))
            assert gl.glGetError() == gl.GL_NO_ERROR
    assert logs["emulated"] == logs["native"]
    assert logs["emulated"][0].startswith("0:4(")  # the user's own line number


def test_queries_locations_and_deletion():
    with app.headless(size=(8, 8), fixed_function="emulated") as gl:
        program = build_program(gl, COLOR_VERTEX, COLOR_FRAGMENT)
        assert gl.glIsProgram(program) and not gl.glIsShader(program)
        assert gl.glGetProgramiv(program, gl.GL_ATTACHED_SHADERS) == 2
        assert gl.glGetUniformLocation(program, "tint") >= 0
        assert gl.glGetUniformLocation(program, "gl_ModelViewProjectionMatrix") == -1
        assert gl.glGetAttribLocation(program, "gl_Vertex") == -1
        gl.glUseProgram(program)
        assert int(gl.glGetIntegerv(gl.GL_CURRENT_PROGRAM)) == program
        gl.glUseProgram(0)
        assert int(gl.glGetIntegerv(gl.GL_CURRENT_PROGRAM)) == 0
        gl.glUniform1f(0, 1.0)  # no program in use
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glUseProgram(program)
        gl.glUniform3f(gl.glGetUniformLocation(program, "tint"), 1.0, 0.5, 0.2)  # tint is a vec4
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glUniform4fv(gl.glGetUniformLocation(program, "tint"), 2, np.zeros(8, np.float32))  # not an array
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glUseProgram(0)
        broken = gl.glCreateProgram()
        gl.glUseProgram(broken)  # never linked
        assert gl.glGetError() == gl.GL_INVALID_OPERATION
        gl.glDeleteProgram(program)
        assert not gl.glIsProgram(program)
        assert gl.glGetError() == gl.GL_NO_ERROR


BUILT_INS = [
    "gl_LightSource[0].halfVector * 0.5 + 0.5",
    "gl_LightSource[1].position * 0.1 + 0.5",
    "vec4(gl_LightSource[1].spotDirection * 0.5 + 0.5, gl_LightSource[1].spotCosCutoff)",
    "vec4(gl_LightSource[1].spotExponent / 128.0, gl_LightSource[1].spotCutoff / 180.0,"
    " gl_LightSource[1].linearAttenuation, gl_LightSource[1].quadraticAttenuation)",
    "gl_FrontLightProduct[0].diffuse + gl_FrontLightProduct[1].specular * 0.5",
    "gl_BackLightProduct[1].ambient + gl_FrontLightModelProduct.sceneColor * 0.5",
    "gl_FrontMaterial.specular * 0.5 + vec4(gl_FrontMaterial.shininess / 128.0)",
    "gl_BackMaterial.diffuse + gl_LightModel.ambient * 0.5",
    "vec4(gl_NormalMatrix[0] * 0.5 + 0.5, 1.0)",
    "gl_ModelViewMatrixInverse[3] * 0.2 + 0.5",
    "gl_ModelViewProjectionMatrix[1] * 0.3 + 0.5",
    "gl_ModelViewMatrixInverseTranspose[0] * 0.5 + 0.5",
    "gl_TextureMatrix[0][3] * 0.5 + 0.5",
    "vec4(gl_Fog.color.rgb, gl_Fog.scale * 0.1) + vec4(gl_Fog.density, 0.0, gl_Fog.start * 0.1, 0.0)",
]


@pytest.mark.parametrize("expression", BUILT_INS)
def test_built_in_uniform_values_as_mesa_derives_them(expression):
    """Each built-in (lights, materials, their products, matrices, fog) drawn as a colour."""

    def program(gl):
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        gl.glRotatef(35.0, 0.3, 1.0, 0.2)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.0, -2.0, 1.5, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0.0, 0.6, -0.8))
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 40.0)
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 12.0)
        gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.3)
        gl.glLightf(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, 0.1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.4, 0.8, 0.2, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, (0.3, 0.2, 0.1, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.5, 0.4, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.3, 0.6, 0.5))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.5, 0.1, 0.3, 1.0))
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.3, 0.2, 1.0))
        gl.glFogfv(gl.GL_FOG_COLOR, (0.3, 0.6, 0.9, 1.0))
        gl.glFogf(gl.GL_FOG_START, 2.0)
        gl.glFogf(gl.GL_FOG_END, 9.0)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.4)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.3, -0.2, 0.5)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        fragment = f"void main() {{ gl_FragColor = clamp({expression}, 0.0, 1.0); }}"
        gl.glUseProgram(build_program(gl, "void main() { gl_Position = ftransform(); }", fragment))
        gl.glRectf(-0.8, -0.8, 0.8, 0.8)
        gl.glUseProgram(0)

    assert assert_matches(program, (16, 16), at_least=1.0) == 1.0


def test_the_material_under_color_material_is_refused_by_name():
    """GL's material follows each glColor under GL_COLOR_MATERIAL; the emulation batches glColor
    without a seam, so a program reading the material there is refused rather than drawn wrong."""
    with app.headless(size=(8, 8), fixed_function="emulated") as gl:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        fragment = "void main() { gl_FragColor = gl_FrontMaterial.diffuse; }"
        gl.glUseProgram(build_program(gl, "void main() { gl_Position = ftransform(); }", fragment))
        with pytest.raises(NotImplementedError, match="reading the material under GL_COLOR_MATERIAL"):
            gl.glRectf(-0.8, -0.8, 0.0, 0.8)
            gl.glFinish()
        gl.glUseProgram(0)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        assert gl.glGetError() == gl.GL_NO_ERROR


def test_a_points_size_is_gl_point_sizes():
    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        gl.glPointSize(3.0)
        vertex = "void main() { gl_Position = ftransform(); gl_PointSize = 9.0; gl_FrontColor = gl_Color; }"
        gl.glUseProgram(build_program(gl, vertex, PASS_FRAGMENT))
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1.0, 0.5, 0.0)
        gl.glVertex2f(0.13, 0.21)
        gl.glEnd()
        gl.glUseProgram(0)

    assert assert_matches(program, (16, 16), at_least=1.0) == 1.0


def test_uniform_arrays_element_by_element_and_whole():
    vertex = """
    uniform vec4 colors[3];
    uniform vec2 offsets[2];
    varying vec4 color;
    void main() {
        color = colors[int(gl_MultiTexCoord0.s)];
        gl_Position = gl_ModelViewProjectionMatrix * (gl_Vertex + vec4(offsets[1], 0.0, 0.0));
    }
    """
    fragment = "varying vec4 color; void main() { gl_FragColor = color; }"

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        shaders = build_program(gl, vertex, fragment)
        gl.glUseProgram(shaders)
        colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], dtype=np.float32)
        gl.glUniform4fv(gl.glGetUniformLocation(shaders, "colors"), 3, colors)
        gl.glUniform4f(gl.glGetUniformLocation(shaders, "colors[1]"), 0.9, 0.8, 0.1, 1.0)
        gl.glUniform2f(gl.glGetUniformLocation(shaders, "offsets[1]"), 0.2, -0.1)
        for i in range(3):
            gl.glTexCoord1f(float(i))
            gl.glRectf(-0.9 + 0.6 * i, -0.5, -0.4 + 0.6 * i, 0.5)
        gl.glUseProgram(0)
        gl.glDeleteProgram(shaders)

    assert assert_matches(program, (16, 16), at_least=1.0) == 1.0


def test_raster_operations_under_a_program_are_refused_by_name():
    """GL runs glRasterPos through the program's vertex shader and pixel rectangles' fragments through
    its fragment shader; the emulation's raster path does neither, so it refuses."""
    with app.headless(size=(8, 8), fixed_function="emulated") as gl:
        gl.glUseProgram(build_program(gl, "void main() { gl_Position = ftransform(); }", PASS_FRAGMENT))
        with pytest.raises(NotImplementedError, match="glRasterPos: a GLSL program in use"):
            gl.glRasterPos2f(0.0, 0.0)
        with pytest.raises(NotImplementedError, match="glDrawPixels: a GLSL program in use"):
            gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
        with pytest.raises(NotImplementedError, match="glBitmap: a GLSL program in use"):
            gl.glBitmap(1, 1, 0.0, 0.0, 0.0, 0.0, bytes(1))
        gl.glUseProgram(0)
        gl.glRasterPos2f(0.0, 0.0)
        assert gl.glGetError() == gl.GL_NO_ERROR


def test_vertex_arrays_and_a_glu_quadric_under_a_program():
    positions = np.array([[-0.9, -0.9, 0.0], [0.0, -0.9, 0.0], [-0.45, 0.2, 0.0]], dtype=np.float32)
    colors = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float32)
    vertex = "void main() { gl_FrontColor = gl_Color * 0.8 + 0.1; gl_Position = ftransform(); }"

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        gl.glUseProgram(build_program(gl, vertex, PASS_FRAGMENT))
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glColor3f(0.2, 0.5, 0.9)
        gl.glTranslatef(0.5, 0.4, 0.0)
        quadric = gl.gluNewQuadric()
        gl.gluDisk(quadric, 0.1, 0.5, 12, 2)
        gl.gluDeleteQuadric(quadric)
        gl.glUseProgram(0)

    assert assert_matches(program, (16, 16), at_least=1.0) == 1.0


def test_frag_coord_and_front_facing():
    fragment = """
    void main() {
        gl_FragColor = vec4(gl_FragCoord.xy / 16.0, gl_FrontFacing ? 1.0 : 0.25, 1.0);
    }
    """

    def program(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        camera(gl, 3.0)
        gl.glUseProgram(build_program(gl, "void main() { gl_Position = ftransform(); }", fragment))
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1.0, -1.0), (0.0, -1.0), (-0.5, 0.8)):  # counter-clockwise: front
            gl.glVertex2f(x, y)
        for x, y in ((0.1, -1.0), (0.6, 0.8), (1.1, -1.0)):  # clockwise: back
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glUseProgram(0)

    assert assert_matches(program, (16, 16), at_least=1.0) == 1.0


def test_the_shader_listing_shows_the_program_behind_its_prelude():
    with app.headless(size=(8, 8), fixed_function="emulated") as gl:
        gl.glUseProgram(build_program(gl, TOON_VERTEX, TOON_FRAGMENT))
        gl.glRectf(-0.5, -0.5, 0.5, 0.5)
        gl.glUseProgram(0)
        listed = [entry for entry in gl.generated_shaders() if entry[0].startswith("GLSL program")]
        assert len(listed) == 1
        _, vertex, fragment, geometry = listed[0]
        assert "#define gl_NormalMatrix dg_NormalMatrix" in vertex and TOON_VERTEX in vertex
        assert "#define gl_FragColor dg_FragColor" in fragment and geometry is None
        gl.reset_generated_shaders()
        assert not gl.generated_shaders()
