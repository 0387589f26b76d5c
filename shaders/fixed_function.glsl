#if defined TEXTURE_LOD
#extension GL_ARB_derivative_control : enable
#extension GL_ARB_texture_query_lod : enable
#endif
// GL 1.x vertex processing as fixed-function hardware (and Mesa's ffvertex_prog.c) does it: transform,
// light (OpenGL 2.1 specification §2.14.1, term for term), clamp, then interpolate or not.
//
// Every feature is a #define chosen by app/gl/shader_key.py from the GL state; values are uniforms.
// Undefined features compile to nothing, so the program below is exactly what the state needs.
//   LIGHTING           the lighting equation; without it the current colour passes through
//   FLAT_SHADING       glShadeModel(GL_FLAT): the provoking vertex's colour (the emulation puts it last)
//   PHONG_SHADING      glShadeModel(PHONG): the same equation per fragment with interpolated normals
//   CONSTANT_COLOR     unlit, each primitive's vertices of one colour: the colour is a flat input too
//                      (the same value, without llvmpipe's per-fragment interpolation of it)
//   LIGHTS_<KIND>      how many enabled lights of each kind (directional or positional, spot or not,
//                      attenuated or not); the lights are uploaded grouped by kind in that order
//   TWO_SIDE, LOCAL_VIEWER, SEPARATE_SPECULAR, SPECULAR_REFLECT (the lecture's (R·V)^n),
//   NORMALIZE, RESCALE_NORMAL, COLOR_MATERIAL_<FACE>_<PROPERTY>, MATERIAL_PER_VERTEX
//   (glMaterial between glBegin and glEnd), COLOR_UNIFORM (meshes: the current colour is a uniform),
//   SHININESS_ZERO_QUIRK (Mesa's specialisation for shininess 0, see app/oracle/lighting_model.py),
//   POINT_SNAP (points: GL 1.x's non-sprite point centres, §3.4),
//   POLYGON_LINES (polygons in line mode: a geometry stage draws only their own edges),
//   TEXTURE (some texture unit is on) with, per enabled unit n, TEXTUREn, TEXTUREn_MODE and
//   TEXTUREn_BASE (its environment mode and base format, ENV_* and BASE_* below), TEXTUREn_CLAMP_S/T
//   (GL_CLAMP under GL_LINEAR), TEXGENn_S/T (glTexGen's mode, GEN_* below, or 0); TEXTURE_<MODE>
//   (some unit uses the mode), TEXGEN (some unit generates), TEXCOORD_UNIFORM (lists' and GLUT
//   solids' vertices carry no coordinate: the current ones), see app/gl/texturing.py; a unit under
//   GL_COMBINE also has TEXTUREn_COMBINE_RGB/ALPHA and TEXTUREn_OPERANDS_RGB/ALPHA
//   (shaders/texture_combine.glsl, included below); TEXTUREn_1D (a 1D texture: its one row at
//   t = 0.5) and TEXTUREn_LOD (a mipmap filter: the LOD as in Mesa's upside-down framebuffer, how
//   as LOD_* below, or 0), with TEXTURE_LOD where some unit has it.
//   FOG with FOG_LINEAR, FOG_EXP or FOG_EXP2 (GL_FOG: blended towards the fog colour per fragment),
//   ALPHA_TEST with ALPHA_<FUNC> (GL_ALPHA_TEST: a fragment failing the comparison is discarded),
//   CLIP_PLANES (how many glClipPlane planes are enabled: gl_ClipDistance against the eye position),
//   POLYGON_STIPPLE (filled polygons: a fragment whose pattern bit is 0 is discarded).
//
// As in ffvertex_prog.c, a vertex computes only what its state reads: a secondary colour (and its
// varying) only with SEPARATE_SPECULAR, a back colour only with TWO_SIDE, spot and attenuation
// terms only for lights of those kinds, and a directional light seen by an infinite viewer takes
// its half vector from a uniform (Mesa's STATE_LIGHT_HALF_VECTOR) instead of normalising per vertex.

#if defined FLAT_SHADING || defined CONSTANT_COLOR
#define SHADE flat
#else
#define SHADE
#endif

// The lighting equation lives in the stage that lights: the vertex shader, or the fragment shader
// with Phong shading; the other stage gets none of it.
#if defined LIGHTING && ((defined(PHONG_SHADING) && defined(FRAGMENT_SHADER)) || (!defined(PHONG_SHADING) && defined(VERTEX_SHADER)))
#define LIGHTS_IN_THIS_STAGE
#endif

#if defined LIGHTS_IN_THIS_STAGE

#if !defined LIGHTS_DIRECTIONAL
#define LIGHTS_DIRECTIONAL 0
#endif
#if !defined LIGHTS_DIRECTIONAL_SPOT
#define LIGHTS_DIRECTIONAL_SPOT 0
#endif
#if !defined LIGHTS_POINT
#define LIGHTS_POINT 0
#endif
#if !defined LIGHTS_POINT_ATTENUATED
#define LIGHTS_POINT_ATTENUATED 0
#endif
#if !defined LIGHTS_SPOT
#define LIGHTS_SPOT 0
#endif
#if !defined LIGHTS_SPOT_ATTENUATED
#define LIGHTS_SPOT_ATTENUATED 0
#endif
#define FIRST_DIRECTIONAL_SPOT LIGHTS_DIRECTIONAL
#define FIRST_POINT (FIRST_DIRECTIONAL_SPOT + LIGHTS_DIRECTIONAL_SPOT)
#define FIRST_POINT_ATTENUATED (FIRST_POINT + LIGHTS_POINT)
#define FIRST_SPOT (FIRST_POINT_ATTENUATED + LIGHTS_POINT_ATTENUATED)
#define FIRST_SPOT_ATTENUATED (FIRST_SPOT + LIGHTS_SPOT)
#define LIGHT_COUNT (FIRST_SPOT_ATTENUATED + LIGHTS_SPOT_ATTENUATED)
// Which kinds' code the lights need at all: without a light of a kind its code is not generated.
#define ANY_POSITIONAL (LIGHTS_POINT + LIGHTS_POINT_ATTENUATED + LIGHTS_SPOT + LIGHTS_SPOT_ATTENUATED > 0)
#define ANY_SPOT (LIGHTS_DIRECTIONAL_SPOT + LIGHTS_SPOT + LIGHTS_SPOT_ATTENUATED > 0)
#define ANY_ATTENUATED (LIGHTS_POINT_ATTENUATED + LIGHTS_SPOT_ATTENUATED > 0)

