#version 330 core
// Polylines (trails, paths): the vertices of line segments; polyline.geom widens them.

in vec3 in_position;              // world space

uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space

void main() {
    gl_Position = u_projection * u_view * vec4(in_position, 1.0);   // clip space
}
