"""Which state each of glPushAttrib's and glPushClientAttrib's groups holds (GL 2.1 §6.1.14 and
its state tables), in one table: `SAVED`, one row per piece of state, each naming its group.

A row knows how to copy its state out (`snapshot`) and put it back (`restore`). `Fields` copies
attributes of one state object (`app/gl/state.py` and the objects it holds); the enables of a
group are the `GROUP_CAPS` below, of which a pop restores those the emulation implements (the
namespace's `capabilities`) through glEnable / glDisable, so that an enable's side effects (the
lighting's versions, colour material's lazy tracking) happen as they do for the call. A new
feature's state is one `Fields` row here, and a new capability is restored by the groups listed
for it in `GROUP_CAPS` as soon as it is in `capabilities`. docs/emulation.md has the recipe.

Restoring writes the values back and then `invalidate` drops what was derived from them: the
lighting's versions (the shader key's lighting part, the light and material blocks), fog's packed
uniforms and the driver-side fragment state, so the next draw reads the restored state."""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass

from app.enums import GL
from app.gl.texture_units import UNITS

B = GL  # the group bits by name, e.g. B["GL_FOG_BIT"]


def _caps(*names: str) -> tuple[int, ...]:
    return tuple(GL[name] for name in names if name in GL)


# The enables each group saves besides GL_ENABLE_BIT (which saves all of them), as GL 2.1's state
# tables put them; only those in the namespace's `capabilities` are restored.
GROUP_CAPS: dict[int, tuple[int, ...]] = {
    B["GL_COLOR_BUFFER_BIT"]: _caps("GL_ALPHA_TEST", "GL_BLEND", "GL_COLOR_LOGIC_OP", "GL_DITHER"),
    B["GL_DEPTH_BUFFER_BIT"]: _caps("GL_DEPTH_TEST"),
    B["GL_STENCIL_BUFFER_BIT"]: _caps("GL_STENCIL_TEST"),
    B["GL_FOG_BIT"]: _caps("GL_FOG"),
    B["GL_LIGHTING_BIT"]: _caps("GL_LIGHTING", "GL_COLOR_MATERIAL", *(f"GL_LIGHT{i}" for i in range(8))),
    B["GL_POLYGON_BIT"]: _caps(
        "GL_CULL_FACE",
        "GL_POLYGON_SMOOTH",
        "GL_POLYGON_STIPPLE",
        "GL_POLYGON_OFFSET_FILL",
        "GL_POLYGON_OFFSET_LINE",
        "GL_POLYGON_OFFSET_POINT",
    ),
    B["GL_LINE_BIT"]: _caps("GL_LINE_SMOOTH", "GL_LINE_STIPPLE"),
    B["GL_POINT_BIT"]: _caps("GL_POINT_SMOOTH", "GL_POINT_SPRITE"),
    B["GL_TEXTURE_BIT"]: _caps(
        "GL_TEXTURE_1D",
        "GL_TEXTURE_2D",
        "GL_TEXTURE_3D",
        "GL_TEXTURE_GEN_S",
        "GL_TEXTURE_GEN_T",
        "GL_TEXTURE_GEN_R",
        "GL_TEXTURE_GEN_Q",
    ),
    B["GL_TRANSFORM_BIT"]: _caps(
        "GL_NORMALIZE", "GL_RESCALE_NORMAL", *(f"GL_CLIP_PLANE{i}" for i in range(6))
    ),
    B["GL_SCISSOR_BIT"]: _caps("GL_SCISSOR_TEST"),
    B["GL_EVAL_BIT"]: _caps(
        "GL_AUTO_NORMAL",
        *(
            f"GL_MAP{n}_{what}"
            for n in (1, 2)
            for what in (
                "VERTEX_3",
                "VERTEX_4",
                "INDEX",
                "COLOR_4",
                "NORMAL",
                "TEXTURE_COORD_1",
                "TEXTURE_COORD_2",
                "TEXTURE_COORD_3",
                "TEXTURE_COORD_4",
            )
        ),
    ),
}


_IMMUTABLE = {int, float, bool, str, bytes, tuple, frozenset, type(None)}


