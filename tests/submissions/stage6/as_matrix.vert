#version 330 core
// Stage 6 through a matrix: the blended, normalised dual quaternion turned into a 3x4 transform (Kavan et al.).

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

void main()
{
    int i = in_bone_id.x, j = in_bone_id.y;
    vec4 q0 = bone_rotation[i], q1 = bone_rotation[j];
    float w0 = in_bone_weight.x, w1 = in_bone_weight.y;
    if (dot(q0, q1) < 0.0) w1 = -w1;

    // dual part of each bone: 0.5 * t * q, written out
    vec3 t0 = bone_translation[i], t1 = bone_translation[j];
    vec4 d0 = 0.5 * vec4(-dot(t0, q0.yzw), t0 * q0.x + cross(t0, q0.yzw));
    vec4 d1 = 0.5 * vec4(-dot(t1, q1.yzw), t1 * q1.x + cross(t1, q1.yzw));

    vec4 b0 = w0 * q0 + w1 * q1;
    vec4 be = w0 * d0 + w1 * d1;
    float len = length(b0);
    b0 /= len;
    be /= len;

    float w = b0.x, x = b0.y, y = b0.z, z = b0.w;
    mat3 R = mat3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),
                  2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),
                  2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y));
    vec3 T = 2.0 * (w * be.yzw - be.x * b0.yzw + cross(b0.yzw, be.yzw));

    float s = in_bone_weight.x * bone_scale[i] + in_bone_weight.y * bone_scale[j];
    vec3 p = R * (s * in_position) + T;

    position = (model * vec4(p, 1.0)).xyz;
    normal = normalize(mat3(model) * (R * in_normal));
    gl_Position = projection * view * vec4(position, 1.0);
}
