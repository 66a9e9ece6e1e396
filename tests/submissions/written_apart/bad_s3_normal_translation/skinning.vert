#version 330 core
// Practice 10, stage 3: skinning in the vertex shader (with matrices).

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

mat3 quat_to_mat3(vec4 q)
{
    float w = q.x, x = q.y, y = q.z, z = q.w;
    return mat3(
        1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z),       2.0 * (x * z - w * y),
        2.0 * (x * y - w * z),       1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),
        2.0 * (x * z + w * y),       2.0 * (y * z - w * x),       1.0 - 2.0 * (x * x + y * y));
}

mat4 bone_matrix(int i)
{
    mat3 rs = bone_scale[i] * quat_to_mat3(bone_rotation[i]);
    mat4 m = mat4(rs);
    m[3] = vec4(bone_translation[i], 1.0);
    return m;
}

void main()
{
    mat4 skin = in_bone_weight.x * bone_matrix(in_bone_id.x) + in_bone_weight.y * bone_matrix(in_bone_id.y);
    vec3 skinned_position = (skin * vec4(in_position, 1.0)).xyz;
    vec3 skinned_normal = (skin * vec4(in_normal, 1.0)).xyz;

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
