#version 330 core
// Text from a coverage mask, one texel per pixel; or a plain box (u_use_mask = 0).

uniform sampler2D u_mask;         // the text's coverage, top row first
uniform vec4 u_rect;              // viewport pixels: left, bottom, right, top
uniform vec2 u_viewport_origin;   // window pixels of the viewport's lower-left corner
uniform vec4 u_color;
uniform int u_use_mask;

out vec4 f_color;

void main() {
    float coverage = 1.0;
    if (u_use_mask == 1) {
        ivec2 size = textureSize(u_mask, 0);
        ivec2 pixel = ivec2(gl_FragCoord.xy - u_viewport_origin - u_rect.xy);
        coverage = texelFetch(u_mask, ivec2(pixel.x, size.y - 1 - pixel.y), 0).r;
    }
    f_color = vec4(u_color.rgb, u_color.a * coverage);
}
