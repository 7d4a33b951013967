#version 330 core
// The lit meshes with their lighting worked out per vertex and interpolated
// across each triangle (Gouraud shading, as the lecture's fixed-function
// OpenGL lights), for the frames that move on a software renderer: the same
// light and material as phong_mesh.frag, a fraction of its cost a pixel.
// The still picture is always phong_mesh's.

in vec3 in_position;              // model space
in vec3 in_normal;                // model space

in mat4 i_model;                  // model space -> world space
in mat3 i_normal_matrix;          // model space -> world space, for normals (cofactor of the model's 3x3)
in vec4 i_color;                  // the material's ambient and diffuse colour, and its alpha
in float i_unlit;                 // 0 = lit, 1 = flat colour

uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space
uniform vec3 u_light_position;    // world space
uniform vec3 u_eye_position;      // world space
uniform float u_ambient;          // ambient light intensity
uniform float u_diffuse;          // diffuse light intensity
uniform float u_specular;         // specular light intensity
uniform float u_shininess;        // Phong exponent

out vec4 v_color;                 // lit, per vertex

void main() {
    vec4 world = i_model * vec4(in_position, 1.0);
    vec3 normal = i_normal_matrix * in_normal;
    vec3 to_light = normalize(u_light_position - world.xyz);
    vec3 to_eye = normalize(u_eye_position - world.xyz);
    vec3 n = dot(normal, normal) > 1e-30 ? normalize(normal) : to_eye;
    if (dot(n, to_eye) < 0.0) {
        n = -n;                   // seen from behind: light the side we see
    }
    float diffuse = max(dot(n, to_light), 0.0);
    vec3 reflected = reflect(-to_light, n);
    float specular = diffuse > 0.0 ? pow(max(dot(reflected, to_eye), 0.0), u_shininess) : 0.0;
    vec3 lit = i_color.rgb * (u_ambient + u_diffuse * diffuse) + vec3(u_specular * specular);
    v_color = vec4(mix(lit, i_color.rgb, i_unlit), i_color.a);
    gl_Position = u_projection * u_view * world;
}
