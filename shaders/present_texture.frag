#version 330 core
// Copy a rendered picture to the screen pixel for pixel (no filtering).

uniform sampler2D u_picture;
uniform ivec2 u_origin;           // window pixel of the picture's lower-left corner

out vec4 f_color;

void main() {
    f_color = texelFetch(u_picture, ivec2(gl_FragCoord.xy) - u_origin, 0);
}
