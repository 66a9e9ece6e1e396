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

out vec3 position;
out vec3 normal;

vec3 rotate(vec4 q, vec3 v)
{
    vec3 u = q.yzw;
    float w = q.x;
    return v + 2.0 * cross(u, cross(u, v) + w * v);
}

void main()
{
    vec4 qa = bone_rotation[in_bone_id.x];
    vec4 qb = bone_rotation[in_bone_id.y];
    float sa = bone_scale[in_bone_id.x];
    float sb = bone_scale[in_bone_id.y];
    vec3 ta = bone_translation[in_bone_id.x];
    vec3 tb = bone_translation[in_bone_id.y];
    float wa = in_bone_weight.x;
    float wb = 1.0 - wa; // weights sum to one

    vec3 skinned_position = mix(sb * rotate(qb, in_position) + tb, sa * rotate(qa, in_position) + ta, wa);
    vec3 skinned_normal = wa * sa * rotate(qa, in_normal) + wb * sb * rotate(qb, in_normal);

    vec4 world = model * vec4(skinned_position, 1.0);
    position = world.xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * world;
}
