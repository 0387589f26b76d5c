"""GL 2.0's GLSL entry points: shader and program objects (app/gl/glsl_objects.py), glUseProgram,
uniforms and attribute locations. With a program in use, draws take its program in place of the
fixed-function one (app/gl/glsl_drawing.py); glUseProgram(0) returns to fixed function.

Object commands run at once, not into a display list (GL 2.1 §5.4 lists them); glUseProgram and
glUniform* are recorded like any other command."""

from __future__ import annotations

import moderngl
import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.glsl_objects import STAGES, ProgramObject, ShaderObject, compile_log, link, link_log
from app.gl.glsl_source import Variant, stage_source

GL_DELETE_STATUS, GL_COMPILE_STATUS = GL["GL_DELETE_STATUS"], GL["GL_COMPILE_STATUS"]
GL_INFO_LOG_LENGTH, GL_SHADER_SOURCE_LENGTH = GL["GL_INFO_LOG_LENGTH"], GL["GL_SHADER_SOURCE_LENGTH"]
GL_SHADER_TYPE, GL_LINK_STATUS = GL["GL_SHADER_TYPE"], GL["GL_LINK_STATUS"]
GL_VALIDATE_STATUS, GL_ATTACHED_SHADERS = GL["GL_VALIDATE_STATUS"], GL["GL_ATTACHED_SHADERS"]
GL_ACTIVE_UNIFORMS, GL_ACTIVE_ATTRIBUTES = GL["GL_ACTIVE_UNIFORMS"], GL["GL_ACTIVE_ATTRIBUTES"]
BUILT_IN_INPUTS = {"in_position": "gl_Vertex", "in_normal": "gl_Normal", "in_color": "gl_Color"}
BUILT_IN_INPUTS["in_texcoord0"] = "gl_MultiTexCoord0"


def _text(source) -> str:
    """glShaderSource's strings (str, bytes, or a list of them) as one text."""
    if isinstance(source, (str, bytes)):
        source = [source]
    return "".join(s.decode() if isinstance(s, bytes) else str(s) for s in source)


