"""GL 2.0's shader and program objects, on the core profile.

A shader object keeps the program's source; glCompileShader compiles it, after the prelude of
app/gl/glsl_source.py, through the driver's own glCompileShader, so its status and info log are
Mesa's compiler's (with the user's line numbers). glLinkProgram links the attached vertex and
fragment shader as one moderngl program; variants for other vertex layouts (app/gl/glsl_source.py,
`Variant`) are linked when a draw first needs them. Uniform values belong to the program object
(GL keeps them across glUseProgram): glUniform stores them here, and a draw writes into the
variant it uses whatever changed since that variant last got them.

Shader and program names come from one pool, as in Mesa."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field

import moderngl

from app.enums import GL
from app.gl.glsl_source import Variant, stage_source

GL_VERTEX_SHADER, GL_FRAGMENT_SHADER = GL["GL_VERTEX_SHADER"], GL["GL_FRAGMENT_SHADER"]
STAGES = {GL_VERTEX_SHADER: "vertex", GL_FRAGMENT_SHADER: "fragment"}
GL_COMPILE_STATUS, GL_INFO_LOG_LENGTH = GL["GL_COMPILE_STATUS"], GL["GL_INFO_LOG_LENGTH"]
# glGet* answers about the program in use (app/gl/state_calls.py's QUERIES).
GLSL_QUERIES = {GL["GL_CURRENT_PROGRAM"]: lambda s: s.glsl_program.name if s.glsl_program is not None else 0}


@dataclass
class ShaderObject:
    kind: int  # GL_VERTEX_SHADER | GL_FRAGMENT_SHADER
    source: str = ""
    compiled: bool = False
    log: str = ""
    compiled_source: str | None = None  # the source the last successful compile saw
    delete_pending: bool = False
    attached_to: int = 0  # how many programs hold it


@dataclass
class ProgramObject:
    name: int = 0
    shaders: list[int] = field(default_factory=list)
    linked: bool = False
    validated: bool = False
    log: str = ""
    sources: dict[str, str] = field(default_factory=dict)  # stage -> the linked user source
    variants: dict[Variant, moderngl.Program] = field(default_factory=dict)
    locations: list[tuple[str, int]] = field(default_factory=list)  # location -> (uniform, element)
    values: dict[tuple[str, int], tuple] = field(default_factory=dict)  # location's -> (bytes, version)
    written: dict[int, dict] = field(default_factory=dict)  # variant glo -> location's -> version
    builtins: dict[int, tuple] = field(default_factory=dict)  # variant glo -> built-ins it uses
    drawn: set = field(default_factory=set)  # the variants drawn with (`python -m app shader` lists them)
    version: int = 0
    delete_pending: bool = False

    def retire(self) -> list[moderngl.Program]:
        """The linked variants, no longer this object's. They are freed with the namespace, not
        now: vertex arrays cached by program name may still name them, and a new program given
        the same name would otherwise find those."""
        retired = list(self.variants.values())
        self.variants.clear()
        self.written.clear()
        self.builtins.clear()
        return retired


def compile_log(driver, kind: int, source: str) -> tuple[bool, str]:
    """(status, info log) of `source` compiled by the driver as a `kind` shader."""
    shader = driver.glCreateShader(kind)
    try:
        raw = ctypes.c_char_p(source.encode())
        driver.glShaderSource(shader, 1, ctypes.byref(raw), None)
        driver.glCompileShader(shader)
        status, length = ctypes.c_int(0), ctypes.c_int(0)
        driver.glGetShaderiv(shader, GL_COMPILE_STATUS, ctypes.byref(status))
        driver.glGetShaderiv(shader, GL_INFO_LOG_LENGTH, ctypes.byref(length))
        log = ""
        if length.value > 1:
            buffer = ctypes.create_string_buffer(length.value)
            driver.glGetShaderInfoLog(shader, length.value, None, buffer)
            log = buffer.value.decode(errors="replace")
        return bool(status.value), log
    finally:
        driver.glDeleteShader(shader)


def link(ctx: moderngl.Context, sources: dict[str, str], variant: Variant) -> moderngl.Program:
    return ctx.program(
        vertex_shader=stage_source("vertex", sources["vertex"], variant),
        fragment_shader=stage_source("fragment", sources["fragment"], variant),
    )


def link_log(error: moderngl.Error) -> str:
    """The driver's link log from moderngl's message ("GLSL Linker failed\\n\\n<log>")."""
    text = str(error)
    head, _, rest = text.partition("\n\n")
    return (rest if head.startswith("GLSL") and rest else text).strip() + "\n"


def write_uniforms(program: ProgramObject, variant: moderngl.Program) -> None:
    """The program object's uniform values into `variant` where they changed since it got them:
    each value into its uniform from its element on (an array's other elements kept)."""
    written = program.written.setdefault(variant.glo, {})
    for (name, element), (data, version) in program.values.items():
        if written.get((name, element)) == version:
            continue
        written[(name, element)] = version
        uniform = variant.get(name, None)
        if uniform is None:
            continue
        current = uniform.read()
        if element == 0 and len(data) == len(current):
            uniform.write(data)
            continue
        size = len(current) // max(uniform.array_length, 1)
        merged = bytearray(current)
        part = data[: max(len(current) - element * size, 0)]
        merged[element * size : element * size + len(part)] = part
        uniform.write(bytes(merged))