def copied(value):
    """A copy that later GL calls cannot change: the state's values are numbers, tuples and small
    dataclasses of them (a Light, a MaterialState, TexGen's lists of planes), so lists, dicts,
    sets and objects are copied down to their immutable leaves. Several times cheaper than a deep
    copy (the lighting group's eight lights are most of a push)."""
    kind = type(value)
    if kind in _IMMUTABLE:
        return value
    if kind is list:
        return [copied(v) for v in value]
    if kind is dict:
        return {k: copied(v) for k, v in value.items()}
    if kind is set:
        return set(value)
    if hasattr(value, "__dict__") and not hasattr(value, "__slots__"):
        out = object.__new__(kind)
        out.__dict__.update({k: v if type(v) in _IMMUTABLE else copied(v) for k, v in vars(value).items()})
        return out
    return copy.deepcopy(value)


@dataclass(frozen=True)
class Fields:
    """Attributes `names` of the object `owner(gl)` returns, copied with `copier` when pushed and
    put back as they are when popped (the entry leaves the stack). Client pointers are copied
    shallowly (`copy.copy`): GL saves the pointer, not the caller's array."""

    group: int
    owner: Callable
    names: tuple[str, ...]
    copier: Callable = copied

    def snapshot(self, gl) -> tuple:
        owner = self.owner(gl)
        return tuple(self.copier(getattr(owner, name)) for name in self.names)

    def restore(self, gl, saved: tuple) -> None:
        owner = self.owner(gl)
        for name, value in zip(self.names, saved, strict=True):
            setattr(owner, name, value)


@dataclass(frozen=True)
class Custom:
    """State whose restore goes through its stage (the current attributes rebuild what vertices
    carry; a texture object's sampler state is the driver's)."""

    group: int
    snapshot: Callable
    restore: Callable


def _state(gl):
    return gl.state


def _fragment(gl):
    return gl.state.fragment


def _current_snapshot(gl) -> tuple:
    current = gl.state.current
    return (current.color, current.normal, tuple(current.texcoords), gl.state.raster)


def _current_restore(gl, saved: tuple) -> None:
    color, normal, texcoords, raster = saved
    current = gl.state.current
    current.set_color(color)
    current.set_normal(normal)
    for unit, texcoord in enumerate(texcoords):  # every unit's, as GL's current state holds them
        current.set_texcoord(texcoord, unit)
    gl.state.raster = copy.copy(raster)


# The texture object parameters GL_TEXTURE_BIT saves of the bound texture (those a TextureObject
# has: a later parameter, the border colour say, joins by its attribute name).
TEXTURE_PARAMETERS = ("min_filter", "mag_filter", "wrap_s", "wrap_t", "border_color")


def _texture_snapshot(gl) -> tuple:
    """Every unit's binding and bound object's parameters, and the active unit (GL_TEXTURE_BIT
    saves all units' state, GL 1.3 §6.1.14)."""
    textures = gl.state.textures
    units = []
    for unit in range(len(textures.units)):
        bound = textures.bound_object(unit)
        parameters = {name: getattr(bound, name) for name in TEXTURE_PARAMETERS if hasattr(bound, name)}
        units.append((textures.units[unit].bound, bound, parameters))
    return (textures.active, tuple(units))


def _texture_restore(gl, saved: tuple) -> None:
    active, units = saved
    textures = gl.state.textures
    for unit, binding in enumerate(units):
        textures.active = unit
        _unit_texture_restore(gl, binding)
    textures.active = active


def _unit_texture_restore(gl, saved: tuple) -> None:
    """The active unit's binding as it was, and the parameters back on the object that was bound
    then (GL saves the bound object's parameters, not its image)."""
    name, texture, parameters = saved
    textures = gl.state.textures
    if name and name not in textures.objects:  # deleted since: GL's pop binds a fresh name
        gl.glBindTexture(GL["GL_TEXTURE_2D"], name)
    else:
        textures.bound = name
    if name and textures.objects.get(name) is not texture:
        return  # the name was deleted and made again: the saved object is gone
    if any(getattr(texture, key) != value for key, value in parameters.items()):
        for key, value in parameters.items():
            setattr(texture, key, value)
        gl.apply_texture_parameters(texture)


