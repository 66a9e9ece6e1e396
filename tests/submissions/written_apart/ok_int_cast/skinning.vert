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
    vec3 skinned_position = vec3(0);
    vec3 skinned_normal = vec3(0);

    int i = in_bone_id.x;
    skinned_position += in_bone_weight.x * (bone_translation[i] + bone_scale[i] * rotate(bone_rotation[i], in_position));
    skinned_normal += in_bone_weight.x * bone_scale[i] * rotate(bone_rotation[i], in_normal);
    i = in_bone_id.y;
    skinned_position += in_bone_weight.y * (bone_translation[i] + bone_scale[i] * rotate(bone_rotation[i], in_position));
    skinned_normal += in_bone_weight.y * bone_scale[i] * rotate(bone_rotation[i], in_normal);

    mat3 normal_matrix = transpose(inverse(mat3(model)));
    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(normal_matrix * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
