#version 330 core
// A full-screen triangle for the background; no vertex buffer needed.

out float v_height;               // 0 at the bottom of the screen, 1 at the top

void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);  // (0,0), (2,0), (0,2)
    v_height = corner.y;
    gl_Position = vec4(corner * 2.0 - 1.0, 1.0, 1.0);              // clip space, at the far plane
}
