#version 330 core
// Stage 3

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

mat3 to_rotation(vec4 r)
{
    float a = r.x, b = r.y, c = r.z, d = r.w;
    return mat3(
        1.0 - 2.0 * (c * c + d * d), 2.0 * (b * c + a * d),       2.0 * (b * d - a * c),
        2.0 * (b * c - a * d),       1.0 - 2.0 * (b * b + d * d), 2.0 * (c * d + a * b),
        2.0 * (b * d + a * c),       2.0 * (c * d - a * b),       1.0 - 2.0 * (b * b + c * c));
}

mat4 transform_of(int k)
{
    mat3 m3 = bone_scale[k] * to_rotation(bone_rotation[k]);
    mat4 t = mat4(m3);
    t[3] = vec4(bone_translation[k], 1.0);
    return t;
}

void main()
{
    mat4 m = in_bone_weight.x * transform_of(in_bone_id.x) + in_bone_weight.y * transform_of(in_bone_id.y);
    vec3 p = (m * vec4(in_position, 1.0)).xyz;
    vec3 n = mat3(m) * in_normal;

    position = (model * vec4(p, 1.0)).xyz;
    normal = normalize(mat3(model) * n);
    gl_Position = projection * view * vec4(position, 1.0);
}
