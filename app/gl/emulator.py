"""`EmulatedGL`: the lecture's GL 1.x subset with PyOpenGL's names, drawn with moderngl.

The emulation is a pipeline of stages, each an object that owns its state and caches; `__init__`
below composes them in the order a vertex goes through them (docs/emulation.md draws it):

  entry points        the gl* methods: one mixin per concept (state_calls.py, matrix_calls.py,
                      lighting_calls.py, raster.py, display_list_calls.py, ...), thin, calling the
                      stages' public methods; every command passes the seam of commands.py, and
                      the generated spellings are one table (entry_points.py)
  current             the current colour, normal (and material) vertices carry   current.py
  assembly            glBegin/glEnd: vertices into primitives, handed to a sink  assembly.py
  batch               immediate mode's sink: primitives batched into one draw    draw_batch.py
  lists               display lists: the sink while compiling, and playback      display_lists.py
  meshes              GLUT solids, uploaded once                                 meshes.py
  draw                program for the state, uniforms, fragment state, draw      drawing.py
    selection           the shader key's inputs -> (key, program)                program_selection.py
    uniforms            values of the state, written when they changed           lighting_uniforms.py
  pixels              the pixel-rectangle path of raster operations              pixel_rectangles.py
  framebuffer         the colour and depth buffers drawn into                    framebuffer.py
  render mode         GL_SELECT / GL_FEEDBACK: primitives reported, not drawn    render_mode.py

Everything is drawn into an offscreen framebuffer (colour texture + depth), which headless runs read
back and the window blits to its screen.
"""

from __future__ import annotations

import moderngl
import numpy as np

from app.context import CoreContext
from app.enums import GL, extensions
from app.gl.assembly import PrimitiveAssembly
from app.gl.attribute_calls import AttributeCalls
from app.gl.attribute_groups import CLIENT_SAVED, SAVED
from app.gl.attribute_stack import AttributeStack
from app.gl.bitmap_calls import BitmapCalls
from app.gl.client_arrays import ClientArrays
from app.gl.clip_plane_calls import ClipPlaneCalls
from app.gl.display_list_calls import DisplayListCalls
from app.gl.display_lists import DisplayLists
from app.gl.draw_batch import DrawBatch
from app.gl.drawing import Draw
from app.gl.driver import Driver
from app.gl.entry_points import install_on_class, install_on_namespace
from app.gl.errors import ErrorFlag
from app.gl.evaluator_calls import EvaluatorCalls
from app.gl.fog_calls import FogCalls
from app.gl.fragment_ops_calls import FragmentOpsCalls
from app.gl.framebuffer import Framebuffer
from app.gl.glsl_calls import GlslCalls
from app.gl.glsl_source import stage_source as glsl_stage_source
from app.gl.glu_calls import GluCalls
from app.gl.glu_image_calls import GluImageCalls
from app.gl.glu_nurbs_calls import NURBS_CONSTANTS, GluNurbsCalls
from app.gl.glu_quadric_calls import GLU_CONSTANTS, GluQuadricCalls
from app.gl.glut_calls import GlutCalls
from app.gl.heap_top import keep_heap_top
from app.gl.immediate import ImmediateCalls
from app.gl.lighting_calls import LightingCalls
from app.gl.line_stipple_calls import LineStippleCalls
from app.gl.matrix_calls import MatrixCalls
from app.gl.meshes import MeshCache
from app.gl.multitexture_calls import MultitextureCalls
from app.gl.pixel_rectangles import PixelRectangles
from app.gl.program_selection import ProgramSelection
from app.gl.programs import ProgramCache, stage_source
from app.gl.raster import RasterCalls
from app.gl.render_mode import RenderMode
from app.gl.render_mode_calls import RenderModeCalls
from app.gl.render_mode_pipeline import RenderModePipeline
from app.gl.state import State
from app.gl.state_calls import StateCalls
from app.gl.state_getters import StateGetterCalls
from app.gl.string_calls import StringCalls
from app.gl.texgen_calls import TexGenCalls
from app.gl.texture_calls import TextureCalls
from app.gl.texture_env_queries import TextureEnvQueries
from app.gl.texture_query_calls import TextureQueryCalls
from app.gl.vertex_array_calls import VertexArrayCalls