struct Material {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 emission;
    float shininess;
};

uniform vec4 u_scene_ambient;  // GL_LIGHT_MODEL_AMBIENT
// Front then back: ambient, diffuse, specular, emission, (shininess, 0, 0, 0).
uniform vec4 u_material[10];
#if LIGHT_COUNT > 0
// Per light: ambient, diffuse, specular, position (eye space; a unit direction when w = 0, the point
// divided by w otherwise), (unit spot direction, cos cutoff), (spot exponent, kc, kl, kq), and the
// half vector normalize(direction + (0, 0, 1)) of a directional light (unused by positional ones).
#define LIGHT_ROWS 7
uniform vec4 u_light[LIGHT_COUNT * LIGHT_ROWS];
#endif

Material uniform_material(int side) {
    int b = side * 5;
    return Material(u_material[b], u_material[b + 1], u_material[b + 2], u_material[b + 3], u_material[b + 4].x);
}

// The current colour replaces the material properties glColorMaterial names, on the faces it names.
Material with_color(Material m, vec4 color, bool ambient, bool diffuse, bool specular, bool emission) {
    if (ambient) m.ambient = color;
    if (diffuse) m.diffuse = color;
    if (specular) m.specular = color;
    if (emission) m.emission = color;
    return m;
}

// x^s as llvmpipe's LIT computes it (measured): 0 for x <= 0 even when s = 0, so a shininess of 0
// gives 1 only where N·H > 0; never NaN.
float lit_power(float x, float s) {
    return x > 0.0 ? pow(x, s) : 0.0;
}

// One light's ambient + diffuse (into `color`) and specular (into `specular`); the constant
// arguments select the light's kind, so the compiler keeps only that kind's code (and kinds no
// enabled light has are not generated at all).
void add_light(int i, bool positional, bool spot, bool attenuated, vec3 P, vec3 N, Material m,
               inout vec3 color, inout vec3 specular) {
#if LIGHT_COUNT > 0
    vec4 position = u_light[i * LIGHT_ROWS + 3];
    vec3 L = position.xyz;
    float factor = 1.0;
#if ANY_POSITIONAL
    if (positional) {
        vec3 to_light = position.xyz - P;
        float d = length(to_light);
        L = to_light / d;
#if ANY_ATTENUATED
        if (attenuated) {
            vec4 k = u_light[i * LIGHT_ROWS + 5];
            factor = 1.0 / (k.y + k.z * d + k.w * d * d);
        }
#endif
    }
#endif
#if ANY_SPOT
    if (spot) {
        vec4 s = u_light[i * LIGHT_ROWS + 4];
        float c = dot(-L, s.xyz);
        factor *= c > s.w ? pow(c, u_light[i * LIGHT_ROWS + 5].x) : 0.0;  // Mesa's SLT: strictly inside
    }
#endif
    float n_dot_l = dot(N, L);
#if defined LOCAL_VIEWER
    vec3 V = -normalize(P);
#else
    vec3 V = vec3(0.0, 0.0, 1.0);
#endif
#if defined SPECULAR_REFLECT
    float s_dot = dot(2.0 * n_dot_l * N - L, V);  // the lecture's R·V, R = 2(N·L)N − L
#elif defined LOCAL_VIEWER
    float s_dot = dot(N, normalize(L + V));  // GL's N·H, H = L + V
#else
    // An infinite viewer: a directional light's H is the same at every vertex (uploaded).
#if ANY_POSITIONAL
    float s_dot = dot(N, positional ? normalize(L + V) : u_light[i * LIGHT_ROWS + 6].xyz);
#else
    float s_dot = dot(N, u_light[i * LIGHT_ROWS + 6].xyz);
#endif
#endif
    float f = n_dot_l > 0.0 ? lit_power(s_dot, m.shininess) : 0.0;
#if defined SHININESS_ZERO_QUIRK
    // Mesa specialises shininess 0 and skips N·H: 1 where N·L > 0, except that a light with a spot
    // cone or attenuation feeds N·L into every input of LIT, giving (N·L)^(N·L).
    float p = max(n_dot_l, 0.0);
    f = n_dot_l > 0.0 ? (spot || attenuated ? pow(p, min(p, 128.0)) : 1.0) : 0.0;
#endif
    color += factor * (m.ambient.rgb * u_light[i * LIGHT_ROWS].rgb + max(n_dot_l, 0.0) * m.diffuse.rgb * u_light[i * LIGHT_ROWS + 1].rgb);
    specular += factor * f * m.specular.rgb * u_light[i * LIGHT_ROWS + 2].rgb;
#endif
}

