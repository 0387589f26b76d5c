"""A program's GLSL 1.10/1.20 compatibility source made into `#version 330 core` source: a prelude
that declares the emulation's own inputs, outputs and uniforms and `#define`s the compatibility
built-ins (gl_Vertex, gl_ModelViewMatrix, gl_LightSource, gl_FragColor, varying, texture2D, ...)
onto them, then `#line 1` and the user's source with its own `#version` line blanked — so the
GLSL preprocessor does the renaming (no text is rewritten) and the compiler's messages carry the
user's own line numbers (columns shift where a name's stand-in is longer or shorter than it:
the `dg_` uniforms keep the `gl_` names' lengths).

The built-in uniforms get their values from the emulated state at each draw
(app/gl/glsl_builtins.py); the vertex inputs are the batch layouts' (app/gl/batch.py). Points
take glPointSize's size (app/gl/drawing.py turns the program's own gl_PointSize off, as GL does
without GL_VERTEX_PROGRAM_POINT_SIZE).

Variants (`Variant`): the current colour or texture coordinate as a uniform where the vertices
carry none (GLUT solids, display lists), and flat colour varyings under glShadeModel(GL_FLAT), as
a compatibility context interpolates gl_Color."""

from __future__ import annotations

from typing import NamedTuple

MAX_LIGHTS = 8
TEXCOORDS = 4


class Variant(NamedTuple):
    color_uniform: bool = False
    texcoord_uniform: bool = False
    flat: bool = False


# Declarations both stages share: the built-in uniform state (OpenGL 2.1's §7.5 structures).
COMMON = f"""
struct dg_LightSourceParameters {{
    vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector;
    vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff;
    float constantAttenuation; float linearAttenuation; float quadraticAttenuation;
}};
struct dg_MaterialParameters {{ vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; }};
struct dg_LightModelParameters {{ vec4 ambient; }};
struct dg_LightModelProducts {{ vec4 sceneColor; }};
struct dg_LightProducts {{ vec4 ambient; vec4 diffuse; vec4 specular; }};
struct dg_FogParameters {{ vec4 color; float density; float start; float end; float scale; }};
uniform mat4 dg_ModelViewMatrix, dg_ProjectionMatrix, dg_ModelViewProjectionMatrix;
uniform mat4 dg_ModelViewMatrixInverse, dg_ProjectionMatrixInverse, dg_ModelViewProjectionMatrixInverse;
uniform mat4 dg_ModelViewMatrixTranspose, dg_ProjectionMatrixTranspose, dg_ModelViewProjectionMatrixTranspose;
uniform mat4 dg_ModelViewMatrixInverseTranspose;
uniform mat4 dg_TextureMatrix[1];
uniform mat3 dg_NormalMatrix;
uniform float dg_NormalScale;
uniform dg_LightSourceParameters dg_LightSource[{MAX_LIGHTS}];
uniform dg_MaterialParameters dg_FrontMaterial, dg_BackMaterial;
uniform dg_LightModelParameters dg_LightModel;
uniform dg_LightModelProducts dg_FrontLightModelProduct, dg_BackLightModelProduct;
uniform dg_LightProducts dg_FrontLightProduct[{MAX_LIGHTS}], dg_BackLightProduct[{MAX_LIGHTS}];
uniform dg_FogParameters dg_Fog;
#define gl_LightSourceParameters dg_LightSourceParameters
#define gl_MaterialParameters dg_MaterialParameters
#define gl_ModelViewMatrix dg_ModelViewMatrix
#define gl_ProjectionMatrix dg_ProjectionMatrix
#define gl_ModelViewProjectionMatrix dg_ModelViewProjectionMatrix
#define gl_ModelViewMatrixInverse dg_ModelViewMatrixInverse
#define gl_ProjectionMatrixInverse dg_ProjectionMatrixInverse
#define gl_ModelViewProjectionMatrixInverse dg_ModelViewProjectionMatrixInverse
#define gl_ModelViewMatrixTranspose dg_ModelViewMatrixTranspose
#define gl_ProjectionMatrixTranspose dg_ProjectionMatrixTranspose
#define gl_ModelViewProjectionMatrixTranspose dg_ModelViewProjectionMatrixTranspose
#define gl_ModelViewMatrixInverseTranspose dg_ModelViewMatrixInverseTranspose
#define gl_TextureMatrix dg_TextureMatrix
#define gl_NormalMatrix dg_NormalMatrix
#define gl_NormalScale dg_NormalScale
#define gl_LightSource dg_LightSource
#define gl_FrontMaterial dg_FrontMaterial
#define gl_BackMaterial dg_BackMaterial
#define gl_LightModel dg_LightModel
#define gl_FrontLightModelProduct dg_FrontLightModelProduct
#define gl_BackLightModelProduct dg_BackLightModelProduct
#define gl_FrontLightProduct dg_FrontLightProduct
#define gl_BackLightProduct dg_BackLightProduct
#define gl_Fog dg_Fog
#define gl_MaxLights {MAX_LIGHTS}
#define gl_MaxTextureCoords {TEXCOORDS}
#define gl_MaxTextureUnits {TEXCOORDS}
#define gl_MaxClipPlanes 6
#define texture1D texture
#define texture2D texture
#define texture3D texture
#define textureCube texture
#define texture2DProj textureProj
#define texture2DLod textureLod
#define shadow2D texture
#define attribute in
"""

