#version 330 core
// Practice 10, stage 3: skinning in the vertex shader.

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

void main()
{
    int b0 = in_bone_id.x;
    int b1 = in_bone_id.y;
    vec3 p0 = bone_scale[b0] * rotate(bone_rotation[b0], in_position) + bone_translation[b0];
    vec3 p1 = bone_scale[b1] * rotate(bone_rotation[b1], in_position) + bone_translation[b1];
    vec3 n0 = bone_scale[b0] * rotate(bone_rotation[b0], in_normal);
    vec3 n1 = bone_scale[b1] * rotate(bone_rotation[b1], in_normal);
    vec3 skinned_position = in_bone_weight.x * p0 + in_bone_weight.x * p1;
    vec3 skinned_normal = in_bone_weight.x * n0 + in_bone_weight.y * n1;

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
