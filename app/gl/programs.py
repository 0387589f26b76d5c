"""Shader programs from `shaders/*.glsl`: one file per program, variants by `#define`, cached by
their key. The generated source carries the key as a comment so a student can see what state
produced it (`python -m app shader SCENE`)."""

from __future__ import annotations

import re
import time
from dataclasses import dataclass
from importlib import resources

import moderngl


@dataclass(frozen=True)
class Variant:
    """What selects a program: the file and the `#define`s (name, value) that shape its code."""

    file: str
    defines: tuple[tuple[str, str], ...] = ()
    geometry: bool = False  # the file's GEOMETRY_SHADER stage is part of the program

    def header(self, stage: str) -> str:
        lines = [
            f"// {self.file} · {stage} · key: "
            + (", ".join(f"{k}={v}" for k, v in self.defines) or "default")
        ]
        lines.append(f"#define {stage}")
        lines += [f"#define {name} {value}" for name, value in self.defines]
        return "\n".join(lines) + "\n"


# `#include "name.glsl"` on a line of its own: that file's text in its place, so a concept with much
# code of its own (shaders/texture_combine.glsl) can live in its own file. GLSL has no #include.
INCLUDE = re.compile(r'^#include "([\w.]+\.glsl)"$', re.MULTILINE)


def shader_text(file: str) -> str:
    text = resources.files("shaders").joinpath(file).read_text()
    return INCLUDE.sub(lambda match: shader_text(match.group(1)).rstrip("\n"), text)


def stage_source(variant: Variant, stage: str) -> str:
    """The complete source of one stage: `#version` first, then the variant's defines, then the file."""
    text = shader_text(variant.file)
    version = "#version 330 core\n"
    return version + variant.header(stage) + "#line 1\n" + text


def expanded(source: str) -> str:
    """`source` as GLSL's preprocessor leaves it — only the branches its #defines keep, the macros
    replaced, the comments kept — so a reader sees just the code the state compiles to. GLSL's
    preprocessor is C's; pcpp is one, in Python. Line directives are dropped: the listing has no
    file lines to point at."""
    import io

    import pcpp

    class KeepComments(pcpp.Preprocessor):
        def on_comment(self, tok):
            return True

    preprocessor = KeepComments()
    preprocessor.line_directive = None
    preprocessor.compress = 2  # runs of blank lines, left by the branches not taken, become one
    preprocessor.parse(source)
    out = io.StringIO()
    preprocessor.write(out)
    lines = [line for line in out.getvalue().splitlines() if not line.startswith("#line")]
    return "\n".join(lines).strip() + "\n"


class ProgramCache:
    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._programs: dict[Variant, moderngl.Program] = {}

    def get(self, variant: Variant) -> moderngl.Program:
        program = self._programs.get(variant)
        if program is None:
            program = self.ctx.program(
                vertex_shader=stage_source(variant, "VERTEX_SHADER"),
                geometry_shader=stage_source(variant, "GEOMETRY_SHADER") if variant.geometry else None,
                fragment_shader=stage_source(variant, "FRAGMENT_SHADER"),
            )
            self._programs[variant] = program
        return program

    def __len__(self) -> int:
        return len(self._programs)

    def release(self) -> None:
        for program in self._programs.values():
            program.release()
        self._programs.clear()

    def variants(self) -> list[Variant]:
        return list(self._programs)


def compile_times(ctx: moderngl.Context, variants) -> dict[Variant, float]:
    """Milliseconds to compile and link each variant from nothing: each in a cache of its own, the
    pipeline finished on both sides of the clock (what the benchmarks report per variant)."""
    out = {}
    for variant in variants:
        fresh = ProgramCache(ctx)
        ctx.finish()
        started = time.perf_counter()
        program = fresh.get(variant)
        ctx.finish()
        out[variant] = (time.perf_counter() - started) * 1000.0
        program.release()
    return out