VERTEX = """
in vec4 in_position;
in vec3 in_normal;
#if defined DG_COLOR_UNIFORM
uniform vec4 u_color;
#define gl_Color u_color
#else
in vec4 in_color;
#define gl_Color in_color
#endif
#if defined DG_TEXCOORD_UNIFORM
uniform vec4 u_texcoord;
#define gl_MultiTexCoord0 u_texcoord
#else
in vec4 in_texcoord0;
#define gl_MultiTexCoord0 in_texcoord0
#endif
#define gl_Vertex in_position
#define gl_Normal in_normal
#define gl_SecondaryColor vec4(0.0, 0.0, 0.0, 1.0)
#define gl_FogCoord 0.0
DG_SHADE out vec4 dg_FrontColor;
vec4 dg_BackColor, dg_FrontSecondaryColor, dg_BackSecondaryColor, dg_ClipVertex;
out vec4 dg_TexCoord[gl_MaxTextureCoords];
out float dg_FogFragCoord;
#define gl_FrontColor dg_FrontColor
#define gl_BackColor dg_BackColor
#define gl_FrontSecondaryColor dg_FrontSecondaryColor
#define gl_BackSecondaryColor dg_BackSecondaryColor
#define gl_ClipVertex dg_ClipVertex
#define gl_TexCoord dg_TexCoord
#define gl_FogFragCoord dg_FogFragCoord
#define ftransform() (dg_ModelViewProjectionMatrix * in_position)
#define varying out
"""

FRAGMENT = """
DG_SHADE in vec4 dg_FrontColor;
in vec4 dg_TexCoord[gl_MaxTextureCoords];
in float dg_FogFragCoord;
out vec4 dg_FragColor;
#define gl_Color dg_FrontColor
#define gl_SecondaryColor vec4(0.0, 0.0, 0.0, 1.0)
#define gl_TexCoord dg_TexCoord
#define gl_FogFragCoord dg_FogFragCoord
#define gl_FragColor dg_FragColor
#define varying in
"""


BASE = Variant()


def stage_source(stage: str, user_source: str, variant: Variant = BASE) -> str:
    """The whole source compiled for `stage` ("vertex" | "fragment") from the program's text."""
    defines = ["#version 330 core"]
    if variant.color_uniform:
        defines.append("#define DG_COLOR_UNIFORM 1")
    if variant.texcoord_uniform:
        defines.append("#define DG_TEXCOORD_UNIFORM 1")
    defines.append("#define DG_SHADE flat" if variant.flat else "#define DG_SHADE")
    prelude = "\n".join(defines) + COMMON + (VERTEX if stage == "vertex" else FRAGMENT)
    # The user's #version would have to be first; it is blanked, keeping the lines' numbers.
    body = without_version_line(user_source)
    return f"{prelude}#line 1\n{body}\n"


def without_version_line(source: str) -> str:
    """The source with its `#version` directive (GLSL allows only one, first) made an empty line,
    so that the prelude's own comes first and the user's line numbers stay."""
    lines = source.split("\n")
    for i, line in enumerate(lines):
        words = line.replace("#", " # ", 1).split()
        if words[:2] == ["#", "version"]:
            lines[i] = ""
            break
    return "\n".join(lines)
