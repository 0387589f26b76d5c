"""Shared helpers for the GLSL program tests: compile and link through the gl namespace's own
glCreateShader…glLinkProgram, as C programs do (and as OpenGL.GL.shaders does on native)."""

from __future__ import annotations


def compile_shader(gl, kind, source: str) -> tuple[int, bool, str]:
    shader = gl.glCreateShader(kind)
    gl.glShaderSource(shader, source)
    gl.glCompileShader(shader)
    ok = bool(gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS))
    log = gl.glGetShaderInfoLog(shader)
    return shader, ok, log.decode() if isinstance(log, bytes) else log


def build_program(gl, vertex: str, fragment: str) -> int:
    shaders = []
    for kind, source in ((gl.GL_VERTEX_SHADER, vertex), (gl.GL_FRAGMENT_SHADER, fragment)):
        shader, ok, log = compile_shader(gl, kind, source)
        assert ok, log
        shaders.append(shader)
    program = gl.glCreateProgram()
    for shader in shaders:
        gl.glAttachShader(program, shader)
    gl.glLinkProgram(program)
    assert gl.glGetProgramiv(program, gl.GL_LINK_STATUS), gl.glGetProgramInfoLog(program)
    for shader in shaders:
        gl.glDeleteShader(shader)
    return program
