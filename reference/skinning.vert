#version 330 core
// The reference solution of stage 3: linear blend skinning with two bones per vertex.

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

uniform vec4 bone_rotation[64]; // (w, x, y, z)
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

vec3 bone_point(int i, vec3 p)
{
    return bone_scale[i] * rotate(bone_rotation[i], p) + bone_translation[i];
}

vec3 bone_direction(int i, vec3 d)
{
    return bone_scale[i] * rotate(bone_rotation[i], d);
}

void main()
{
    vec3 skinned_position = in_bone_weight.x * bone_point(in_bone_id.x, in_position)
                          + in_bone_weight.y * bone_point(in_bone_id.y, in_position);
    vec3 skinned_normal = in_bone_weight.x * bone_direction(in_bone_id.x, in_normal)
                        + in_bone_weight.y * bone_direction(in_bone_id.y, in_normal);

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