// The lighting equation at eye-space point P with normal N: the primary colour (alpha from the
// diffuse material) and, with GL_SEPARATE_SPECULAR_COLOR, the secondary one; both clamped as GL clamps.
#if defined SEPARATE_SPECULAR
#define SECONDARY_OUT , out vec4 secondary
#define SECONDARY(x) , x
#else
#define SECONDARY_OUT
#define SECONDARY(x)
#endif
vec4 shade(vec3 P, vec3 N, Material m SECONDARY_OUT) {
    vec3 color = m.emission.rgb + m.ambient.rgb * u_scene_ambient.rgb;
    vec3 specular = vec3(0.0);
#if LIGHTS_DIRECTIONAL > 0
    for (int i = 0; i < LIGHTS_DIRECTIONAL; ++i) add_light(i, false, false, false, P, N, m, color, specular);
#endif
#if LIGHTS_DIRECTIONAL_SPOT > 0
    for (int i = FIRST_DIRECTIONAL_SPOT; i < FIRST_POINT; ++i) add_light(i, false, true, false, P, N, m, color, specular);
#endif
#if LIGHTS_POINT > 0
    for (int i = FIRST_POINT; i < FIRST_POINT_ATTENUATED; ++i) add_light(i, true, false, false, P, N, m, color, specular);
#endif
#if LIGHTS_POINT_ATTENUATED > 0
    for (int i = FIRST_POINT_ATTENUATED; i < FIRST_SPOT; ++i) add_light(i, true, false, true, P, N, m, color, specular);
#endif
#if LIGHTS_SPOT > 0
    for (int i = FIRST_SPOT; i < FIRST_SPOT_ATTENUATED; ++i) add_light(i, true, true, false, P, N, m, color, specular);
#endif
#if LIGHTS_SPOT_ATTENUATED > 0
    for (int i = FIRST_SPOT_ATTENUATED; i < LIGHT_COUNT; ++i) add_light(i, true, true, true, P, N, m, color, specular);
#endif
#if defined SEPARATE_SPECULAR
    secondary = vec4(clamp(specular, 0.0, 1.0), 0.0);
#else
    color += specular;
#endif
    return clamp(vec4(color, m.diffuse.a), 0.0, 1.0);
}

#if !defined COLOR_MATERIAL_FRONT_AMBIENT
#define COLOR_MATERIAL_FRONT_AMBIENT false
#endif
#if !defined COLOR_MATERIAL_FRONT_DIFFUSE
#define COLOR_MATERIAL_FRONT_DIFFUSE false
#endif
#if !defined COLOR_MATERIAL_FRONT_SPECULAR
#define COLOR_MATERIAL_FRONT_SPECULAR false
#endif
#if !defined COLOR_MATERIAL_FRONT_EMISSION
#define COLOR_MATERIAL_FRONT_EMISSION false
#endif
#if !defined COLOR_MATERIAL_BACK_AMBIENT
#define COLOR_MATERIAL_BACK_AMBIENT false
#endif
#if !defined COLOR_MATERIAL_BACK_DIFFUSE
#define COLOR_MATERIAL_BACK_DIFFUSE false
#endif
#if !defined COLOR_MATERIAL_BACK_SPECULAR
#define COLOR_MATERIAL_BACK_SPECULAR false
#endif
#if !defined COLOR_MATERIAL_BACK_EMISSION
#define COLOR_MATERIAL_BACK_EMISSION false
#endif
#define FRONT_TRACKS COLOR_MATERIAL_FRONT_AMBIENT, COLOR_MATERIAL_FRONT_DIFFUSE, COLOR_MATERIAL_FRONT_SPECULAR, COLOR_MATERIAL_FRONT_EMISSION
#define BACK_TRACKS COLOR_MATERIAL_BACK_AMBIENT, COLOR_MATERIAL_BACK_DIFFUSE, COLOR_MATERIAL_BACK_SPECULAR, COLOR_MATERIAL_BACK_EMISSION

#endif  // LIGHTS_IN_THIS_STAGE

#if defined VERTEX_SHADER

#if defined POLYGON_LINES
// The geometry stage below turns each triangle into the edges of its polygon and hands the colours
// on under the names the fragment shader reads; here they are the geometry stage's inputs.
#define v_color vs_color
#define v_front_primary vs_front_primary
#define v_back_primary vs_back_primary
#define v_front_secondary vs_front_secondary
#define v_back_secondary vs_back_secondary
#define v_eye_position vs_eye_position
#define v_eye_normal vs_eye_normal
#define v_front_ambient vs_front_ambient
#define v_front_diffuse vs_front_diffuse
#define v_front_specular vs_front_specular
#define v_front_emission vs_front_emission
#define v_back_ambient vs_back_ambient
#define v_back_diffuse vs_back_diffuse
#define v_back_specular vs_back_specular
#define v_back_emission vs_back_emission
#define v_shininess vs_shininess
#define v_texcoord0 vs_texcoord0
#define v_texcoord1 vs_texcoord1
in float in_edge_flag;  // 1 where the edge from this corner to the triangle's next is the polygon's
out float vs_edge_flag;
#endif

#if defined FOG
// The fog coordinate: the vertex's |eye z|, as Mesa's ffvertex_prog.c makes it (FDM_EYE_PLANE_ABS),
// interpolated like any varying; the factor is computed per fragment from it, as Mesa does.
#if defined POLYGON_LINES
#define v_fog vs_fog
#endif
#if !defined LIGHTING
uniform mat4 u_eye_from_object;
#endif
out float v_fog;
#endif

#if defined CLIP_PLANES
// The enabled planes in eye space (app/gl/clip_planes.py), in plane order.
#if !defined LIGHTING && !defined FOG
uniform mat4 u_eye_from_object;
#endif
uniform vec4 u_clip_plane[CLIP_PLANES];
out float gl_ClipDistance[CLIP_PLANES];
#endif

