#version 330 core
// Each line segment becomes a quad u_width pixels wide: core-profile OpenGL
// draws no lines wider than one pixel.  The quad reaches half a width past
// both ends (square caps), so the joints of a polyline have no gaps.

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport_size;     // pixels
uniform float u_width;            // pixels

void main() {
    vec4 a = gl_in[0].gl_Position;            // clip space
    vec4 b = gl_in[1].gl_Position;
    if (a.w <= 0.0 || b.w <= 0.0) {
        return;                               // behind the camera: not drawn
    }
    vec2 pixels_a = a.xy / a.w * 0.5 * u_viewport_size;   // window pixels from the centre
    vec2 pixels_b = b.xy / b.w * 0.5 * u_viewport_size;
    vec2 along = pixels_b - pixels_a;
    along = dot(along, along) > 1e-12 ? normalize(along) : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x) * 0.5 * u_width;
    vec2 cap = along * 0.5 * u_width;
    vec2 to_ndc = 2.0 / u_viewport_size;      // pixels -> normalised device units
    gl_Position = vec4(a.xy + (-cap - across) * to_ndc * a.w, a.z, a.w); EmitVertex();
    gl_Position = vec4(a.xy + (-cap + across) * to_ndc * a.w, a.z, a.w); EmitVertex();
    gl_Position = vec4(b.xy + (cap - across) * to_ndc * b.w, b.z, b.w); EmitVertex();
    gl_Position = vec4(b.xy + (cap + across) * to_ndc * b.w, b.z, b.w); EmitVertex();
    EndPrimitive();
}
