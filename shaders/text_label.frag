#version 330 core
// A label in one quad: its box (if any) with its text over it, from a coverage mask of one texel per
// pixel; or a plain box (u_use_mask = 0).  The text is composed over the box here, as two blended
// passes would: alpha a = box.a + t - box.a t for the text's t = alpha * coverage.

uniform sampler2D u_mask;         // the text's coverage, top row first
uniform vec4 u_text_rect;         // viewport pixels of the text: left, bottom, right, top
uniform vec2 u_viewport_origin;   // window pixels of the viewport's lower-left corner
uniform vec4 u_color;             // the text's
uniform vec4 u_box_color;         // the box's (alpha 0: no box)
uniform int u_use_mask;

out vec4 f_color;

void main() {
    float coverage = 0.0;
    if (u_use_mask == 1) {
        ivec2 size = textureSize(u_mask, 0);
        ivec2 pixel = ivec2(gl_FragCoord.xy - u_viewport_origin - u_text_rect.xy);
        if (all(greaterThanEqual(pixel, ivec2(0))) && all(lessThan(pixel, size))) {
            coverage = texelFetch(u_mask, ivec2(pixel.x, size.y - 1 - pixel.y), 0).r;
        }
    }
    float text = u_color.a * coverage;
    float alpha = u_box_color.a + text - u_box_color.a * text;
    vec3 rgb = u_color.rgb * text + u_box_color.rgb * u_box_color.a * (1.0 - text);
    f_color = vec4(alpha > 0.0 ? rgb / alpha : vec3(0.0), alpha);
}
