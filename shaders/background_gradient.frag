#version 330 core
// A soft vertical gradient: quiet behind the scene, readable on a projector.

in float v_height;

uniform vec3 u_top_color;
uniform vec3 u_bottom_color;

out vec4 f_color;

void main() {
    f_color = vec4(mix(u_bottom_color, u_top_color, smoothstep(0.0, 1.0, v_height)), 1.0);
}
