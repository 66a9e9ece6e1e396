#version 330 core
// Practice 10, stage 3: skinning in the vertex shader. This is the second file you edit.

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

// Stage 2 fills these: one element per bone. A rotation is a quaternion (w, x, y, z).
uniform vec4 bone_rotation[64];
uniform vec3 bone_translation[64];
uniform float bone_scale[64];

layout (location = 0) in vec3 in_position;
layout (location = 1) in vec3 in_normal;
layout (location = 2) in ivec2 in_bone_id;    // the two bones that move this vertex
layout (location = 3) in vec2 in_bone_weight; // their weights, summing to 1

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
    // TODO Stage 3. Skinning in the shader.
    // Apply the transforms of the two bones whose indices are in in_bone_id to in_position
    // (a bone maps p to bone_scale[i] * rotate(bone_rotation[i], p) + bone_translation[i])
    // and sum the two results with the weights in in_bone_weight.
    // Do the same with the normal, but WITHOUT the translation.
    // N.B. the model matrix is still applied, after the skeletal transforms.
    vec3 skinned_position = in_position;
    vec3 skinned_normal = in_normal;

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
