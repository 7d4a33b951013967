#version 330 core
// The lit meshes: cubes, axis shafts and arrowheads, rings, spheres.  One draw
// a run of items of the same mesh: each item is an instance, with its own
// model matrix, normal matrix, colour and unlit mix (per-instance attributes;
// the browser page sets them as constant attributes, one item a draw).

in vec3 in_position;              // model space
in vec3 in_normal;                // model space

in mat4 i_model;                  // model space -> world space
in mat3 i_normal_matrix;          // model space -> world space, for normals (cofactor of the model's 3x3)
in vec4 i_color;                  // the material's ambient and diffuse colour, and its alpha
in float i_unlit;                 // 0 = lit, 1 = flat colour

uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space

out vec3 v_position;              // world space
out vec3 v_normal;                // world space
flat out vec4 v_color;
flat out float v_unlit;

void main() {
    vec4 world = i_model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = i_normal_matrix * in_normal;
    v_color = i_color;
    v_unlit = i_unlit;
    gl_Position = u_projection * u_view * world;
}
