#version 330 core
// Polylines (trails, paths): the vertices of line segments; polyline.geom widens them.

in vec3 in_position;              // world space

uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space

// Pulled towards the eye by 1e-4 of the depth range (about 1 cm at 5 units),
// so that a line lying on a surface or on the grid is drawn over it.
const float DEPTH_BIAS = 1e-4;

void main() {
    gl_Position = u_projection * u_view * vec4(in_position, 1.0);   // clip space
    gl_Position.z -= DEPTH_BIAS * gl_Position.w;
}
