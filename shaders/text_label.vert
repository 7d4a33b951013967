#version 330 core
// A screen-aligned rectangle in viewport pixels: a label's box (or its text alone), a caption band.

uniform vec4 u_rect;              // viewport pixels: left, bottom, right, top
uniform vec2 u_viewport_size;     // pixels

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);           // (0,0) (1,0) (0,1) (1,1)
    vec2 pixel = mix(u_rect.xy, u_rect.zw, corner);
    gl_Position = vec4(pixel / u_viewport_size * 2.0 - 1.0, 0.0, 1.0);  // clip space
}