in vec4 in_position;
in vec3 in_normal;
#if defined COLOR_UNIFORM
uniform vec4 u_color;  // a mesh drawn from a cached buffer takes the current colour
#define VERTEX_COLOR u_color
#else
in vec4 in_color;
#define VERTEX_COLOR in_color
#endif
#if defined MATERIAL_PER_VERTEX
in vec4 in_front_ambient, in_front_diffuse, in_front_specular, in_front_emission;
in vec4 in_back_ambient, in_back_diffuse, in_back_specular, in_back_emission;
in float in_front_shininess, in_back_shininess;
#endif
#if defined TEXTURE
// Each enabled unit's texture coordinate (TEXTURE0, TEXTURE1: app/gl/texture_units.py), through its
// texture matrix; interpolated with perspective as GL's is.
#if defined TEXCOORD_UNIFORM
uniform vec4 u_texcoord[2];  // the current ones: a display list or GLUT solid whose vertices carry none
#endif
uniform mat4 u_texture_matrix[2];
#if defined TEXTURE0
#if defined TEXCOORD_UNIFORM
#define VERTEX_TEXCOORD0 u_texcoord[0]
#else
in vec4 in_texcoord0;
#define VERTEX_TEXCOORD0 in_texcoord0
#endif
out vec4 v_texcoord0;
#endif
#if defined TEXTURE1
#if defined TEXCOORD_UNIFORM
#define VERTEX_TEXCOORD1 u_texcoord[1]
#else
in vec4 in_texcoord1;
#define VERTEX_TEXCOORD1 in_texcoord1
#endif
out vec4 v_texcoord1;
#endif
#if defined TEXGEN
// glTexGen (GL 1.1 §2.10.4) replaces s and/or t: a plane through the object or eye position, or
// the sphere map of the eye-space reflection vector, as Mesa's ffvertex_prog.c computes it. The
// modes are constants (TEXGEN<unit>_S, TEXGEN<unit>_T: 0 none, then the GEN_* below), so the
// compiler keeps only the branches a unit takes.
#define GEN_OBJECT 1
#define GEN_EYE 2
#define GEN_SPHERE 3
uniform vec4 u_texgen_object[4];  // unit u's s and t planes at 2u and 2u + 1
uniform vec4 u_texgen_eye[4];  // as GL stores them: the planes through the inverse modelview
uniform mat4 u_texgen_modelview;
#if defined TEXGEN_SPHERE
uniform mat3 u_texgen_normal_matrix;
vec2 sphere_map() {
    vec3 u = normalize((u_texgen_modelview * in_position).xyz);
    vec3 n = u_texgen_normal_matrix * in_normal;
#if defined TEXGEN_NORMALIZE
    n = normalize(n);
#endif
    vec3 r = u - 2.0 * n * dot(n, u);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return r.xy / m + 0.5;
}
#endif
float generated(float given, int mode, int plane, int axis) {
    if (mode == GEN_OBJECT) return dot(u_texgen_object[plane], in_position);
    if (mode == GEN_EYE) return dot(u_texgen_eye[plane], u_texgen_modelview * in_position);
#if defined TEXGEN_SPHERE
    if (mode == GEN_SPHERE) return sphere_map()[axis];
#endif
    return given;
}
vec4 generated_texcoord(vec4 tc, int unit, int s_mode, int t_mode) {
    tc.s = generated(tc.s, s_mode, 2 * unit, 0);
    tc.t = generated(tc.t, t_mode, 2 * unit + 1, 1);
    return tc;
}
#define GENERATED(tc, unit, s_mode, t_mode) generated_texcoord(tc, unit, s_mode, t_mode)
#else
#define GENERATED(tc, unit, s_mode, t_mode) (tc)
#endif
#endif
uniform mat4 u_clip_from_object;
#if defined POINT_SNAP
uniform float u_point_size;
uniform vec4 u_viewport;
#endif

#if defined LIGHTING
uniform mat4 u_eye_from_object;
uniform mat3 u_normal_matrix;  // the inverse transpose of the modelview's upper 3x3
#if defined RESCALE_NORMAL
uniform float u_normal_scale;  // GL_RESCALE_NORMAL's f
#endif
#endif

#if !defined LIGHTING
SHADE out vec4 v_color;
#elif defined PHONG_SHADING
out vec3 v_eye_position;
out vec3 v_eye_normal;
out vec4 v_color;
#if defined MATERIAL_PER_VERTEX
out vec4 v_front_ambient, v_front_diffuse, v_front_specular, v_front_emission;
out vec4 v_back_ambient, v_back_diffuse, v_back_specular, v_back_emission;
out vec2 v_shininess;
#endif
#else
SHADE out vec4 v_front_primary;
#if defined TWO_SIDE
SHADE out vec4 v_back_primary;
#endif
#if defined SEPARATE_SPECULAR
SHADE out vec4 v_front_secondary;
#if defined TWO_SIDE
SHADE out vec4 v_back_secondary;
#endif
#endif
#endif

