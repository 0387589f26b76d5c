// glDrawPixels / glCopyPixels as Mesa's state tracker draws them: a window-space quad from the
// (rounded) raster position to raster + size * zoom, its texture coordinates interpolated across
// it and sampled NEAREST. Doing the same arithmetic on the same rasterizer is what makes
// fractional zooms pick the same texel as Mesa at every pixel, ties included (GL 1.x, 3.6.4).
#if defined VERTEX_SHADER

uniform vec4 u_rect;        // clip-space x0, y0, x1, y1, computed in float32 as Mesa does
uniform float u_depth;      // clip-space z of the raster position
uniform vec2 u_max_coord;   // texture coordinate at (x1, y1): size / texture size
out vec2 v_texcoord;

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    gl_Position = vec4(mix(u_rect.xy, u_rect.zw, corner), u_depth, 1.0);
    v_texcoord = corner * u_max_coord;
}

#elif defined FRAGMENT_SHADER

uniform sampler2D u_pixels;
in vec2 v_texcoord;
out vec4 f_color;

#if defined BITMAP
// glBitmap: the texture is the bitmap's mask (1 where a bit is set); set bits write the raster
// colour, clear bits leave the framebuffer alone (GL 1.x 3.7: they make no fragment).
uniform vec4 u_color;

void main() {
    if (texture(u_pixels, v_texcoord).r < 0.5) discard;
    f_color = u_color;
}
#else
void main() {
    f_color = texture(u_pixels, v_texcoord);
}
#endif

#endif
