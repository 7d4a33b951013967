#version 330 core
// The x-z ground grid, drawn as lines.

in vec3 in_position;              // world space (the grid does not move)

uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space

out float v_radius;               // distance from the world origin, world units

void main() {
    v_radius = length(in_position.xz);
    gl_Position = u_projection * u_view * vec4(in_position, 1.0);
}
