#version 330 core

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

uniform vec4 bone_rotation[64];
uniform vec3 bone_translation[64];
uniform float bone_scale[64];

layout (location = 0) in vec3 in_position;
layout (location = 1) in vec3 in_normal;
layout (location = 2) in ivec2 in_bone_id;
layout (location = 3) in vec2 in_bone_weight;

out vec3 position; // world space
out vec3 normal;   // world space

// Rotates v by the unit quaternion q = (w, x, y, z).
vec3 rotate(vec4 q, vec3 v)
{
    vec3 u = q.yzw;
    float w = q.x;
    return v + 2.0 * cross(u, cross(u, v) + w * v);
}

// rotation matrix of a unit quaternion (w, x, y, z), columns
mat3 rot_matrix(vec4 q)
{
    float w = q.x;
    float x = q.y;
    float y = q.z;
    float z = q.w;
    vec3 c0 = vec3(1.0 - 2.0*y*y - 2.0*z*z, 2.0*x*y + 2.0*w*z, 2.0*x*z - 2.0*w*y);
    vec3 c1 = vec3(2.0*x*y - 2.0*w*z, 1.0 - 2.0*x*x - 2.0*z*z, 2.0*y*z + 2.0*w*x);
    vec3 c2 = vec3(2.0*x*z + 2.0*w*y, 2.0*y*z - 2.0*w*x, 1.0 - 2.0*x*x - 2.0*y*y);
    return mat3(c0, c1, c2);
}

void main()
{
    mat3 m0 = bone_scale[in_bone_id.x] * rot_matrix(bone_rotation[in_bone_id.x]);
    mat3 m1 = bone_scale[in_bone_id.y] * rot_matrix(bone_rotation[in_bone_id.y]);

    vec3 p0 = m0 * in_position + bone_translation[in_bone_id.x];
    vec3 p1 = m1 * in_position + bone_translation[in_bone_id.y];
    vec3 skinned_position = in_bone_weight.x * p0 + in_bone_weight.y * p1;
    vec3 skinned_normal = (in_bone_weight.x * m0 + in_bone_weight.y * m1) * in_normal;

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