SAVED: tuple = (
    # GL_CURRENT_BIT: the current colour, normal, texture coordinate and raster position.
    Custom(B["GL_CURRENT_BIT"], _current_snapshot, _current_restore),
    Fields(B["GL_POINT_BIT"], _state, ("point_size",)),
    Fields(B["GL_LINE_BIT"], _state, ("line_width", "line_stipple")),
    Fields(B["GL_POLYGON_BIT"], _state, ("cull_face", "front_face", "polygon_mode")),
    Fields(B["GL_POLYGON_BIT"], _fragment, ("polygon_offset",)),
    Fields(B["GL_POLYGON_STIPPLE_BIT"], _fragment, ("polygon_stipple",)),
    Fields(B["GL_COLOR_BUFFER_BIT"], _state, ("clear_color",)),
    Fields(
        B["GL_COLOR_BUFFER_BIT"],
        _fragment,
        ("alpha_func", "alpha_ref", "blend_src", "blend_dst", "blend_equation", "blend_color"),
    ),
    Fields(B["GL_COLOR_BUFFER_BIT"], _fragment, ("logic_op", "color_mask")),
    Fields(B["GL_DEPTH_BUFFER_BIT"], _state, ("depth_func", "clear_depth")),
    Fields(B["GL_DEPTH_BUFFER_BIT"], _fragment, ("depth_mask",)),
    Fields(
        B["GL_STENCIL_BUFFER_BIT"],
        _fragment,
        ("stencil_func", "stencil_ops", "stencil_write_mask", "clear_stencil"),
    ),
    Fields(B["GL_FOG_BIT"], lambda gl: gl.state.fog, ("mode", "density", "start", "end", "color", "index")),
    Fields(B["GL_LIGHTING_BIT"], _state, ("shade_model",)),
    Fields(
        B["GL_LIGHTING_BIT"],
        lambda gl: gl.state.lighting,
        (
            "lights",
            "front",
            "back",
            "model_ambient",
            "local_viewer",
            "two_side",
            "separate_specular",
            "specular_form",
            "color_material_face",
            "color_material_mode",
        ),
    ),
    *(
        Fields(
            B["GL_TEXTURE_BIT"],
            lambda gl, unit=unit: gl.state.textures.units[unit],
            ("env_mode", "env_color", "texgen", "combine", "bound_1d"),
        )
        for unit in range(UNITS)
    ),
    # The enables of units 1 and up (unit 0's are GROUP_CAPS's, in State.enabled); GL_ENABLE_BIT
    # saves them too.
    *(
        Fields(
            B["GL_TEXTURE_BIT"] | B["GL_ENABLE_BIT"],
            lambda gl, unit=unit: gl.state.textures.units[unit],
            ("enabled",),
        )
        for unit in range(1, UNITS)
    ),
    Custom(B["GL_TEXTURE_BIT"], _texture_snapshot, _texture_restore),
    Fields(B["GL_TRANSFORM_BIT"], _state, ("matrix_mode",)),
    Fields(B["GL_TRANSFORM_BIT"], lambda gl: gl.state.clip_planes, ("eye",)),
    Fields(B["GL_VIEWPORT_BIT"], _state, ("viewport", "depth_range")),
    Fields(B["GL_SCISSOR_BIT"], _fragment, ("scissor",)),
    Fields(B["GL_PIXEL_MODE_BIT"], _state, ("zoom",)),
    Fields(B["GL_HINT_BIT"], _state, ("hints",)),
    Fields(B["GL_LIST_BIT"], lambda gl: gl.lists, ("base",)),
    # The grids; the maps' control points, orders and domains are in no group (GL 2.1's table 6.39
    # gives them none, and Mesa's pop leaves them).
    Fields(B["GL_EVAL_BIT"], lambda gl: gl.state.evaluators, ("grid1", "grid2")),
    # GL_ACCUM_BUFFER_BIT, GL_MULTISAMPLE_BIT: no state the emulation keeps.
)

# glPushClientAttrib's groups.
CLIENT_SAVED: tuple = (
    Fields(B["GL_CLIENT_PIXEL_STORE_BIT"], _state, ("pack", "unpack")),
    Fields(B["GL_CLIENT_VERTEX_ARRAY_BIT"], lambda gl: gl.client_arrays, ("pointers", "enabled"), copy.copy),
    Fields(B["GL_CLIENT_VERTEX_ARRAY_BIT"], lambda gl: gl.state.textures, ("client_active",)),
)


def invalidate(gl) -> None:
    """After a pop: nothing derived from the state before it is used again."""
    state = gl.state
    state.lighting.touch()
    state.fog.touch()
    gl.draw.fragment_ops.forget()
