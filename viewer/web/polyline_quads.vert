#version 330 core
// The HTML page's polylines (viewer/web_export.py): WebGL2 has no geometry shaders, so each line
// segment comes as six vertices (two triangles) that all carry both ends, and this shader moves each
// to its corner of the quad u_width pixels wide that shaders/polyline.geom makes of the segment
// (square caps, half a width past both ends), with polyline.vert's depth bias.

in vec3 in_a;                     // the segment's first end, world space
in vec3 in_b;                     // its second end
in vec2 in_corner;                // (0 at a or 1 at b, -1 or +1 across the line)

uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space
uniform vec2 u_viewport_size;     // pixels
uniform float u_width;            // pixels

const float DEPTH_BIAS = 1e-4;    // as polyline.vert: drawn over a surface it lies on

vec4 clip_position(vec3 p) {
    vec4 clip = u_projection * u_view * vec4(p, 1.0);
    clip.z -= DEPTH_BIAS * clip.w;
    return clip;
}

void main() {
    vec4 a = clip_position(in_a);
    vec4 b = clip_position(in_b);
    if (a.w <= 0.0 || b.w <= 0.0) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);   // behind the camera: outside the clip volume, not drawn
        return;
    }
    vec2 pixels_a = a.xy / a.w * 0.5 * u_viewport_size;
    vec2 pixels_b = b.xy / b.w * 0.5 * u_viewport_size;
    vec2 along = pixels_b - pixels_a;
    along = dot(along, along) > 1e-12 ? normalize(along) : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x) * 0.5 * u_width;
    vec2 cap = along * 0.5 * u_width;
    vec2 to_ndc = 2.0 / u_viewport_size;
    vec4 end = in_corner.x < 0.5 ? a : b;
    float outwards = in_corner.x < 0.5 ? -1.0 : 1.0;
    gl_Position = vec4(end.xy + (outwards * cap + in_corner.y * across) * to_ndc * end.w, end.z, end.w);
}