class EmulatedGL(
    StateCalls,
    LightingCalls,
    FogCalls,
    FragmentOpsCalls,
    ClipPlaneCalls,
    MatrixCalls,
    DisplayListCalls,
    ImmediateCalls,
    GluCalls,
    GluImageCalls,
    GluQuadricCalls,
    GluNurbsCalls,
    GlutCalls,
    RasterCalls,
    VertexArrayCalls,
    BitmapCalls,
    AttributeCalls,
    StringCalls,
    StateGetterCalls,
    TextureCalls,
    TextureQueryCalls,
    TexGenCalls,
    EvaluatorCalls,
    MultitextureCalls,
    TextureEnvQueries,
    LineStippleCalls,
    GlslCalls,
    RenderModeCalls,
):
    def __init__(self, core: CoreContext, size: tuple[int, int], checked: bool = False):
        keep_heap_top()  # llvmpipe's per-frame memory stays mapped (app/gl/heap_top.py)
        self.core = core
        self.ctx: moderngl.Context = core.ctx
        self.driver = Driver(core.get_proc_address)
        self.errors = ErrorFlag()
        self.errors.checked = checked  # a recorded error raises GLError (app/gl/errors.py)
        self.state = State(*size)
        self.current = self.state.current
        self.client_arrays = ClientArrays()  # vertex arrays' pointers and enables (client state)
        self.programs = ProgramCache(self.ctx)
        self.glsl_objects: dict = {}  # GLSL shader and program objects by name (app/gl/glsl_calls.py)
        self.glsl_next_name = 1
        self.glsl_retired: list = []  # linked programs no longer an object's, freed at release
        # The pipeline, in a vertex's order.
        self.assembly = PrimitiveAssembly(self.state, self.current, self.errors)
        self.draw = Draw(self.ctx, self.driver, self.state, ProgramSelection(self.programs))
        self.batch = DrawBatch(self.ctx, self.driver, self.state, self.draw)
        self.assembly.sink = self.batch  # display lists take its place while they compile
        self.lists = DisplayLists(self.ctx, self.state, self.assembly, self.batch, self.draw)
        self.meshes = MeshCache(self.ctx, self.state, self.draw, self.batch.draw_stippled)
        self.lists.meshes = self.meshes
        self.framebuffer = Framebuffer(self.ctx, size, self.driver)
        self.draw.framebuffer = self.framebuffer
        self.pixels = PixelRectangles(
            self.ctx, self.driver, self.state, self.programs, self.draw, self.framebuffer
        )
        # glPushAttrib's and glPushClientAttrib's stacks (app/gl/attribute_groups.py lists their state).
        self.attributes = AttributeStack(SAVED, with_enables=True)
        self.client_attributes = AttributeStack(CLIENT_SAVED, with_enables=False)
        # GL_SELECT and GL_FEEDBACK: the stages that draw send their primitives to the CPU
        # pipeline instead (app/gl/render_mode_pipeline.py) while the mode is not GL_RENDER.
        self.render_mode = self.state.render_mode = RenderMode(self.errors)
        self.render_mode_pipeline = RenderModePipeline(self.state, self.render_mode, self.assembly)
        self.render_mode.diverted = [self.batch, self.lists, self.meshes]
        install_on_namespace(self)
        self.ctx.enable_only(moderngl.PROGRAM_POINT_SIZE)

    # --- the framebuffer -----------------------------------------------------------------
    def resize(self, size: tuple[int, int]) -> None:
        """A new framebuffer of `size` (the window's reshape); GL state is kept."""
        self.batch.flush()
        self.framebuffer.resize(size)
        self.state.width, self.state.height = size
        self.pixels.forget_luminance()

    @property
    def fbo(self) -> moderngl.Framebuffer | None:
        return self.framebuffer.fbo

    @property
    def color_texture(self) -> moderngl.Texture:
        return self.framebuffer.color_texture

    @property
    def size(self) -> tuple[int, int]:
        return self.state.width, self.state.height

    def read_image(self) -> np.ndarray:
        """The framebuffer as an (h, w, 4) uint8 array, row 0 at the top."""
        self.batch.flush()
        return self.framebuffer.read()

    def finish(self) -> None:
        """Everything drawn, and the driver left as other drawing on the context expects it."""
        self.batch.flush()
        self.draw.fragment_ops.leave(self.framebuffer.fbo)
        self.ctx.finish()

    def release(self) -> None:
        """Free every GL object this namespace made. A window browsing scenes makes a new namespace
        per scene on one moderngl context, so what is not freed here would stay until the window
        closes: programs, vertex arrays, mesh and display-list buffers as well as the framebuffer.
        Vertex arrays go before the programs and buffers they name. A second call does nothing."""
        if self.fbo is None:
            return
        self.batch.flush()
        self.batch.release()
        self.meshes.release()
        self.lists.release()
        self.pixels.release()
        self.state.textures.release()
        self.framebuffer.release()
        self.draw.release()  # the programs last
        for owner in self.glsl_objects.values():
            self.glsl_retired += owner.retire() if hasattr(owner, "retire") else []
        for program in self.glsl_retired:
            program.release()
        self.glsl_retired.clear()

    # --- what `python -m app shader SCENE` prints ------------------------------------------
    def generated_shaders(self) -> list[tuple[str, str, str, str | None]]:
        """(key, vertex source, fragment source, geometry source or None) of every geometry program
        this context has drawn with since the last call of `reset_generated_shaders` (or since it
        was made)."""
        self.batch.flush()
        out = []
        for key in self.draw.selection.keys_used:
            variant = key.variant()
            out.append(
                (
                    repr(key),
                    stage_source(variant, "VERTEX_SHADER"),
                    stage_source(variant, "FRAGMENT_SHADER"),
                    stage_source(variant, "GEOMETRY_SHADER") if variant.geometry else None,
                )
            )
        for owner in self.glsl_objects.values():  # GLSL programs, as compiled behind their prelude
            for variant in sorted(getattr(owner, "drawn", ())):
                sources = owner.sources
                out.append(
                    (
                        f"GLSL program {owner.name} {variant}",
                        glsl_stage_source("vertex", sources["vertex"], variant),
                        glsl_stage_source("fragment", sources["fragment"], variant),
                        None,
                    )
                )
        return out

    def reset_generated_shaders(self) -> None:
        self.batch.flush()
        self.draw.selection.forget_keys_used()
        for owner in self.glsl_objects.values():
            getattr(owner, "drawn", set()).clear()


for _name, _value in GL.items():
    setattr(EmulatedGL, _name, _value)
for _name, _value in GLU_CONSTANTS.items():
    setattr(EmulatedGL, _name, _value)
for _name, _value in NURBS_CONSTANTS.items():
    setattr(EmulatedGL, _name, _value)
for _name in extensions.NAMES:
    setattr(EmulatedGL, _name, getattr(extensions, _name))
install_on_class(EmulatedGL)