void main() {
    gl_Position = u_clip_from_object * in_position;
#if defined POINT_SNAP
    // Only points read it: written for triangles it is one more output per vertex for llvmpipe
    // (polygons in GL_POINT mode take glPointSize's fixed size instead, app/gl/drawing.py).
    gl_PointSize = u_point_size;
#endif
#if defined POLYGON_LINES
    vs_edge_flag = in_edge_flag;
#endif
#if defined TEXTURE0
    v_texcoord0 = u_texture_matrix[0] * GENERATED(VERTEX_TEXCOORD0, 0, TEXGEN0_S, TEXGEN0_T);
#endif
#if defined TEXTURE1
    v_texcoord1 = u_texture_matrix[1] * GENERATED(VERTEX_TEXCOORD1, 1, TEXGEN1_S, TEXGEN1_T);
#endif
#if defined FOG
    v_fog = abs((u_eye_from_object * in_position).z);
#endif
#if defined CLIP_PLANES
    vec4 clip_eye = u_eye_from_object * in_position;
    for (int i = 0; i < CLIP_PLANES; ++i) gl_ClipDistance[i] = dot(u_clip_plane[i], clip_eye);
#endif
#if defined POINT_SNAP
    // A core profile rasterises points as sprites around the exact centre; GL 1.x puts the centre
    // of an odd-sized point at a pixel centre and of an even-sized one at a pixel corner. The
    // position is first rounded to llvmpipe's 1/256-pixel grid, as its rasteriser rounds every
    // vertex, so that a point given on a pixel edge (glVertex2i) stays there despite float rounding.
    vec2 window = u_viewport.xy + (gl_Position.xy / gl_Position.w * 0.5 + 0.5) * u_viewport.zw;
    window = round(window * 256.0) / 256.0;
    window = mod(round(u_point_size), 2.0) == 1.0 ? floor(window) + 0.5 : floor(window + 0.5);
    gl_Position.xy = ((window - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0) * gl_Position.w;
#endif
#if !defined LIGHTING
    v_color = clamp(VERTEX_COLOR, 0.0, 1.0);
#else
    vec3 P = (u_eye_from_object * in_position).xyz;
    vec3 N = u_normal_matrix * in_normal;
#if defined NORMALIZE
    N = normalize(N);
#elif defined RESCALE_NORMAL
    N *= u_normal_scale;
#endif
#if defined PHONG_SHADING
    v_eye_position = P;
    v_eye_normal = N;
    v_color = VERTEX_COLOR;
#if defined MATERIAL_PER_VERTEX
    v_front_ambient = in_front_ambient; v_front_diffuse = in_front_diffuse;
    v_front_specular = in_front_specular; v_front_emission = in_front_emission;
    v_back_ambient = in_back_ambient; v_back_diffuse = in_back_diffuse;
    v_back_specular = in_back_specular; v_back_emission = in_back_emission;
    v_shininess = vec2(in_front_shininess, in_back_shininess);
#endif
#else
#if defined MATERIAL_PER_VERTEX
    Material front = Material(in_front_ambient, in_front_diffuse, in_front_specular, in_front_emission, in_front_shininess);
#else
    Material front = uniform_material(0);
#endif
    v_front_primary = shade(P, N, with_color(front, VERTEX_COLOR, FRONT_TRACKS) SECONDARY(v_front_secondary));
#if defined TWO_SIDE
    // A back-facing polygon: the back material and the negated normal (§2.14.1).
#if defined MATERIAL_PER_VERTEX
    Material back = Material(in_back_ambient, in_back_diffuse, in_back_specular, in_back_emission, in_back_shininess);
#else
    Material back = uniform_material(1);
#endif
    v_back_primary = shade(P, -N, with_color(back, VERTEX_COLOR, BACK_TRACKS) SECONDARY(v_back_secondary));
#endif
#endif
#endif
}

#elif defined GEOMETRY_SHADER

// glPolygonMode(GL_LINE) on quads, quad strips and polygons (POLYGON_LINES): GL draws only the
// polygon's own edges, not the diagonals its triangles add (GL 2.1 §2.6.2, edge flags), which a core
// profile's line mode cannot leave out. Each triangle becomes the lines of its flagged edges, in
// the order and direction Mesa's draw module gives them (draw_pipe_unfilled.c: v2→v0, v0→v1,
// v1→v2), coloured as its face shows: the back colour for a back face under two-sided lighting,
// the provoking (last) corner's colour on every edge with flat shading.
layout(triangles) in;
layout(line_strip, max_vertices = 6) out;

uniform int u_line_faces;  // bit 0: front-facing triangles become lines, bit 1: back-facing ones
uniform bool u_front_ccw;  // glFrontFace(GL_CCW)

in float vs_edge_flag[];
#if defined TEXTURE0
in vec4 vs_texcoord0[];
out vec4 v_texcoord0;
#endif
#if defined TEXTURE1
in vec4 vs_texcoord1[];
out vec4 v_texcoord1;
#endif
#if defined FOG
in float vs_fog[];
out float v_fog;  // each corner's own: fog follows the position, not the shading
#endif
#if defined CLIP_PLANES
in gl_PerVertex {
    vec4 gl_Position;
    float gl_PointSize;
    float gl_ClipDistance[CLIP_PLANES];
} gl_in[];
out float gl_ClipDistance[CLIP_PLANES];
#endif
#if !defined LIGHTING
SHADE in vec4 vs_color[];
SHADE out vec4 v_color;
#elif defined PHONG_SHADING
in vec3 vs_eye_position[];
in vec3 vs_eye_normal[];
in vec4 vs_color[];
out vec3 v_eye_position;
out vec3 v_eye_normal;
out vec4 v_color;
flat out int v_back_face;  // the face the line comes from (a line's own gl_FrontFacing is true)
#if defined MATERIAL_PER_VERTEX
in vec4 vs_front_ambient[], vs_front_diffuse[], vs_front_specular[], vs_front_emission[];
in vec4 vs_back_ambient[], vs_back_diffuse[], vs_back_specular[], vs_back_emission[];
in vec2 vs_shininess[];
out vec4 v_front_ambient, v_front_diffuse, v_front_specular, v_front_emission;
out vec4 v_back_ambient, v_back_diffuse, v_back_specular, v_back_emission;
out vec2 v_shininess;
#endif
#else
SHADE in vec4 vs_front_primary[];
SHADE out vec4 v_front_primary;
#if defined TWO_SIDE
SHADE in vec4 vs_back_primary[];
SHADE out vec4 v_back_primary;
#endif
#if defined SEPARATE_SPECULAR
SHADE in vec4 vs_front_secondary[];
SHADE out vec4 v_front_secondary;
#if defined TWO_SIDE
SHADE in vec4 vs_back_secondary[];
SHADE out vec4 v_back_secondary;
#endif
#endif
#endif

// One corner of an edge: its position, and the colours of the corner `shaded` (the provoking corner
// with flat shading), from the side the face shows. Line fragments are always front-facing, so the
// chosen colour goes out in both slots.
void corner(int at, int shaded, bool back) {
    gl_Position = gl_in[at].gl_Position;
#if defined TEXTURE0
    v_texcoord0 = vs_texcoord0[at];  // interpolated along the edge whatever the shade model
#endif
#if defined TEXTURE1
    v_texcoord1 = vs_texcoord1[at];
#endif
#if defined FOG
    v_fog = vs_fog[at];
#endif
#if defined CLIP_PLANES
    for (int i = 0; i < CLIP_PLANES; ++i) gl_ClipDistance[i] = gl_in[at].gl_ClipDistance[i];
#endif
#if !defined LIGHTING
    v_color = vs_color[shaded];
#elif defined PHONG_SHADING
    v_eye_position = vs_eye_position[shaded];
    v_eye_normal = vs_eye_normal[shaded];
    v_color = vs_color[shaded];
    v_back_face = back ? 1 : 0;
#if defined MATERIAL_PER_VERTEX
    v_front_ambient = vs_front_ambient[shaded]; v_front_diffuse = vs_front_diffuse[shaded];
    v_front_specular = vs_front_specular[shaded]; v_front_emission = vs_front_emission[shaded];
    v_back_ambient = vs_back_ambient[shaded]; v_back_diffuse = vs_back_diffuse[shaded];
    v_back_specular = vs_back_specular[shaded]; v_back_emission = vs_back_emission[shaded];
    v_shininess = vs_shininess[shaded];
#endif
#else
    v_front_primary = vs_front_primary[shaded];
#if defined TWO_SIDE
    if (back) v_front_primary = vs_back_primary[shaded];
    v_back_primary = v_front_primary;
#endif
#if defined SEPARATE_SPECULAR
    v_front_secondary = vs_front_secondary[shaded];
#if defined TWO_SIDE
    if (back) v_front_secondary = vs_back_secondary[shaded];
    v_back_secondary = v_front_secondary;
#endif
#endif
#endif
    EmitVertex();
}

void edge(int from, int to, bool back) {
    if (vs_edge_flag[from] < 0.5) return;
#if defined FLAT_SHADING
    corner(from, 2, back);
    corner(to, 2, back);
#else
    corner(from, from, back);
    corner(to, to, back);
#endif
    EndPrimitive();
}

void main() {
    vec2 a = gl_in[0].gl_Position.xy / gl_in[0].gl_Position.w;
    vec2 b = gl_in[1].gl_Position.xy / gl_in[1].gl_Position.w;
    vec2 c = gl_in[2].gl_Position.xy / gl_in[2].gl_Position.w;
    bool ccw = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y) > 0.0;
    bool back = ccw != u_front_ccw;  // a triangle without area counts as clockwise, as in Mesa
    if ((u_line_faces & (back ? 2 : 1)) == 0) return;
    edge(2, 0, back);
    edge(0, 1, back);
    edge(1, 2, back);
}

