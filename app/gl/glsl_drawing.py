"""A draw with a GLSL program in use (glUseProgram): the program object's variant for the draw's
vertex layout, its built-in uniforms from the state (app/gl/glsl_builtins.py) and its own uniforms
(app/gl/glsl_objects.py), and the bound texture on unit 0, which a sampler reads whether or not
GL_TEXTURE_2D is enabled. The per-fragment operations the emulation builds into its own fragment
shader cannot run after a program's: those states are refused by name."""

from __future__ import annotations

import moderngl

from app.enums import GL
from app.gl.clip_planes import CLIP_PLANE_CAPS
from app.gl.commands import unsupported
from app.gl.glsl_builtins import builtin_names, write_builtins
from app.gl.glsl_objects import link, write_uniforms
from app.gl.glsl_source import Variant

GL_FLAT, GL_COLOR_MATERIAL = GL["GL_FLAT"], GL["GL_COLOR_MATERIAL"]
# The built-ins made from the material, which GL_COLOR_MATERIAL changes with the current colour.
MATERIAL_READERS = ("dg_FrontMaterial", "dg_BackMaterial", "dg_FrontLight", "dg_BackLight")
# Fixed-function fragment work that the emulation does in its generated fragment shader.
IN_THE_FRAGMENT_SHADER = {
    GL["GL_ALPHA_TEST"]: "GL_ALPHA_TEST",
    GL["GL_POLYGON_STIPPLE"]: "GL_POLYGON_STIPPLE",
    **{cap: "a clip plane" for cap in CLIP_PLANE_CAPS},
}


def user_program(ctx: moderngl.Context, state, shape) -> moderngl.Program:
    owner = state.glsl_program
    for cap, what in IN_THE_FRAGMENT_SHADER.items():
        if cap in state.enabled:
            raise unsupported("glUseProgram", f"a GLSL program with {what} enabled")
    if shape.polygon_lines:
        raise unsupported("glUseProgram", "a GLSL program on quads or polygons in GL_LINE mode")
    variant = Variant(shape.color_uniform, not shape.texcoords, state.shade_model == GL_FLAT)
    program = owner.variants.get(variant)
    if program is None:
        program = owner.variants[variant] = link(ctx, owner.sources, variant)
    owner.drawn.add(variant)
    names = owner.builtins.get(program.glo)
    if names is None:
        names = owner.builtins[program.glo] = builtin_names(program)
    if GL_COLOR_MATERIAL in state.enabled and any(name.startswith(MATERIAL_READERS) for name in names):
        # GL's material follows every glColor, which reaches no command seam in the emulation.
        raise unsupported("glUseProgram", "a GLSL program reading the material under GL_COLOR_MATERIAL")
    write_builtins(program, names, state)
    write_uniforms(owner, program)
    texture = state.textures.current.texture
    if texture is not None:
        texture.use(0)
    return program
