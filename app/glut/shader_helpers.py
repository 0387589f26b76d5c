"""`OpenGL.GL.shaders`' helpers on the emulation: compileShader and compileProgram written on the
emulated namespace's glCreateShader…glLinkProgram, failing as PyOpenGL's do (its
ShaderCompilationError / ShaderLinkError / ShaderValidationError with the info log). The native
pipeline keeps PyOpenGL's own (app/glut/late_binding.py, `HelperFunction`)."""

from __future__ import annotations

import sys


def _pyopengl_shaders():
    """PyOpenGL's own module, for its error classes: the program imported it (through the import
    hook, which built the stand-in from it) before it could call a helper."""
    return sys.modules["OpenGL.GL.shaders"]


class ShaderProgram(int):
    """The program's name, with the checks PyOpenGL's ShaderProgram offers."""

    gl = None

    def check_validate(self):
        self.gl.glValidateProgram(self)
        if not self.gl.glGetProgramiv(self, self.gl.GL_VALIDATE_STATUS):
            errors = _pyopengl_shaders()
            raise errors.ShaderValidationError(f"Validation failure: {self.gl.glGetProgramInfoLog(self)}")
        return self

    def check_linked(self):
        if not self.gl.glGetProgramiv(self, self.gl.GL_LINK_STATUS):
            errors = _pyopengl_shaders()
            raise errors.ShaderLinkError(f"Link failure: {self.gl.glGetProgramInfoLog(self)}")
        return self


def compile_shader(gl, source, shader_type):
    if isinstance(source, (str, bytes)):
        source = [source]
    shader = gl.glCreateShader(shader_type)
    gl.glShaderSource(shader, source)
    gl.glCompileShader(shader)
    if not gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS):
        errors = _pyopengl_shaders()
        raise errors.ShaderCompilationError(
            f"Shader compile failure (0): {gl.glGetShaderInfoLog(shader)}", source, shader_type
        )
    return shader


def compile_program(gl, *shaders, **named):
    program = ShaderProgram(gl.glCreateProgram())
    program.gl = gl
    for shader in shaders:
        gl.glAttachShader(program, shader)
    gl.glLinkProgram(program)
    if named.get("validate", True):
        program.check_validate()
    program.check_linked()
    for shader in shaders:
        gl.glDeleteShader(shader)
    return program


# The helpers the emulation provides, by HelperFunction's qualified name.
EMULATED_HELPERS = {"shaders.compileShader": compile_shader, "shaders.compileProgram": compile_program}
