"""`EmulatedGL`: the lecture's GL 1.x subset with PyOpenGL's names, drawn with moderngl.

Everything is drawn into an offscreen framebuffer (colour texture + depth), which headless
runs read back and the window blits to its screen. The calls live in mixins, one per concept.
"""

from __future__ import annotations

import moderngl
import numpy as np

from app.context import CoreContext
from app.enums import GL, extensions
from app.gl.batch import Batch, VertexStream
from app.gl.display_lists import DisplayListCalls, DisplayLists
from app.gl.drawing import DrawCalls
from app.gl.driver import Driver
from app.gl.errors import ErrorFlag
from app.gl.glu_calls import GluCalls
from app.gl.glut_calls import GlutCalls
from app.gl.immediate import ImmediateCalls
from app.gl.lighting_calls import LightingCalls
from app.gl.lighting_uniforms import UniformCache
from app.gl.matrix_calls import MatrixCalls
from app.gl.primitives import IndexCache
from app.gl.programs import ProgramCache
from app.gl.raster import RasterCalls
from app.gl.raster_variants import install_raster_variants
from app.gl.state import State
from app.gl.state_calls import StateCalls


class EmulatedGL(
    StateCalls,
    LightingCalls,
    MatrixCalls,
    DisplayListCalls,
    ImmediateCalls,
    GluCalls,
    GlutCalls,
    DrawCalls,
    RasterCalls,
):
    def __init__(self, core: CoreContext, size: tuple[int, int]):
        self.core = core
        self.ctx: moderngl.Context = core.ctx
        self._driver = Driver(core.get_proc_address)
        self._errors = ErrorFlag()
        self.programs = ProgramCache(self.ctx)
        self._stream = VertexStream(self.ctx)
        self._batch = Batch()
        self._index_cache = IndexCache()
        self._begin_mode: int | None = None
        self._vertices: list = []
        self._uniforms = UniformCache()
        self._programs_by_stamp: dict = {}  # state stamp -> (shader key, program), see _geometry_program
        self._keys_used: dict = {}  # shader keys drawn with, in first-use order (generated_shaders)
        self._lists = DisplayLists()
        self._meshes: dict = {}  # GLUT meshes uploaded once: Mesh -> MeshBuffers
        self._pixel_textures: dict[bool, moderngl.Texture] = {}
        self._empty_arrays: dict[int, moderngl.VertexArray] = {}
        self._luminance: tuple[moderngl.Texture, moderngl.Framebuffer] | None = None
        self.ctx.enable_only(moderngl.PROGRAM_POINT_SIZE)
        self.resize(size)

    # --- the framebuffer -----------------------------------------------------------------
    def resize(self, size: tuple[int, int]) -> None:
        """A new framebuffer of `size` (the window's reshape); GL state is kept."""
        width, height = size
        if getattr(self, "fbo", None) is not None:
            self._flush()
            self.fbo.release()
            self.color_texture.release()
            self.depth_buffer.release()
        self.color_texture = self.ctx.texture((width, height), 4)
        self.depth_buffer = self.ctx.depth_renderbuffer((width, height))
        self.fbo = self.ctx.framebuffer([self.color_texture], self.depth_buffer)
        self.fbo.use()
        if getattr(self, "state", None) is None:
            self.state = State(width, height)
            self._attributes = self.state.color + self.state.normal
        else:
            self.state.width, self.state.height = width, height
        if self._luminance is not None:
            for item in self._luminance:
                item.release()
            self._luminance = None
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)

    @property
    def size(self) -> tuple[int, int]:
        return self.state.width, self.state.height

    def read_image(self) -> np.ndarray:
        """The framebuffer as an (h, w, 4) uint8 array, row 0 at the top."""
        self._flush()
        data = self.fbo.read(components=4, alignment=1)
        return np.frombuffer(data, np.uint8).reshape(self.state.height, self.state.width, 4)[::-1].copy()

    def finish(self) -> None:
        self._flush()
        self.ctx.finish()

    def release(self) -> None:
        """Free every GL object this namespace made. A window browsing scenes makes a new namespace
        per scene on one moderngl context, so what is not freed here would stay until the window
        closes: programs, vertex arrays, mesh and display-list buffers as well as the framebuffer.
        Vertex arrays go before the programs and buffers they name. A second call does nothing."""
        if self.fbo is None:
            return
        self._flush()
        self._stream.release()
        for mesh in self._meshes.values():
            mesh.release()
        self._meshes.clear()
        self._lists.release()
        for vao in self._empty_arrays.values():
            vao.release()
        self._empty_arrays.clear()
        owned = [self.fbo, self.color_texture, self.depth_buffer, *self._pixel_textures.values()]
        if self._luminance is not None:
            owned += [self._luminance[1], self._luminance[0]]
        for obj in owned:
            obj.release()
        self._pixel_textures.clear()
        self._luminance = None
        self.programs.release()
        self._programs_by_stamp.clear()
        self._uniforms.clear()
        self.fbo = None

    # --- shared by the pixel and luminance passes -----------------------------------------
    def _attribute_free_array(self, program: moderngl.Program) -> moderngl.VertexArray:
        vao = self._empty_arrays.get(program.glo)
        if vao is None:
            vao = self._empty_arrays[program.glo] = self.ctx.vertex_array(program, [])
        return vao


for _name, _value in GL.items():
    setattr(EmulatedGL, _name, _value)
for _name in extensions.NAMES:
    setattr(EmulatedGL, _name, getattr(extensions, _name))
install_raster_variants(EmulatedGL)