#elif defined FRAGMENT_SHADER

out vec4 f_color;

#if defined TEXTURE
// The texture environment (GL 1.1 §3.8.9, table 3.22; GL 1.3 §3.8.16 for several units) on the
// fragment's colour f, one enabled unit after the other, each taking the one before's result as
// its f. The texture's swizzle (app/gl/texture_calls.py) gives t its base format's components;
// `base` says which of them the format has, the others come from the fragment. Mode and base are
// constants (TEXTURE<unit>_MODE, TEXTURE<unit>_BASE), so the compiler keeps only the unit's own
// code; a mode's text is here only where some unit uses it (TEXTURE_<MODE>).
#define ENV_REPLACE 1
#define ENV_MODULATE 2
#define ENV_DECAL 3
#define ENV_BLEND 4
#define ENV_ADD 5
#define ENV_COMBINE 6
#define BASE_RGB 1
#define BASE_RGBA 2
#define BASE_LUMINANCE 3
#define BASE_LUMINANCE_ALPHA 4
#define BASE_ALPHA 5
#define BASE_INTENSITY 6
#if defined TEXTURE_BLEND || defined TEXTURE_COMBINE
uniform vec4 u_texture_env_color[2];  // each unit's GL_TEXTURE_ENV_COLOR
#endif
vec4 texture_environment(vec4 f, vec4 t, int mode, int base, int unit) {
    bool has_color = base != BASE_ALPHA;
    bool has_alpha = base != BASE_RGB && base != BASE_LUMINANCE;
    bool intensity = base == BASE_INTENSITY;  // GL_ADD and GL_BLEND treat its alpha as a colour
    vec4 c = f;
#if defined TEXTURE_REPLACE
    if (mode == ENV_REPLACE) {
        if (has_color) c.rgb = t.rgb;
        if (has_alpha) c.a = t.a;
    }
#endif
#if defined TEXTURE_MODULATE
    if (mode == ENV_MODULATE) {
        if (has_color) c.rgb = f.rgb * t.rgb;
        if (has_alpha) c.a = f.a * t.a;
    }
#endif
#if defined TEXTURE_DECAL
    if (mode == ENV_DECAL) c.rgb = has_alpha ? mix(f.rgb, t.rgb, t.a) : t.rgb;
#endif
#if defined TEXTURE_ADD
    if (mode == ENV_ADD) {
        if (has_color) c.rgb = min(f.rgb + t.rgb, 1.0);
        if (intensity) c.a = min(f.a + t.a, 1.0);
        else if (has_alpha) c.a = f.a * t.a;
    }
#endif
#if defined TEXTURE_BLEND
    if (mode == ENV_BLEND) {
        if (has_color) c.rgb = mix(f.rgb, u_texture_env_color[unit].rgb, t.rgb);
        if (intensity) c.a = mix(f.a, u_texture_env_color[unit].a, t.a);
        else if (has_alpha) c.a = f.a * t.a;
    }
#endif
    return c;
}
#include "texture_combine.glsl"
#if defined TEXTURE_LOD
// A mipmapped texture's level of detail as llvmpipe finds it for Mesa's own pipeline. Mesa's OSMesa
// framebuffer is upside down, and llvmpipe takes each 2x2 quad's x derivative from the quad's first
// row in memory: there the upper row, here the lower one (tests/gl/test_texture_lod.py). So the LOD
// is queried of the coordinates with the quad's two rows swapped. LOD_EXPLICIT looks the texel up
// at that LOD (one query; the lookup computes no LOD of its own); LOD_BIASED moves the draw's own
// LOD onto it by a bias, none where they agree (GL_NEAREST_MIPMAP_LINEAR, whose explicit-LOD blend
// rounds differently in llvmpipe: app/gl/texturing.py). An explicit gradient rounds differently
// under every filter. The query's LOD is before the sampler's LOD bias, which an explicit LOD also
// gets: none is set (app/gl/texture_calls.py sets only filters, wraps and GL_TEXTURE_MAX_LEVEL).
#define LOD_EXPLICIT 1
#define LOD_BIASED 2
float swapped_rows_lod(sampler2D sampler, vec2 st) {
    vec2 step_up = dFdyFine(st);
    vec2 swapped = (int(floor(gl_FragCoord.y)) & 1) == 0 ? st + step_up : st - step_up;
    return textureQueryLOD(sampler, swapped).y;
}
#endif
// A unit's texel at its interpolated coordinate; clamp_s/t: GL_CLAMP under GL_LINEAR, where the
// coordinate is clamped to [0, 1] and the sampler then blends the border in at the edge; one_d: a
// 1D texture, its one row whatever t is (app/gl/texturing.py); lod: how Mesa's level of detail is taken
// (0: as the sampler finds it).
vec4 texel(sampler2D sampler, vec4 tc, bool clamp_s, bool clamp_t, bool one_d, int lod) {
    vec2 st = tc.xy / tc.w;
    if (one_d) st.y = 0.5;
    if (clamp_s) st.x = clamp(st.x, 0.0, 1.0);
    if (clamp_t) st.y = clamp(st.y, 0.0, 1.0);
#if defined TEXTURE_LOD
    if (lod == LOD_EXPLICIT) return textureLod(sampler, st, swapped_rows_lod(sampler, st));
    if (lod == LOD_BIASED) {
        float bias = swapped_rows_lod(sampler, st) - textureQueryLOD(sampler, st).y;
        return bias == 0.0 ? texture(sampler, st) : texture(sampler, st, bias);
    }
#endif
    return texture(sampler, st);
}
#if defined TEXTURE0
uniform sampler2D u_texture0;
in vec4 v_texcoord0;
#define TEXEL0 texel(u_texture0, v_texcoord0, TEXTURE0_CLAMP_S, TEXTURE0_CLAMP_T, TEXTURE0_1D, TEXTURE0_LOD)
#if TEXTURE0_MODE == ENV_COMBINE
#define UNIT0(f) texture_combine(f, TEXEL0, primary, 0, TEXTURE0_COMBINE_RGB, TEXTURE0_COMBINE_ALPHA, TEXTURE0_OPERANDS_RGB, TEXTURE0_OPERANDS_ALPHA)
#else
#define UNIT0(f) texture_environment(f, TEXEL0, TEXTURE0_MODE, TEXTURE0_BASE, 0)
#endif
#else
#define UNIT0(f) (f)
#endif
#if defined TEXTURE1
uniform sampler2D u_texture1;
in vec4 v_texcoord1;
#define TEXEL1 texel(u_texture1, v_texcoord1, TEXTURE1_CLAMP_S, TEXTURE1_CLAMP_T, TEXTURE1_1D, TEXTURE1_LOD)
#if TEXTURE1_MODE == ENV_COMBINE
#define UNIT1(f) texture_combine(f, TEXEL1, primary, 1, TEXTURE1_COMBINE_RGB, TEXTURE1_COMBINE_ALPHA, TEXTURE1_OPERANDS_RGB, TEXTURE1_OPERANDS_ALPHA)
#else
#define UNIT1(f) texture_environment(f, TEXEL1, TEXTURE1_MODE, TEXTURE1_BASE, 1)
#endif
#else
#define UNIT1(f) (f)
#endif
vec4 texture_units(vec4 f) {
    vec4 primary = f;  // GL_COMBINE's GL_PRIMARY_COLOR: the colour before any unit
    return UNIT1(UNIT0(f));
}
// GL_SEPARATE_SPECULAR_COLOR: the texture applies to the primary colour, the specular is added after.
#define TEXTURED(color) texture_units(color)
#else
#define TEXTURED(color) (color)
#endif

