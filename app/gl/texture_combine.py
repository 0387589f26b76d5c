"""GL_COMBINE (GL 1.3 §3.8.13, ARB_texture_env_combine and ARB_texture_env_dot3): a texture unit's
environment as a function of up to three sources, chosen and combined per glTexEnv, separately for
RGB and alpha. Each unit keeps its `Combine` (app/gl/texture_units.py); what shapes the shader is
the functions, sources and operands (the key's part, `combine_inputs`); the scales are uniforms.

The shader (`TEXTURE_COMBINE` in shaders/fixed_function.glsl) takes these as integer constants: the
numbers below are its C_*, SRC_* and OP_* names. GL_TEXTUREn as a source (GL 1.4's crossbar) is
refused by name."""

from __future__ import annotations

from dataclasses import dataclass, field

from app.enums import GL

FUNCTIONS = {
    GL["GL_REPLACE"]: 1,
    GL["GL_MODULATE"]: 2,
    GL["GL_ADD"]: 3,
    GL["GL_ADD_SIGNED"]: 4,
    GL["GL_INTERPOLATE"]: 5,
    GL["GL_SUBTRACT"]: 6,
    GL["GL_DOT3_RGB"]: 7,
    GL["GL_DOT3_RGBA"]: 8,
}
ALPHA_FUNCTIONS = {k: v for k, v in FUNCTIONS.items() if v <= 6}  # no dot products for alpha
SOURCES = {GL["GL_TEXTURE"]: 1, GL["GL_CONSTANT"]: 2, GL["GL_PRIMARY_COLOR"]: 3, GL["GL_PREVIOUS"]: 4}
RGB_OPERANDS = {
    GL["GL_SRC_COLOR"]: 1,
    GL["GL_ONE_MINUS_SRC_COLOR"]: 2,
    GL["GL_SRC_ALPHA"]: 3,
    GL["GL_ONE_MINUS_SRC_ALPHA"]: 4,
}
ALPHA_OPERANDS = {GL["GL_SRC_ALPHA"]: 3, GL["GL_ONE_MINUS_SRC_ALPHA"]: 4}
CROSSBAR = set(range(GL["GL_TEXTURE0"], GL["GL_TEXTURE0"] + 32))
# glTexEnv's pname -> (the Combine field, the index in it or None, the accepted values)
PNAMES = {
    GL["GL_COMBINE_RGB"]: ("functions", 0, FUNCTIONS),
    GL["GL_COMBINE_ALPHA"]: ("functions", 1, ALPHA_FUNCTIONS),
    **{GL[f"GL_SOURCE{i}_RGB"]: ("rgb_sources", i, SOURCES) for i in range(3)},
    **{GL[f"GL_SOURCE{i}_ALPHA"]: ("alpha_sources", i, SOURCES) for i in range(3)},
    **{GL[f"GL_OPERAND{i}_RGB"]: ("rgb_operands", i, RGB_OPERANDS) for i in range(3)},
    **{GL[f"GL_OPERAND{i}_ALPHA"]: ("alpha_operands", i, ALPHA_OPERANDS) for i in range(3)},
}
SCALES = {GL["GL_RGB_SCALE"]: 0, GL["GL_ALPHA_SCALE"]: 1}


@dataclass
class Combine:
    """One unit's GL_COMBINE state, as GL enums, with GL's initial values."""

    functions: list = field(default_factory=lambda: [GL["GL_MODULATE"]] * 2)  # RGB, alpha
    rgb_sources: list = field(
        default_factory=lambda: [GL["GL_TEXTURE"], GL["GL_PREVIOUS"], GL["GL_CONSTANT"]]
    )
    alpha_sources: list = field(
        default_factory=lambda: [GL["GL_TEXTURE"], GL["GL_PREVIOUS"], GL["GL_CONSTANT"]]
    )
    rgb_operands: list = field(
        default_factory=lambda: [GL["GL_SRC_COLOR"], GL["GL_SRC_COLOR"], GL["GL_SRC_ALPHA"]]
    )
    alpha_operands: list = field(default_factory=lambda: [GL["GL_SRC_ALPHA"]] * 3)
    scales: list = field(default_factory=lambda: [1.0, 1.0])  # GL_RGB_SCALE, GL_ALPHA_SCALE

    def set(self, pname: int, value: int) -> str | None:
        """Set `pname` (one of PNAMES) to `value`; the GL error to record where `value` is refused."""
        name, index, accepted = PNAMES[pname]
        if value in CROSSBAR and accepted is SOURCES:
            raise NotImplementedError(
                "glTexEnv: a texture unit as a GL_COMBINE source (GL_TEXTUREn) is not supported by the "
                "emulation (GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS are)"
            )
        if value not in accepted:
            return "GL_INVALID_ENUM"
        getattr(self, name)[index] = value
        return None

    def set_scale(self, pname: int, value: float) -> str | None:
        if value not in (1.0, 2.0, 4.0):
            return "GL_INVALID_VALUE"
        self.scales[SCALES[pname]] = float(value)
        return None

    def inputs(self) -> tuple:
        """What shapes the shader: the functions, sources and operands as the shader's numbers."""
        rgb, alpha = self.functions
        return (
            (FUNCTIONS[rgb], *(SOURCES[s] for s in self.rgb_sources)),
            (ALPHA_FUNCTIONS[alpha], *(SOURCES[s] for s in self.alpha_sources)),
            tuple(RGB_OPERANDS[o] for o in self.rgb_operands),
            tuple(ALPHA_OPERANDS[o] for o in self.alpha_operands),
        )


def combine_defines(n: int, inputs: tuple) -> list[tuple[str, str]]:
    """Unit `n`'s combiner as the shader's ivec constants."""
    rgb, alpha, rgb_operands, alpha_operands = inputs
    return [
        (f"TEXTURE{n}_COMBINE_RGB", f"ivec4({', '.join(map(str, rgb))})"),
        (f"TEXTURE{n}_COMBINE_ALPHA", f"ivec4({', '.join(map(str, alpha))})"),
        (f"TEXTURE{n}_OPERANDS_RGB", f"ivec3({', '.join(map(str, rgb_operands))})"),
        (f"TEXTURE{n}_OPERANDS_ALPHA", f"ivec3({', '.join(map(str, alpha_operands))})"),
    ]
