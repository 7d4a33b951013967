#version 330 core
// Grid lines fade out towards the edge so the grid has no hard border.

in float v_radius;

uniform vec4 u_color;             // rgb + alpha at the centre
uniform float u_fade_radius;      // world units where the lines have faded out

out vec4 f_color;

void main() {
    float fade = 1.0 - smoothstep(0.4 * u_fade_radius, u_fade_radius, v_radius);
    f_color = vec4(u_color.rgb, u_color.a * fade);
}
