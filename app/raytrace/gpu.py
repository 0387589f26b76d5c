"""The GPU ray tracer: shaders/raytrace.glsl drawn over the image, one fragment per pixel.

`GpuTracer(ctx).render(scene)` returns the same (h, w, 3) linear image and `TraceStats` as
`cpu.render_cpu`. The colour target is float32, read back and quantized by the same `to_uint8`
as the CPU's, so the two tracers differ only by float32 arithmetic. With statistics on, five more
integer render targets carry each pixel's ray counts, end reasons and depth histogram.
"""

from __future__ import annotations

import moderngl
import numpy as np

from app.gl.programs import ProgramCache, Variant
from app.raytrace.scene_file import SceneDescription, SceneFileError
from app.raytrace.stats import DEPTH_LIMIT, TraceStats
from app.raytrace.uniforms import SCALAR_UNIFORMS, array_sizes, scene_uniforms, shape_counts, uniform_vectors

STATS_TARGETS = 5  # rays, ends, and three of packed 16-bit depth counters


class SceneTooLarge(SceneFileError):
    """More objects, lights or materials than the GPU tracer's uniform arrays hold: one line that
    names the counts and the way out (the CPU tracer has no such limit)."""


def check_fits(ctx, scene: SceneDescription) -> None:
    limit = int(ctx.info.get("GL_MAX_FRAGMENT_UNIFORM_VECTORS", 0) or 0)
    needed = uniform_vectors(scene)
    if limit and needed > limit:
        raise SceneTooLarge(
            f"{scene.path}: {len(scene.objects)} objects, {len(scene.lights)} lights and "
            f"{len(scene.materials)} materials need {needed} uniform vectors; this GPU's fragment shader "
            f"holds {limit} (about {(limit - SCALAR_UNIFORMS - 3 - 40) // 5} objects): --device cpu traces it"
        )


class GpuTracer:
    def __init__(self, context) -> None:
        """`context`: a `CoreContext` (made current before each render, since other code in the same
        process, e.g. Mesa's native pipeline, may have made its own context current) or a bare
        moderngl context that the caller keeps current."""
        self.context = context
        self.ctx = getattr(context, "ctx", context)
        self.programs = ProgramCache(self.ctx)
        self.vertex_arrays: dict[Variant, moderngl.VertexArray] = {}
        # The render targets of the last (width, height, stats): repeated renders (benchmark, a
        # window) reuse them instead of allocating 5-25 MB of textures per frame.
        self._targets_key: tuple | None = None
        self._targets: tuple = ()

    def variant(self, scene: SceneDescription, stats: bool) -> Variant:
        defines = sorted({**array_sizes(scene), **shape_counts(scene)}.items())
        # Each level leaves at most one ray pending (the other is followed at once).
        defines.append(("STACK_SIZE", str(max(1, scene.render.max_depth))))
        if scene.render.specular == "half":
            defines.append(("SPECULAR_HALF", "1"))
        if any(tuple(light.attenuation) != (1.0, 0.0, 0.0) for light in scene.lights):
            defines.append(("ATTENUATION", "1"))
        if any(material.light for material in scene.materials.values()):
            defines.append(("LIGHT_MATERIALS", "1"))
        if stats:
            defines.append(("STATS", "1"))
        return Variant("raytrace.glsl", tuple((k, str(v)) for k, v in defines))

    def prepare(self, scene: SceneDescription, stats: bool) -> tuple[moderngl.Program, moderngl.VertexArray]:
        check_fits(self.ctx, scene)
        variant = self.variant(scene, stats)
        try:
            program = self.programs.get(variant)
        except moderngl.Error as exc:  # a limit of this driver the count above does not know
            reason = next((line.strip() for line in str(exc).splitlines() if line.strip()), "unknown")
            raise SceneTooLarge(
                f"{scene.path}: the GPU tracer's shader does not build for this scene ({reason}); "
                "--device cpu traces it"
            ) from None
        if variant not in self.vertex_arrays:
            self.vertex_arrays[variant] = self.ctx.vertex_array(program, [])
        for name, value in scene_uniforms(scene).items():
            if name not in program:
                continue  # unused by this variant and optimized away by the compiler
            if isinstance(value, np.ndarray):
                program[name].write(value.tobytes())
            else:
                program[name].value = value
        return program, self.vertex_arrays[variant]

    def targets(self, width: int, height: int, stats: bool) -> tuple:
        """(framebuffer, colour texture, statistics textures) for this size, made once."""
        key = (width, height, stats)
        if key != self._targets_key:
            self.release_targets()
            color = self.ctx.texture((width, height), 4, dtype="f4")
            extra = [
                self.ctx.texture((width, height), 4, dtype="u4") for _ in range(STATS_TARGETS if stats else 0)
            ]
            fbo = self.ctx.framebuffer(color_attachments=[color, *extra])
            self._targets_key, self._targets = key, (fbo, color, extra)
        return self._targets

    def release_targets(self) -> None:
        if self._targets:
            fbo, color, extra = self._targets
            for resource in (fbo, color, *extra):
                resource.release()
        self._targets_key, self._targets = None, ()

    def render(self, scene: SceneDescription, stats: bool = True) -> tuple[np.ndarray, TraceStats | None]:
        width, height = scene.camera.size
        make_current(self.context)
        _, vao = self.prepare(scene, stats)
        fbo, color, extra = self.targets(width, height, stats)
        fbo.use()
        self.ctx.viewport = (0, 0, width, height)
        vao.render(moderngl.TRIANGLES, vertices=3)
        self.ctx.finish()
        # Texture rows start at the bottom; images start at the top.
        image = np.frombuffer(color.read(), np.float32).reshape(height, width, 4)[::-1, :, :3]
        traced = TraceStats(width, height) if stats else None
        if stats:
            raw = [np.frombuffer(t.read(), np.uint32).reshape(height, width, 4)[::-1] for t in extra]
            fill_stats(traced, raw)
        return image.astype(np.float64), traced


def make_current(context) -> None:
    """Make the tracer's context current again (the native oracle may have taken the thread)."""
    if hasattr(context, "make_current"):
        context.make_current()


def fill_stats(stats: TraceStats, raw: list[np.ndarray]) -> None:
    """Unpack the integer render targets into the CPU's layout."""
    rays, ends, *bins = raw
    stats.counts["primary"][:] = 1
    for i, name in enumerate(("shadow", "reflected", "refracted", "tir")):
        stats.counts[name][:] = rays[:, :, i]
    for i, name in enumerate(("background", "depth", "weight", "emission")):
        stats.counts[name][:] = ends[:, :, i]
    packed = np.concatenate(bins, axis=2).astype(np.int64)  # (h, w, 12): two depths per channel
    pairs = np.stack([packed & 0xFFFF, packed >> 16], axis=3).reshape(stats.height, stats.width, -1)
    stats.histogram[:] = pairs[:, :, : DEPTH_LIMIT + 1]