#if defined FOG
in float v_fog;
// (linear scale, linear offset, exp scale, exp2 scale), then the fog colour: app/gl/fog_state.py.
uniform vec4 u_fog[2];
#endif

#if defined POLYGON_STIPPLE
uniform uint u_stipple[32];  // row y % 32 from the bottom; bit 31 is column x % 32 = 0
#endif

#if defined ALPHA_TEST
uniform float u_alpha_ref;  // glAlphaFunc's reference, clamped to [0, 1]
#endif

#if !defined LIGHTING
SHADE in vec4 v_color;
#elif defined PHONG_SHADING
in vec3 v_eye_position;
in vec3 v_eye_normal;
in vec4 v_color;
#if defined MATERIAL_PER_VERTEX
in vec4 v_front_ambient, v_front_diffuse, v_front_specular, v_front_emission;
in vec4 v_back_ambient, v_back_diffuse, v_back_specular, v_back_emission;
in vec2 v_shininess;
#endif
#if defined POLYGON_LINES
flat in int v_back_face;
#endif
#else
SHADE in vec4 v_front_primary;
#if defined TWO_SIDE
SHADE in vec4 v_back_primary;
#endif
#if defined SEPARATE_SPECULAR
SHADE in vec4 v_front_secondary;
#if defined TWO_SIDE
SHADE in vec4 v_back_secondary;
#endif
#endif
#endif

