// GL_COMBINE's part of the texture environment, included by fixed_function.glsl's fragment stage
// (`#include`, resolved by app/gl/programs.py): see app/gl/texture_combine.py.
#if defined TEXTURE_COMBINE
// GL_COMBINE (GL 1.3 §3.8.13): RGB and alpha each a function of three sources. A unit's
// TEXTUREn_COMBINE_RGB/ALPHA are ivec4(function, source 0, source 1, source 2), its
// TEXTUREn_OPERANDS_RGB/ALPHA ivec3(operand 0, 1, 2), in the numbers below
// (app/gl/texture_combine.py); the scales are uniforms.
#define C_REPLACE 1
#define C_MODULATE 2
#define C_ADD 3
#define C_ADD_SIGNED 4
#define C_INTERPOLATE 5
#define C_SUBTRACT 6
#define C_DOT3_RGB 7
#define C_DOT3_RGBA 8
#define SRC_TEXTURE 1
#define SRC_CONSTANT 2
#define SRC_PRIMARY 3
#define SRC_PREVIOUS 4
#define OP_SRC_COLOR 1
#define OP_ONE_MINUS_SRC_COLOR 2
#define OP_SRC_ALPHA 3
#define OP_ONE_MINUS_SRC_ALPHA 4
uniform vec2 u_texture_combine_scale[2];  // each unit's GL_RGB_SCALE, GL_ALPHA_SCALE
vec4 combine_source(int source, vec4 t, vec4 previous, vec4 primary, int unit) {
    if (source == SRC_TEXTURE) return t;
    if (source == SRC_CONSTANT) return u_texture_env_color[unit];
    if (source == SRC_PRIMARY) return primary;
    return previous;
}
vec3 rgb_operand(int operand, vec4 c) {
    if (operand == OP_SRC_COLOR) return c.rgb;
    if (operand == OP_ONE_MINUS_SRC_COLOR) return 1.0 - c.rgb;
    if (operand == OP_SRC_ALPHA) return vec3(c.a);
    return vec3(1.0 - c.a);
}
float alpha_operand(int operand, vec4 c) {
    return operand == OP_SRC_ALPHA ? c.a : 1.0 - c.a;
}
vec3 combined_rgb(int function, vec3 a0, vec3 a1, vec3 a2) {
    if (function == C_REPLACE) return a0;
    if (function == C_MODULATE) return a0 * a1;
    if (function == C_ADD) return a0 + a1;
    if (function == C_ADD_SIGNED) return a0 + a1 - 0.5;
    if (function == C_INTERPOLATE) return mix(a1, a0, a2);  // GL: a0 a2 + a1 (1 - a2), as Mesa computes it
    if (function == C_SUBTRACT) return a0 - a1;
    return vec3(4.0 * dot(a0 - 0.5, a1 - 0.5));  // GL_DOT3_RGB(A)
}
float combined_alpha(int function, float a0, float a1, float a2) {
    if (function == C_REPLACE) return a0;
    if (function == C_MODULATE) return a0 * a1;
    if (function == C_ADD) return a0 + a1;
    if (function == C_ADD_SIGNED) return a0 + a1 - 0.5;
    if (function == C_INTERPOLATE) return mix(a1, a0, a2);  // GL: a0 a2 + a1 (1 - a2), as Mesa computes it
    return a0 - a1;  // GL_SUBTRACT
}
vec4 texture_combine(vec4 previous, vec4 t, vec4 primary, int unit, ivec4 rgb, ivec4 alpha, ivec3 rgb_operands, ivec3 alpha_operands) {
    vec3 c = combined_rgb(rgb.x,
        rgb_operand(rgb_operands.x, combine_source(rgb.y, t, previous, primary, unit)),
        rgb_operand(rgb_operands.y, combine_source(rgb.z, t, previous, primary, unit)),
        rgb_operand(rgb_operands.z, combine_source(rgb.w, t, previous, primary, unit)));
    vec2 scale = u_texture_combine_scale[unit];
    if (rgb.x == C_DOT3_RGBA) return clamp(vec4(c * scale.x, c.r * scale.x), 0.0, 1.0);  // alpha is the dot
    float a = combined_alpha(alpha.x,
        alpha_operand(alpha_operands.x, combine_source(alpha.y, t, previous, primary, unit)),
        alpha_operand(alpha_operands.y, combine_source(alpha.z, t, previous, primary, unit)),
        alpha_operand(alpha_operands.z, combine_source(alpha.w, t, previous, primary, unit)));
    return clamp(vec4(c * scale.x, a * scale.y), 0.0, 1.0);
}
#endif
