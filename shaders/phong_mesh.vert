#version 330 core
// The lit meshes: cubes, axis shafts and arrowheads, rings, spheres.

in vec3 in_position;              // model space
in vec3 in_normal;                // model space

uniform mat4 u_model;             // model space -> world space
uniform mat3 u_normal_matrix;     // model space -> world space, for normals (cofactor of the model's 3x3)
uniform mat4 u_view;              // world space -> eye space
uniform mat4 u_projection;        // eye space -> clip space

out vec3 v_position;              // world space
out vec3 v_normal;                // world space

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = u_normal_matrix * in_normal;
    gl_Position = u_projection * u_view * world;
}
