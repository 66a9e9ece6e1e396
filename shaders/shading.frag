#version 330 core
// Shades the skinned surface: a key light, a sky/ground ambient and a rim, so that poses and
// wrong normals read clearly.

uniform vec3 camera_position;
uniform vec3 albedo;

in vec3 position;
in vec3 normal;

layout (location = 0) out vec4 out_color;

void main()
{
    vec3 n = normalize(normal);
    vec3 to_camera = normalize(camera_position - position);
    vec3 to_light = normalize(vec3(0.5, 1.0, 0.8));

    float key = max(dot(n, to_light), 0.0);
    vec3 ambient = mix(vec3(0.18, 0.16, 0.14), vec3(0.32, 0.36, 0.42), 0.5 + 0.5 * n.y);
    float rim = pow(1.0 - max(dot(n, to_camera), 0.0), 3.0);
    vec3 half_vector = normalize(to_light + to_camera);
    float specular = pow(max(dot(n, half_vector), 0.0), 32.0) * 0.15;

    vec3 color = albedo * (ambient + 0.85 * key) + vec3(specular) + 0.2 * rim * vec3(0.6, 0.7, 0.9);
    out_color = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