class GlslCalls:
    # --- the objects ------------------------------------------------------------------------
    def _glsl_object(self, function: str, name, kind):
        found = self.glsl_objects.get(int(name)) if name else None
        if found is None:
            self.errors.record("GL_INVALID_VALUE", f"{function}: {name} names no shader or program object")
            return None
        if not isinstance(found, kind):
            self.errors.record("GL_INVALID_OPERATION", f"{function}: {name} is not a {kind.__name__}")
            return None
        return found

    def _new_name(self, obj) -> int:
        name = self.glsl_next_name
        self.glsl_next_name += 1
        self.glsl_objects[name] = obj
        return name

    @command(compiled=IMMEDIATE)
    def glCreateShader(self, kind) -> int:
        if kind not in STAGES:
            if kind in GL.values():
                raise unsupported("glCreateShader", f"shader type {kind} (vertex and fragment are)")
            self.errors.record("GL_INVALID_ENUM", f"glCreateShader({kind})")
            return 0
        return self._new_name(ShaderObject(int(kind)))

    @command(compiled=IMMEDIATE)
    def glShaderSource(self, shader, source, *lengths) -> None:
        found = self._glsl_object("glShaderSource", shader, ShaderObject)
        if found is not None:
            # PyOpenGL's glShaderSource(shader, strings) and C's glShaderSource(shader, n, strings, lengths)
            found.source = _text(lengths[0] if isinstance(source, int) and lengths else source)

    @command(compiled=IMMEDIATE)
    def glCompileShader(self, shader) -> None:
        found = self._glsl_object("glCompileShader", shader, ShaderObject)
        if found is None:
            return
        stage = STAGES[found.kind]
        found.compiled, found.log = compile_log(self.driver, found.kind, stage_source(stage, found.source))
        found.compiled_source = found.source if found.compiled else None

    @command(compiled=IMMEDIATE)
    def glCreateProgram(self) -> int:
        owner = ProgramObject()
        owner.name = self._new_name(owner)
        return owner.name

    @command(compiled=IMMEDIATE)
    def glAttachShader(self, program, shader) -> None:
        owner = self._glsl_object("glAttachShader", program, ProgramObject)
        found = self._glsl_object("glAttachShader", shader, ShaderObject)
        if owner is None or found is None:
            return
        if int(shader) in owner.shaders:
            return self.errors.record(
                "GL_INVALID_OPERATION", "glAttachShader: the shader is attached already"
            )
        owner.shaders.append(int(shader))
        found.attached_to += 1

    @command(compiled=IMMEDIATE)
    def glDetachShader(self, program, shader) -> None:
        owner = self._glsl_object("glDetachShader", program, ProgramObject)
        if owner is None:
            return
        if int(shader) not in owner.shaders:
            return self.errors.record("GL_INVALID_OPERATION", "glDetachShader: the shader is not attached")
        owner.shaders.remove(int(shader))
        found = self.glsl_objects[int(shader)]
        found.attached_to -= 1
        if found.delete_pending and not found.attached_to:
            del self.glsl_objects[int(shader)]

    @command(compiled=IMMEDIATE)
    def glLinkProgram(self, program) -> None:
        owner = self._glsl_object("glLinkProgram", program, ProgramObject)
        if owner is None:
            return
        shaders = [self.glsl_objects[name] for name in owner.shaders]
        stages: dict[str, list[ShaderObject]] = {}
        for shader in shaders:
            stages.setdefault(STAGES[shader.kind], []).append(shader)
        if any(len(same) > 1 for same in stages.values()):
            raise unsupported("glLinkProgram", "more than one shader of a stage in a program")
        self.glsl_retired += owner.retire()
        owner.linked, owner.validated, owner.locations, owner.values = False, False, [], {}
        if any(not shader.compiled for shader in shaders):
            owner.log = "error: linking with uncompiled/unspecialized shader"
            return
        if set(stages) != {"vertex", "fragment"}:
            raise unsupported("glLinkProgram", "a program without both a vertex and a fragment shader")
        owner.sources = {stage: same[0].compiled_source for stage, same in stages.items()}
        try:
            owner.variants[Variant()] = link(self.ctx, owner.sources, Variant())
        except Exception as error:  # moderngl.Error: the driver's link log
            owner.log = link_log(error)
            return
        owner.linked, owner.log = True, ""
        if self.state.glsl_program is owner:  # relinking the program in use puts the new one in use
            self.state.glsl_program = owner

    @command(compiled=IMMEDIATE)
    def glValidateProgram(self, program) -> None:
        owner = self._glsl_object("glValidateProgram", program, ProgramObject)
        if owner is not None:
            owner.validated = owner.linked

    @command()
    def glUseProgram(self, program) -> None:
        owner = None
        if program:
            owner = self._glsl_object("glUseProgram", program, ProgramObject)
            if owner is None:
                return
            if not owner.linked:
                return self.errors.record("GL_INVALID_OPERATION", "glUseProgram: the program is not linked")
        previous, self.state.glsl_program = self.state.glsl_program, owner
        if previous is not None and previous is not owner and previous.delete_pending:
            # glDeleteProgram of the program in use takes effect when it is no longer in use.
            self._forget_program(previous.name)

    @command(compiled=IMMEDIATE)
    def glDeleteShader(self, shader) -> None:
        if not shader:
            return
        found = self._glsl_object("glDeleteShader", shader, ShaderObject)
        if found is None:
            return
        found.delete_pending = True
        if not found.attached_to:
            del self.glsl_objects[int(shader)]

    @command(compiled=IMMEDIATE)
    def glDeleteProgram(self, program) -> None:
        if not program:
            return
        owner = self._glsl_object("glDeleteProgram", program, ProgramObject)
        if owner is None:
            return
        owner.delete_pending = True
        if self.state.glsl_program is not owner:  # a program in use goes when it is no longer
            self._forget_program(int(program))

    def _forget_program(self, name: int) -> None:
        owner = self.glsl_objects.pop(name)
        for shader in owner.shaders:
            found = self.glsl_objects.get(shader)
            if found is not None:
                found.attached_to -= 1
                if found.delete_pending and not found.attached_to:
                    del self.glsl_objects[shader]
        self.glsl_retired += owner.retire()

    @command(flush=False, compiled=IMMEDIATE)
    def glIsShader(self, name) -> bool:
        return isinstance(self.glsl_objects.get(int(name or 0)), ShaderObject)

    @command(flush=False, compiled=IMMEDIATE)
    def glIsProgram(self, name) -> bool:
        return isinstance(self.glsl_objects.get(int(name or 0)), ProgramObject)

    # --- queries ----------------------------------------------------------------------------
    @command(flush=False, compiled=IMMEDIATE)
    def glGetShaderiv(self, shader, pname, params=None):
        found = self._glsl_object("glGetShaderiv", shader, ShaderObject)
        if found is None:
            return 0
        answers = {
            GL_SHADER_TYPE: found.kind,
            GL_DELETE_STATUS: int(found.delete_pending),
            GL_COMPILE_STATUS: int(found.compiled),
            GL_INFO_LOG_LENGTH: len(found.log) + 1 if found.log else 0,
            GL_SHADER_SOURCE_LENGTH: len(found.source) + 1 if found.source else 0,
        }
        if pname not in answers:
            self.errors.record("GL_INVALID_ENUM", f"glGetShaderiv(pname {pname})")
            return 0
        return _answer(answers[pname], params)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetProgramiv(self, program, pname, params=None):
        owner = self._glsl_object("glGetProgramiv", program, ProgramObject)
        if owner is None:
            return 0
        base = owner.variants.get(Variant())
        answers = {
            GL_DELETE_STATUS: int(owner.delete_pending),
            GL_LINK_STATUS: int(owner.linked),
            GL_VALIDATE_STATUS: int(owner.validated),
            GL_INFO_LOG_LENGTH: len(owner.log) + 1 if owner.log else 0,
            GL_ATTACHED_SHADERS: len(owner.shaders),
            GL_ACTIVE_UNIFORMS: len(_user_uniforms(base)) if base else 0,
            GL_ACTIVE_ATTRIBUTES: len(_attributes(base)) if base else 0,
        }
        if pname not in answers:
            self.errors.record("GL_INVALID_ENUM", f"glGetProgramiv(pname {pname})")
            return 0
        return _answer(answers[pname], params)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetShaderInfoLog(self, shader, *rest):
        found = self._glsl_object("glGetShaderInfoLog", shader, ShaderObject)
        return (found.log if found else "").encode()

    @command(flush=False, compiled=IMMEDIATE)
    def glGetProgramInfoLog(self, program, *rest):
        owner = self._glsl_object("glGetProgramInfoLog", program, ProgramObject)
        return (owner.log if owner else "").encode()

    @command(flush=False, compiled=IMMEDIATE)
    def glGetShaderSource(self, shader, *rest):
        found = self._glsl_object("glGetShaderSource", shader, ShaderObject)
        return (found.source if found else "").encode()

    @command(flush=False, compiled=IMMEDIATE)
    def glGetAttachedShaders(self, program, *rest):
        owner = self._glsl_object("glGetAttachedShaders", program, ProgramObject)
        return np.array(owner.shaders if owner else [], dtype=np.uint32)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetUniformLocation(self, program, name) -> int:
        owner = self._glsl_object("glGetUniformLocation", program, ProgramObject)
        if owner is None:
            return -1
        if not owner.linked:
            self.errors.record("GL_INVALID_OPERATION", "glGetUniformLocation: the program is not linked")
            return -1
        name = name.decode() if isinstance(name, bytes) else str(name)
        base, element = name, 0
        if name.endswith("]") and "[" in name:
            base, _, index = name[:-1].rpartition("[")
            if not index.isdigit():
                return -1
            element = int(index)
        uniforms = _user_uniforms(owner.variants[Variant()])
        if base not in uniforms or element >= max(uniforms[base].array_length, 1):
            return -1
        key = (base, element)
        if key not in owner.locations:
            owner.locations.append(key)
        return owner.locations.index(key)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetAttribLocation(self, program, name) -> int:
        owner = self._glsl_object("glGetAttribLocation", program, ProgramObject)
        if owner is None:
            return -1
        if not owner.linked:
            self.errors.record("GL_INVALID_OPERATION", "glGetAttribLocation: the program is not linked")
            return -1
        name = name.decode() if isinstance(name, bytes) else str(name)
        attribute = _attributes(owner.variants[Variant()]).get(name)
        return -1 if attribute is None else attribute.location

    # --- uniforms ----------------------------------------------------------------------------
    def _set_uniform(self, function: str, location, data: np.ndarray, components: int) -> None:
        """`data`: whole elements of `components` values each (a matrix's all)."""
        owner = self.state.glsl_program
        if owner is None:
            return self.errors.record("GL_INVALID_OPERATION", f"{function}: no program is in use")
        if location == -1:
            return  # GL ignores location -1
        if not 0 <= int(location) < len(owner.locations):
            return self.errors.record("GL_INVALID_OPERATION", f"{function}: location {location}")
        name, element = owner.locations[int(location)]
        uniform = owner.variants[Variant()][name]
        if uniform.dimension != components or (data.size > components and uniform.array_length <= 1):
            # GL: the call's size must be the uniform's, and only an array takes several elements.
            return self.errors.record(
                "GL_INVALID_OPERATION", f"{function} on {name}, a uniform of {uniform.dimension} components"
            )
        owner.version += 1
        owner.values[(name, element)] = (np.ascontiguousarray(data).tobytes(), owner.version)


