#version 330 core
// Phong lighting with one point light (ambient + diffuse + specular), as the
// lecture's fixed-function GL_LIGHT0, plus an "unlit" mix for flat colours.

in vec3 v_position;               // world space
in vec3 v_normal;                 // world space
flat in vec4 v_color;             // the material's ambient and diffuse colour, and its alpha
flat in float v_unlit;            // 0 = lit, 1 = flat v_color

uniform vec3 u_light_position;    // world space
uniform vec3 u_eye_position;      // world space
uniform float u_ambient;          // ambient light intensity
uniform float u_diffuse;          // diffuse light intensity
uniform float u_specular;         // specular light intensity
uniform float u_shininess;        // Phong exponent

out vec4 f_color;

void main() {
    vec3 to_light = normalize(u_light_position - v_position);
    vec3 to_eye = normalize(u_eye_position - v_position);
    // A singular model matrix (a cube flattened to a plane) maps some normals
    // to zero: such faces are seen edge-on, lit as if they faced the eye.
    vec3 n = dot(v_normal, v_normal) > 1e-30 ? normalize(v_normal) : to_eye;
    if (dot(n, to_eye) < 0.0) {
        n = -n;                   // seen from behind: light the side we see
    }
    float diffuse = max(dot(n, to_light), 0.0);
    vec3 reflected = reflect(-to_light, n);
    float specular = diffuse > 0.0 ? pow(max(dot(reflected, to_eye), 0.0), u_shininess) : 0.0;
    vec3 lit = v_color.rgb * (u_ambient + u_diffuse * diffuse) + vec3(u_specular * specular);
    f_color = vec4(mix(lit, v_color.rgb, v_unlit), v_color.a);
}