void main() {
#if defined POLYGON_STIPPLE
    // In window coordinates, as GL 2.1 §3.6.2 places the pattern.
    uvec2 stipple_at = uvec2(gl_FragCoord.xy) % 32u;
    if (((u_stipple[stipple_at.y] >> (31u - stipple_at.x)) & 1u) == 0u) discard;
#endif
#if !defined LIGHTING
    f_color = v_color;
#elif defined PHONG_SHADING
    // Phong shading: the interpolated normal, renormalised, lit at every fragment.
    vec3 N = normalize(v_eye_normal);
    bool back_face = false;
#if defined TWO_SIDE && defined POLYGON_LINES
    back_face = v_back_face != 0;
#elif defined TWO_SIDE
    back_face = !gl_FrontFacing;
#endif
#if defined MATERIAL_PER_VERTEX
    Material m = back_face
        ? Material(v_back_ambient, v_back_diffuse, v_back_specular, v_back_emission, v_shininess.y)
        : Material(v_front_ambient, v_front_diffuse, v_front_specular, v_front_emission, v_shininess.x);
#else
    Material m = uniform_material(back_face ? 1 : 0);
#endif
    m = back_face ? with_color(m, v_color, BACK_TRACKS) : with_color(m, v_color, FRONT_TRACKS);
#if defined SEPARATE_SPECULAR
    vec4 secondary;
    vec4 primary = shade(v_eye_position, back_face ? -N : N, m, secondary);
    f_color = TEXTURED(primary) + secondary;
#if !defined FOG  // Mesa fogs the unclamped sum (measured); the colour buffer clamps the result
    f_color = clamp(f_color, 0.0, 1.0);
#endif
#else
    f_color = shade(v_eye_position, back_face ? -N : N, m);
#endif
#elif defined SEPARATE_SPECULAR
#if defined TWO_SIDE
    // Facing is decided in window space by glFrontFace, as GL decides it.
    f_color = gl_FrontFacing ? TEXTURED(v_front_primary) + v_front_secondary : TEXTURED(v_back_primary) + v_back_secondary;
#else
    f_color = TEXTURED(v_front_primary) + v_front_secondary;
#endif
#if !defined FOG  // Mesa fogs the unclamped sum (measured); the colour buffer clamps the result
    f_color = clamp(f_color, 0.0, 1.0);
#endif
#else
    // One colour, clamped per vertex already; interpolation keeps it in [0, 1] (as Mesa's own
    // fixed-function fragment program, nothing is done to it here).
#if defined TWO_SIDE
    f_color = gl_FrontFacing ? v_front_primary : v_back_primary;
#else
    f_color = v_front_primary;
#endif
#endif
#if defined TEXTURE && !defined SEPARATE_SPECULAR
    f_color = texture_units(f_color);
#endif
#if defined FOG
    // GL 2.1 §3.10 with Mesa's constants and operations (st_nir_lower_fog.c): the factor
    // clamped to [0, 1], then C = f C + (1 - f) fog colour on red, green and blue; alpha keeps.
#if defined FOG_LINEAR
    float fog = clamp(v_fog * u_fog[0].x + u_fog[0].y, 0.0, 1.0);
#elif defined FOG_EXP
    float fog = clamp(exp2(-(v_fog * u_fog[0].z)), 0.0, 1.0);
#else
    float fog_z = v_fog * u_fog[0].w;
    float fog = clamp(exp2(-(fog_z * fog_z)), 0.0, 1.0);
#endif
    f_color.rgb = mix(u_fog[1].rgb, f_color.rgb, fog);
#endif
#if defined ALPHA_TEST
    // After fog, as GL orders them; the alpha the colour buffer would get is compared.
    float alpha = clamp(f_color.a, 0.0, 1.0);
#if defined ALPHA_NEVER
    bool passes = false;
#elif defined ALPHA_LESS
    bool passes = alpha < u_alpha_ref;
#elif defined ALPHA_EQUAL
    bool passes = alpha == u_alpha_ref;
#elif defined ALPHA_LEQUAL
    bool passes = alpha <= u_alpha_ref;
#elif defined ALPHA_GREATER
    bool passes = alpha > u_alpha_ref;
#elif defined ALPHA_NOTEQUAL
    bool passes = alpha != u_alpha_ref;
#else
    bool passes = alpha >= u_alpha_ref;
#endif
    if (!passes) discard;
#endif
}

#endif
