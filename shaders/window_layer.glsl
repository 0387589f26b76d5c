// The window's layers (app/scene/compositor.py): a picture put on the window at whole-pixel zoom.
// Each window pixel fetches exactly one texel (texelFetch, no filtering), so a zoom of 1 copies
// the picture bit for bit and a zoom of 3 makes every pixel a 3x3 block.
#if defined VERTEX_SHADER

uniform vec4 u_rect;  // clip-space x0, y0, x1, y1 of the picture on the target

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    gl_Position = vec4(mix(u_rect.xy, u_rect.zw, corner), 0.0, 1.0);
}

#elif defined FRAGMENT_SHADER

uniform sampler2D u_picture;
uniform vec2 u_origin;  // target pixel of the picture's lower-left corner
uniform int u_zoom;
out vec4 f_color;

void main() {
    ivec2 texel = ivec2(floor((gl_FragCoord.xy - u_origin) / float(u_zoom)));
    f_color = texelFetch(u_picture, clamp(texel, ivec2(0), textureSize(u_picture, 0) - 1), 0);
}

#endif