def _user_uniforms(program) -> dict:
    """The program's own uniforms (not the prelude's built-ins)."""
    return {
        name: program[name]
        for name in program
        if isinstance(program[name], moderngl.Uniform)
        and not name.startswith("dg_")
        and name not in ("u_color", "u_texcoord")
    }


def _attributes(program) -> dict:
    """The program's own vertex attributes (gl_Vertex and the others are the layouts' inputs)."""
    return {
        name: program[name]
        for name in program
        if isinstance(program[name], moderngl.Attribute) and name not in BUILT_IN_INPUTS
    }


def _answer(value: int, params):
    """PyOpenGL returns the value; a C-style call passes an array to fill as well."""
    if params is not None:
        try:
            params[0] = value
        except TypeError:
            pass
    return value


def _install_uniform_setters() -> None:
    """glUniform{1,2,3,4}{f,i}[v] and glUniformMatrix{2,3,4}fv."""
    for n in (1, 2, 3, 4):
        for suffix, dtype in (("f", np.float32), ("i", np.int32)):

            def scalar(self, location, *values, n=n, dtype=dtype, name=f"glUniform{n}{suffix}"):
                if len(values) != n:
                    raise TypeError(f"{name} takes a location and {n} values, got {len(values)}")
                self._set_uniform(name, location, np.array(values, dtype=dtype), n)

            def vector(self, location, count, values, n=n, dtype=dtype, name=f"glUniform{n}{suffix}v"):
                data = np.asarray(values, dtype=dtype).reshape(-1)[: int(count) * n]
                self._set_uniform(name, location, data, n)

            for fn, spelled in ((scalar, f"glUniform{n}{suffix}"), (vector, f"glUniform{n}{suffix}v")):
                fn.__name__ = fn.__qualname__ = spelled
                setattr(GlslCalls, spelled, command()(fn))
    for n in (2, 3, 4):

        def matrix(self, location, count, transpose, values, n=n, name=f"glUniformMatrix{n}fv"):
            data = np.asarray(values, dtype=np.float32).reshape(-1)[: int(count) * n * n]
            if transpose:
                data = np.ascontiguousarray(data.reshape(-1, n, n).transpose(0, 2, 1)).reshape(-1)
            self._set_uniform(name, location, data, n * n)

        matrix.__name__ = matrix.__qualname__ = f"glUniformMatrix{n}fv"
        setattr(GlslCalls, f"glUniformMatrix{n}fv", command()(matrix))


_install_uniform_setters()
