"""The emulated context's state in plain Python objects, as GL 1.x's state tables list it."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.enums import GL
from app.gl.clip_planes import ClipPlanes
from app.gl.current import CurrentAttributes
from app.gl.evaluator_state import Evaluators
from app.gl.fog_state import Fog
from app.gl.fragment_ops_state import FragmentOps
from app.gl.lighting_state import Lighting
from app.gl.line_stipple import LineStipple
from app.gl.matrix_stack import MatrixStack
from app.gl.pixel_store import PixelStore
from app.gl.texture_state import TextureState

_GL_PROJECTION, _GL_TEXTURE = GL["GL_PROJECTION"], GL["GL_TEXTURE"]  # read per matrix call


@dataclass
class RasterPosition:
    """GL's current raster position: window coordinates, validity and the colour it carries."""

    window: tuple[float, float, float] = (0.0, 0.0, 0.0)
    clip_w: float = 1.0
    valid: bool = True
    color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    # Set by glRasterPos with GL_LIGHTING on: GL then lights the raster colour, which the emulation
    # does not compute, so what draws in it (glBitmap) refuses instead of using the unlit colour.
    lit: bool = False
    distance: float = 0.0  # GL_CURRENT_RASTER_DISTANCE: the eye position's length (0 after glWindowPos)
    # GL_CURRENT_RASTER_TEXTURE_COORDS: the current one through the texture matrix; None where
    # glTexGen would have generated it (not computed for the raster position).
    texcoord: tuple | None = (0.0, 0.0, 0.0, 1.0)


@dataclass
class State:
    width: int
    height: int
    matrix_mode: int = GL["GL_MODELVIEW"]
    modelview: MatrixStack = field(default_factory=lambda: MatrixStack(32))
    projection: MatrixStack = field(default_factory=lambda: MatrixStack(32))
    viewport: tuple[int, int, int, int] = (0, 0, 0, 0)
    depth_range: tuple[float, float] = (0.0, 1.0)
    clear_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    clear_depth: float = 1.0
    current: CurrentAttributes = field(default_factory=CurrentAttributes)  # colour, normal (§2.7)
    shade_model: int = GL["GL_SMOOTH"]
    point_size: float = 1.0
    line_width: float = 1.0
    line_stipple: LineStipple = field(default_factory=LineStipple)
    glsl_program: object = None  # the GLSL program in use (app/gl/glsl_objects.py), None: fixed function
    # GL_DITHER starts on (GL 2.1 §4.1.10) and changes nothing at 8 bits a channel, on Mesa too.
    enabled: set[int] = field(default_factory=lambda: {GL["GL_DITHER"]})
    depth_func: int = GL["GL_LESS"]
    front_face: int = GL["GL_CCW"]
    cull_face: int = GL["GL_BACK"]
    polygon_mode: tuple[int, int] = (GL["GL_FILL"], GL["GL_FILL"])
    pack: PixelStore = field(default_factory=lambda: PixelStore("PACK"))
    unpack: PixelStore = field(default_factory=lambda: PixelStore("UNPACK"))
    zoom: tuple[float, float] = (1.0, 1.0)
    raster: RasterPosition = field(default_factory=RasterPosition)
    render_mode: object = (
        None  # GL_RENDER / GL_SELECT / GL_FEEDBACK (app/gl/render_mode.py), set by the composition
    )
    lighting: Lighting = field(default_factory=Lighting)
    textures: TextureState = field(default_factory=TextureState)
    fog: Fog = field(default_factory=Fog)
    fragment: FragmentOps = field(default_factory=FragmentOps)
    clip_planes: ClipPlanes = field(default_factory=ClipPlanes)
    evaluators: Evaluators = field(default_factory=Evaluators)  # glMap, glMapGrid (§5.1)
    hints: dict[int, int] = field(default_factory=dict)  # glHint: target -> mode (GL_DONT_CARE if absent)

    def __post_init__(self) -> None:
        if self.viewport == (0, 0, 0, 0):
            self.viewport = (0, 0, self.width, self.height)

    @property
    def texture(self) -> MatrixStack:
        """The active texture unit's texture matrix stack (app/gl/texture_units.py)."""
        return self.textures.units[self.textures.active].matrix

    @property
    def current_stack(self) -> MatrixStack:
        if self.matrix_mode == _GL_PROJECTION:
            return self.projection
        if self.matrix_mode == _GL_TEXTURE:
            return self.texture
        return self.modelview

    def clip_from_object(self) -> np.ndarray:
        return self.projection.top @ self.modelview.top
